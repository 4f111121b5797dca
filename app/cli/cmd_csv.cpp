// pairlab import|export STUDY FOLDER: PairLab CSV v1 (docs/csv.md).
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "app/cli/formats_dispatch.h"
#include "dataset/csv.h"

namespace pairlab::cli {
namespace {

struct CsvArgs {
  std::string study;
  std::string folder;
  std::vector<std::string> takes;  // keys; empty: all
  bool no_annotations = false;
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
      // Built under a temporary name: a bad folder must not leave an empty study behind.
      const std::filesystem::path partial = args->study + ".partial";
      std::filesystem::remove(partial);
      try {
        Study study = Study::create(partial, info);
        const CsvImportReport report = import_csv(study, args->folder);
        std::cout << "imported " << report.takes << " takes, " << report.frames << " frames, "
                  << report.annotations << " annotations (" << report.participants_created
                  << " participants created) into " << args->study << "\n";
      } catch (...) {
        std::filesystem::remove(partial);
        throw;
      }
      std::filesystem::rename(partial, args->study);
      return;
    }
    Study study = open_study(args->study);
    const CsvImportReport report = import_csv(study, args->folder);
    std::cout << "imported " << report.takes << " takes, " << report.frames << " frames, "
              << report.annotations << " annotations (" << report.participants_created
              << " participants created) into " << args->study << "\n";
  });

  auto* exporter = root.add_subcommand("export", "Export takes to a PairLab CSV folder");
  exporter->add_option("study", args->study, "Study file")->required();
  exporter->add_option("folder", args->folder, "CSV folder (created if missing)")->required();
  exporter->add_option("--take", args->takes, "Export only these take keys (repeatable)");
  exporter->add_flag("--no-annotations", args->no_annotations, "Leave out annotations.csv");
  auto export_format = add_export_format(*exporter);
  exporter->callback([args, export_format] {
    if (export_other_format(*export_format, args->study, args->folder, args->takes)) return;
    Study study = open_study(args->study);
    CsvExportOptions options;
    options.annotations = !args->no_annotations;
    if (!args->takes.empty()) {
      std::vector<Id> ids;
      for (const auto& key : args->takes) {
        auto take = study.find_take(key);
        if (!take) throw UsageError("no take '" + key + "' in " + args->study);
        ids.push_back(take->id);
      }
      options.takes = ids;
    }
    const CsvExportReport report = export_csv(study, args->folder, options);
    std::cout << "exported " << report.takes << " takes, " << report.frames << " frames, "
              << report.annotations << " annotations to " << args->folder << "\n";
  });
}

}  // namespace
PAIRLAB_COMMAND(register_csv);
}  // namespace pairlab::cli
