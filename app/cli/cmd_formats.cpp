// pairlab import --format and export --format other than csv: the interchange formats, their
// names, help and options from the one table (formats/format_table.h, docs/formats.md).
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "app/cli/formats_dispatch.h"
#include "dataset/errors.h"
#include "formats/format_table.h"
#include "formats/ntu.h"

namespace pairlab::cli {
namespace {

namespace fs = std::filesystem;

std::optional<std::vector<Id>> take_ids(const Study& study, const std::string& path,
                                        const std::vector<std::string>& keys) {
  if (keys.empty()) return std::nullopt;
  std::vector<Id> ids;
  for (const auto& key : keys) {
    auto take = study.find_take(key);
    if (!take) throw UsageError("no take '" + key + "' in " + path);
    ids.push_back(take->id);
  }
  return ids;
}

std::vector<int> ntu_actions(const std::vector<std::string>& texts) {
  std::vector<int> actions;
  for (const auto& text : texts) {
    std::stringstream list(text);
    for (std::string item; std::getline(list, item, ',');) {
      const auto action = formats::parse_ntu_action(item);
      if (!action) throw UsageError("--action: '" + item + "' is not an NTU action (e.g. A058)");
      actions.push_back(*action);
    }
  }
  return actions;
}

// A missing study is made whole or not at all (Study::build): a refused import leaves none behind.
template <typename F>
void with_study(const std::string& path, const std::string& name, F&& work) {
  if (fs::exists(path)) {
    Study study = open_study(path);
    work(study);
    return;
  }
  StudyInfo info;
  info.name = name;
  Study::build(path, info, [&](Study& study) { work(study); });
}

}  // namespace

Progress progress_bar(const std::string& what) {
  if (!::isatty(2)) return {};
  return [what](int done, int total) {
    std::cerr << "\r" << what << " " << done << "/" << total << (done == total ? "\n" : "")
              << std::flush;
    return true;
  };
}

// "csv (a PairLab CSV folder), ntu (.skeleton files or folders), ...": the table's formats.
static std::string format_help(bool importing) {
  std::string help;
  for (const formats::Format& format : formats::format_table()) {
    if (importing ? !format.import : !format.exporter) continue;
    const std::string& what = importing ? format.import_what : format.label;
    help += (help.empty() ? "" : ", ") + format.name + (what.empty() ? "" : " (" + what + ")");
  }
  return help;
}

std::shared_ptr<FormatChoice> add_import_format(CLI::App& import) {
  auto choice = std::make_shared<FormatChoice>();
  import.add_option("--format", choice->format, format_help(true))
      ->check(CLI::IsMember(formats::import_formats()));
  import.add_option("--action", choice->actions, "NTU: only these actions, e.g. A058,A059")
      ->delimiter(',');
  import.add_flag("--skip-damaged", choice->skip_damaged,
                  "NTU: skip truncated or unreadable files (counted) instead of refusing");
  return choice;
}

std::shared_ptr<FormatChoice> add_export_format(CLI::App& exporter) {
  auto choice = std::make_shared<FormatChoice>();
  exporter.add_option("--format", choice->format, format_help(false))
      ->check(CLI::IsMember(formats::export_formats()));
  exporter.add_flag("--include-interrupted", choice->include_interrupted,
                    "Export interrupted takes too, with the frames they have (no format "
                    "carries a take's status; see docs/formats.md)");
  // Each format's own options; one flag per name, whichever formats share it.
  std::set<std::string> added;
  for (const formats::Format& format : formats::format_table()) {
    for (const formats::FormatOption& option : format.export_options) {
      if (!added.insert(option.name).second) continue;
      const std::string name = option.name;
      exporter
          .add_option_function<std::string>(
              "--" + name,
              [choice, name](const std::string& value) { choice->options[name] = value; },
              option.help + " (default " + option.choices.front() + ")")
          ->check(CLI::IsMember(option.choices));
    }
  }
  return choice;
}

std::string include_interrupted_hint(int left_out) {
  return left_out > 0 ? std::string(" (--include-interrupted exports them)") : std::string();
}

bool import_other_format(const FormatChoice& choice, const std::string& study,
                         const std::string& path) {
  if (choice.format == "csv") {
    if (!fs::is_directory(path)) throw UsageError("a PairLab CSV import needs a folder: " + path);
    return false;
  }
  formats::ImportRequest request;
  request.format = choice.format;
  request.path = path;
  request.ntu_actions = ntu_actions(choice.actions);
  request.skip_damaged = choice.skip_damaged;
  request.progress = progress_bar(choice.format == "ntu" ? "NTU files" : "ELAN files");
  formats::InterchangeResult result;
  if (choice.format == "eaf") {
    Study s = open_study(study);
    result = formats::import_into(s, request);
  } else {
    const std::string name = fs::path(path).filename().string();
    with_study(study, name, [&](Study& s) { result = formats::import_into(s, request); });
  }
  for (const auto& message : result.skipped) std::cerr << "pairlab: skipped " << message << "\n";
  for (const auto& message : result.warnings) std::cerr << "pairlab: warning: " << message << "\n";
  std::cout << result.summary << " into " << study << result.details << "\n";
  return true;
}

bool export_other_format(const FormatChoice& choice, const std::string& study_path,
                         const std::string& folder, const std::vector<std::string>& takes,
                         bool with_notes) {
  const formats::Format* format = formats::find_format(choice.format);
  if (!format) throw pairlab::UsageError("no export format '" + choice.format + "'");
  for (const auto& entry : choice.options) {
    const std::string& name = entry.first;  // clang 14 cannot capture a structured binding
    const auto& own = format->export_options;
    if (std::none_of(own.begin(), own.end(), [&](const auto& o) { return o.name == name; })) {
      throw pairlab::UsageError("--" + name + " is not an option of --format " + choice.format);
    }
  }
  if (choice.format == "csv") return false;
  Study study = open_study(study_path, StudyAccess::ReadOnly);
  formats::ExportRequest request;
  request.format = choice.format;
  request.folder = folder;
  request.takes = take_ids(study, study_path, takes);
  request.include_interrupted = choice.include_interrupted;
  request.notes = with_notes;
  request.options = choice.options;
  request.progress = progress_bar("takes");
  const auto result = formats::export_from(study, request);
  std::cout << result.summary << result.details
            << include_interrupted_hint(result.interrupted_left_out) << "\n";
  return true;
}

}  // namespace pairlab::cli
