// Every import and export format behind one call, for the command line and the studio's File
// menu alike: the format by name, a Progress callback (done, total) -> keep going, and the
// one-line summary both show. Run it on a worker thread in a GUI; cancelling (the callback
// returns false) throws Cancelled and leaves the study and the destination unchanged.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dataset/progress.h"
#include "dataset/study.h"

namespace pairlab::formats {

// The names of the formats that can be imported ("csv", "ntu", "eaf") and exported ("csv",
// "ntu", "bvh", ...), in the table's order (format_table.h).
const std::vector<std::string>& import_formats();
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
  // The format's own options (Format::export_options) by name, e.g. {"units", "m"}; the ones
  // not given take their default.
  std::map<std::string, std::string> options;
  Progress progress;  // per take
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
// written; UsageError for a format it does not know (or cannot import, or export) and for an
// option the format does not have or a value not among its choices.
InterchangeResult import_into(Study& study, const ImportRequest& request);
InterchangeResult export_from(const Study& study, const ExportRequest& request);

}  // namespace pairlab::formats
