// PairLab CSV v1 (../shared/design/FORMATS.md, our copy in docs/csv.md): a folder with
// takes.csv and frames.csv, optionally annotations.csv, and - a PairLab extension that
// readers of v1 may ignore - participants.csv (code, height_m, handedness, consent_date, note).
//
// Import reads and checks the whole folder first and then writes everything in one
// transaction: a bad folder is refused with CsvError naming file, line and column, and the
// study is left as it was. Participants named in takes.csv that the study does not have are
// created (from participants.csv when it lists them, else with default height and
// handedness and a note saying so); a participant the study has is reused, and refused when
// participants.csv disagrees with the study about it.
//
// Export writes complete, non-generated takes (all of them, or the ones asked for), their
// frames, every annotator's current annotation, and the participants of those takes only;
// free-text notes only when asked. Numbers are written as the shortest text that reads back
// bit-identical, so export then import gives the same takes, frames and annotations. Text a
// spreadsheet would evaluate is escaped (escape_cell) and import takes the escape off.
//
// The files are written into a new hidden folder beside the destination
// (.<name>.incomplete-export-<pid>-<n>), takes.csv last, and that folder is renamed into place
// only when complete: a failed or killed export never leaves a half-written folder at the
// destination nor touches an earlier export there. An existing destination is replaced
// atomically when it is empty or an earlier export (only the format's files, all regular
// files); anything else - a symbolic link at or in it, another file - is refused.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "dataset/csv_text.h"
#include "dataset/progress.h"
#include "dataset/study.h"

namespace pairlab {

struct CsvImportReport {
  int takes = 0;
  int frames = 0;
  int annotations = 0;
  int participants_created = 0;
  std::vector<Id> take_ids;  // in takes.csv order
};

// Throws CsvError for a bad folder (nothing written), StudyError for a conflict with the
// study (e.g. a take key it already has; nothing written).
// `progress` is called after each of the four files is read and checked (done 1..4 of 4);
// false cancels (Cancelled) before anything is written.
CsvImportReport import_csv(Study& study, const std::filesystem::path& folder,
                           const Progress& progress = {});

struct CsvExportOptions {
  std::optional<std::vector<Id>> takes;  // empty: every complete, non-generated take
  bool annotations = true;               // write annotations.csv
  bool participants = true;              // write participants.csv
  bool notes = false;                    // the free-text note columns (participants, annotations)
  Progress progress;                     // after each take's frames; false cancels (Cancelled)
};

struct CsvExportReport {
  int takes = 0;
  int frames = 0;
  int annotations = 0;
  int participants = 0;
};

// Throws StudyError for a destination it may not replace, or when writing fails (the
// destination is then as it was).
CsvExportReport export_csv(const Study& study, const std::filesystem::path& folder,
                           const CsvExportOptions& options = {});

// How a take's origin appears in the `source` column: "virtual" or "virtual: seed 7". Import
// reads the same back; any other text becomes source `import` with that text as detail.
std::string csv_source_text(const Take& take);
void parse_csv_source(const std::string& text, Take& take);

}  // namespace pairlab
