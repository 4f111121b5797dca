// The one table of interchange formats: what each is called, how the command line, the studio
// and docs/formats.md name it, and how it is imported and exported. interchange.h dispatches
// through it, `pairlab import/export --format` takes its names and generates its help from it,
// the studio's Import and Export dialogs list it, so a new format appears in all of them.
//
// Adding a format: one file in formats/ that defines `Format NAME_format()` (trc.cpp is a
// complete example), and one line X(NAME) in PAIRLAB_FORMATS in format_table.cpp.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "formats/interchange.h"

namespace pairlab::formats {

// A choice only this format has ("units": mm or m), given on the command line as --NAME VALUE
// and in the studio's Export dialog as a combo box.
struct FormatOption {
  std::string name;                  // "units": the flag --units, the key of ExportRequest::options
  std::string help;                  // "TRC: marker coordinates in millimetres or metres"
  std::vector<std::string> choices;  // the first is the default
};

// What an export writes, before interchange adds " to FOLDER" and what it left out.
struct ExportSummary {
  std::string summary;  // "exported 2 takes, 80 frames as TRC files"
  std::string details;  // or empty
};

struct Format {
  std::string name;         // "trc": the --format value
  std::string label;        // "OpenSim TRC markers, one .trc per person per take"
  std::string extension;    // ".trc"; empty for a folder format (csv) or one fixed file (hdf5)
  std::string import_what;  // the help of import's path: "ELAN .eaf files or folders"
  // Empty when the format cannot be imported (or exported).
  std::function<InterchangeResult(Study&, const ImportRequest&)> import;
  // `takes`: the takes to write (empty: every complete one); `options` holds every option of
  // export_options, checked against its choices.
  std::function<ExportSummary(const Study&, const ExportRequest& request,
                              const std::optional<std::vector<Id>>& takes)>
      exporter;
  std::vector<FormatOption> export_options;
};

// In the order the menus show them, PairLab CSV first.
const std::vector<Format>& format_table();
// nullptr when there is no format of that name.
const Format* find_format(const std::string& name);
// "csv, ntu, eaf": the names that can be imported (exported), for messages and help.
std::string format_names(bool importable);

}  // namespace pairlab::formats
