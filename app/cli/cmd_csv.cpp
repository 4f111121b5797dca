// pairlab import|export STUDY FOLDER: PairLab CSV v1 (docs/csv.md).
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "app/cli/formats_dispatch.h"
#include "dataset/csv.h"
#include "formats/export_takes.h"

namespace pairlab::cli {
namespace {

struct CsvArgs {
  std::string study;
  std::string folder;
  std::vector<std::string> takes;  // keys; empty: all
  bool no_annotations = false;
  bool with_notes = false;
};

void register_csv(CLI::App& root) {
  auto args = std::make_shared<CsvArgs>();

  auto* import = root.add_subcommand(
      "import", "Import a PairLab CSV folder (takes.csv, frames.csv, annotations.csv)");
  import->add_option("study", args->study, "Study file (created if missing)")->required();
  import->add_option("folder", args->folder, "CSV folder")->required()->check(CLI::ExistingPath);
  // Other formats: cmd_formats.cpp.
  auto import_format = add_import_format(*import);
  import->callback([args, import_format] {
    if (import_other_format(*import_format, args->study, args->folder)) return;
  const bool fresh = !std::filesystem::exists(args->study);
  if (fresh) {
    StudyInfo info;
    info.name = std::filesystem::path(args->folder).filename().string();
    // Whole or not at all: a bad folder must not leave an empty study behind.
    CsvImportReport report;
    Study::build(args->study, info, [&](Study& study) {
      report = import_csv(study, args->folder, progress_bar("CSV files"));
    });
    std::cout << "imported " << report.takes << " takes, " << report.frames << " frames, "
              << report.annotations << " annotations (" << report.participants_created
              << " participants created) into " << args->study << "\n";
    return;
  }
  Study study = open_study(args->study);
  const CsvImportReport report = import_csv(study, args->folder, progress_bar("CSV files"));
  std::cout << "imported " << report.takes << " takes, " << report.frames << " frames, "
            << report.annotations << " annotations (" << report.participants_created
            << " participants created) into " << args->study << "\n";
});

auto* exporter = root.add_subcommand("export", "Export takes to a PairLab CSV folder");
exporter->add_option("study", args->study, "Study file")->required();
exporter
    ->add_option("folder", args->folder,
                 "CSV folder: new, empty, or an earlier export (replaced as a whole when "
                 "the new one is complete)")
    ->required();
exporter->add_option("--take", args->takes, "Export only these take keys (repeatable)");
exporter->add_flag("--no-annotations", args->no_annotations, "Leave out annotations.csv");
exporter->add_flag("--with-notes", args->with_notes,
                   "Include the free-text notes of participants and annotations (CSV) and of "
                   "annotations (ELAN); left out by default: they may identify people");
auto export_format = add_export_format(*exporter);
exporter->callback([args, export_format] {
  if (export_other_format(*export_format, args->study, args->folder, args->takes, args->with_notes))
    return;
  Study study = open_study(args->study, StudyAccess::ReadOnly);
  CsvExportOptions options;
  options.annotations = !args->no_annotations;
  options.notes = args->with_notes;
  options.progress = progress_bar("takes");
  std::optional<std::vector<Id>> named;
  if (!args->takes.empty()) {
    std::vector<Id> ids;
    for (const auto& key : args->takes) {
      auto take = study.find_take(key);
      if (!take) throw UsageError("no take '" + key + "' in " + args->study);
      ids.push_back(take->id);
    }
    named = ids;
  }
  const auto choice =
      formats::choose_export_takes(study, named, export_format->include_interrupted);
  options.takes = choice.takes;
  const CsvExportReport report = export_csv(study, args->folder, options);
  std::cout << "exported " << report.takes << " takes, " << report.frames << " frames, "
            << report.annotations << " annotations, " << report.participants << " participants"
            << (args->with_notes ? " with notes" : "") << " to " << args->folder
            << formats::left_out_text(choice)
            << include_interrupted_hint(choice.interrupted_left_out) << "\n";
});
}  // namespace

}  // namespace pairlab::cli
PAIRLAB_COMMAND(register_csv);
}  // namespace pairlab::cli
