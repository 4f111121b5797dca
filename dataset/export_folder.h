// Every export (PairLab CSV, and the formats/ library's NTU, BVH, C3D, ELAN, HDF5) is written
// into a new hidden folder beside the destination and renamed into place only when every file
// is complete, so a failed or killed export never leaves a half folder under the destination's
// name nor touches an earlier export there (docs/decisions/2026-12-16-export-replace.md).
// Qt-free and SQL-free: plain files only.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace pairlab {

struct ExportFolderRules {
  // The work folder's name is "." + destination name + this + "<pid>-<n>"; folders of that
  // name whose process is gone are leftovers of a killed export and are deleted.
  std::string incomplete_marker = ".incomplete-export-";
  // Names the files an earlier export of this format holds. Empty: only a missing or empty
  // destination may be replaced; a folder with files is refused.
  std::function<bool(const std::string& file_name)> earlier_export_file;
};

// Runs `write(work_folder)` and puts the work folder at `destination`: renamed when there is
// nothing (or an empty folder) there, swapped in one renameat2(RENAME_EXCHANGE) with an
// earlier export (only regular files the rules call the format's), which is then deleted.
// A symbolic link at or in the destination, a file, or a folder with other files is refused
// with StudyError before anything is written. On any exception from `write` the work folder is
// removed; a StudyError comes back as "export to DESTINATION failed and changed nothing there:
// ...", any other exception (e.g. Cancelled) as it was.
void write_export_folder(const std::filesystem::path& destination, const ExportFolderRules& rules,
                         const std::function<void(const std::filesystem::path&)>& write);

// Flushes a folder's entries to disk (after writing its files, before renaming it).
void sync_folder(const std::filesystem::path& folder);

}  // namespace pairlab
