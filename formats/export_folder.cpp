#include "formats/export_folder.h"

#include <unistd.h>

#include "dataset/study.h"

namespace pairlab::formats {

void write_folder_atomically(const std::filesystem::path& target,
                             const std::function<void(const std::filesystem::path&)>& write) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool exists = fs::exists(target, ec);
  if (exists && !(fs::is_directory(target, ec) && fs::is_empty(target, ec))) {
    throw StudyError("export folder " + target.string() +
                     " already exists and is not empty; name a new folder");
  }
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw StudyError("cannot create folder " + parent.string() + ": " + ec.message());
  // Beside the target, so the rename stays on one file system and is atomic.
  const fs::path partial =
      parent / ("." + target.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(partial, ec);
  if (!fs::create_directory(partial, ec) || ec) {
    throw StudyError("cannot create folder " + partial.string() + ": " + ec.message());
  }
  try {
    write(partial);
    if (exists) fs::remove(target);  // the empty folder the user named
    fs::rename(partial, target);
  } catch (...) {
    fs::remove_all(partial, ec);
    throw;
  }
}

}  // namespace pairlab::formats
