// One door to every format (interchange.h): the format's entry in the table (format_table.h)
// does the work; this checks the name and the options and adds what every export says.
#include "formats/interchange.h"

#include <algorithm>

#include "dataset/errors.h"
#include "formats/export_takes.h"
#include "formats/format_table.h"

namespace pairlab::formats {
namespace {

const Format& require(const std::string& name, bool importing) {
  const Format* format = find_format(name);
  if (!format ||
      !(importing ? static_cast<bool>(format->import) : static_cast<bool>(format->exporter))) {
    const char* what = importing ? "import" : "export";
    throw UsageError("no " + std::string(what) + " format '" + name + "' (" + what +
                     " formats: " + format_names(importing) + ")");
  }
  return *format;
}

// Every option of the format, at its default unless given; an option it does not have, or a
// value not among its choices, is refused.
std::map<std::string, std::string> checked_options(
    const Format& format, const std::map<std::string, std::string>& given) {
  std::map<std::string, std::string> options;
  for (const auto& entry : given) {
    // Not a structured binding: clang 14 cannot capture one in the lambda below.
    const std::string& name = entry.first;
    const std::string& value = entry.second;
    const auto known = std::find_if(format.export_options.begin(), format.export_options.end(),
                                    [&](const FormatOption& o) { return o.name == name; });
    if (known == format.export_options.end()) {
      throw UsageError(format.name + " export has no option '" + name + "'");
    }
    if (std::find(known->choices.begin(), known->choices.end(), value) == known->choices.end()) {
      std::string choices;
      for (const auto& c : known->choices) choices += (choices.empty() ? "" : ", ") + c;
      throw UsageError(format.name + " export: " + name + " '" + value + "' is not one of " +
                       choices);
    }
  }
  for (const FormatOption& option : format.export_options) {
    const auto it = given.find(option.name);
    options[option.name] = it != given.end() ? it->second : option.choices.front();
  }
  return options;
}

std::vector<std::string> names(bool importable) {
  std::vector<std::string> out;
  for (const Format& format : format_table()) {
    if (importable ? static_cast<bool>(format.import) : static_cast<bool>(format.exporter)) {
      out.push_back(format.name);
    }
  }
  return out;
}

}  // namespace

const std::vector<std::string>& import_formats() {
  static const std::vector<std::string> formats = names(true);
  return formats;
}

const std::vector<std::string>& export_formats() {
  static const std::vector<std::string> formats = names(false);
  return formats;
}

InterchangeResult import_into(Study& study, const ImportRequest& request) {
  return require(request.format, true).import(study, request);
}

InterchangeResult export_from(const Study& study, const ExportRequest& request) {
  const Format& format = require(request.format, false);
  ExportRequest checked = request;
  checked.options = checked_options(format, request.options);
  const ExportChoice choice =
      choose_export_takes(study, request.takes, request.include_interrupted);
  const ExportSummary written = format.exporter(study, checked, choice.takes);
  InterchangeResult result;
  result.summary = written.summary + " to " + request.folder.string();
  result.details = written.details + left_out_text(choice);
  result.interrupted_left_out = choice.interrupted_left_out;
  return result;
}

}  // namespace pairlab::formats
