// Every import and export format behind one call, for the command line and the studio's File
// menu alike: the format by name, a Progress callback (done, total) -> keep going, and the
// one-line summary both show. Run it on a worker thread in a GUI; cancelling (the callback
// returns false) throws Cancelled and leaves the study and the destination unchanged.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dataset/progress.h"
#include "dataset/study.h"

namespace pairlab::formats {

// "csv", "ntu", "eaf"
const std::vector<std::string>& import_formats();
// "csv", "ntu", "bvh", "c3d", "hdf5", "eaf"
const std::vector<std::string>& export_formats();

struct ImportRequest {
  std::string format = "csv";
  std::filesystem::path path;    // csv: a folder; ntu, eaf: a file or a folder of them
  std::vector<int> ntu_actions;  // ntu: only these actions (empty: all)
  bool skip_damaged = false;     // ntu: skip unreadable files (counted) instead of refusing
  Progress progress;             // per file (csv: per file of the folder)
};

struct ExportRequest {
  std::string format = "csv";
  std::filesystem::path folder;
  std::optional<std::vector<Id>> takes;  // empty: every complete, non-generated take
  bool include_interrupted = false;      // with no takes named: interrupted ones too
  bool csv_annotations = true;           // csv: write annotations.csv
  bool notes = false;  // csv, eaf: free-text notes (left out by default: written about people)
  Progress progress;   // per take
};

struct InterchangeResult {
  // "imported 2 takes, 80 frames from 2 NTU files (2 participants created)" (the CLI adds
  // " into STUDY"); exports end with " to FOLDER".
  std::string summary;
  std::string details;  // what was left out, "; 1 files of other actions left out"; or empty
  std::vector<std::string> skipped;   // one located message per skipped damaged file
  std::vector<std::string> warnings;  // imports: what was assumed (ntu_assumed_warning)
  std::vector<Id> take_ids;           // imports: the new takes
  int interrupted_left_out = 0;  // exports: interrupted takes not written (include_interrupted)
};

// Throws StudyError (FormatError, CsvError) naming file and line for bad input, with nothing
// written; std::invalid_argument for a format it does not know.
InterchangeResult import_into(Study& study, const ImportRequest& request);
InterchangeResult export_from(const Study& study, const ExportRequest& request);

}  // namespace pairlab::formats
