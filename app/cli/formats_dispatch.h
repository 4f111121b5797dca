// The --format option of `pairlab import` and `pairlab export` (cmd_csv.cpp owns those
// commands): csv stays with cmd_csv.cpp, every other format is handled in cmd_formats.cpp.
//
// The formats themselves are behind formats/interchange.h: formats::import_into and
// formats::export_from take the format by name, a pairlab::Progress callback
// `(done, total) -> bool keep_going` and give the summary line. The studio's File menu calls
// them on a worker thread (its cancel button makes the callback return false: Cancelled is
// thrown and nothing changes); this command line passes its progress bar (progress_bar below).
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "formats/interchange.h"

namespace pairlab::cli {

struct FormatChoice {
  std::string format = "csv";
  std::vector<std::string> actions;  // NTU import: A058 A059 ...
  bool skip_damaged = false;         // NTU import
  bool include_interrupted = false;  // export, every format: interrupted takes too
  // Export: the formats' own options given on the command line (--units m), by option name.
  std::map<std::string, std::string> options;
};

// After an export's summary: how to get the interrupted takes it left out, or empty.
std::string include_interrupted_hint(int left_out);

// Adds --format (its choices and help from formats/format_table.h) and the options of the
// formats to the command: an export option of any format is a flag --NAME.
std::shared_ptr<FormatChoice> add_import_format(CLI::App& import);
std::shared_ptr<FormatChoice> add_export_format(CLI::App& exporter);

// A one-line counter "WHAT done/total" on stderr when it is a terminal; an empty callback
// otherwise. Never cancels.
Progress progress_bar(const std::string& what);

// False for csv (the caller goes on); otherwise does the whole import or export and returns
// true. `takes` are take keys; empty: every complete take. `with_notes`: the free-text notes
// too (ELAN; CSV's are cmd_csv.cpp's).
bool import_other_format(const FormatChoice& choice, const std::string& study,
                         const std::string& path);
bool export_other_format(const FormatChoice& choice, const std::string& study,
                         const std::string& folder, const std::vector<std::string>& takes,
                         bool with_notes);

}  // namespace pairlab::cli
