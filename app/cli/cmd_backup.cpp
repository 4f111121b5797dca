// pairlab backup STUDY COPY: a consistent copy of a study that may be in use (recording,
// annotating), through SQLite's online backup. Copying the file with cp while PairLab has it
// open can give a torn copy, and misses what is still in the -wal beside it.
#include <iostream>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "capture/depth_copy.h"
#include "dataset/study.h"
#include "dataset/study_file.h"

namespace pairlab::cli {
namespace {

void register_backup(CLI::App& root) {
  auto paths = std::make_shared<std::pair<std::string, std::string>>();
  auto* cmd = root.add_subcommand(
      "backup", "Copy a study safely while it may be in use (never overwrites COPY)");
  cmd->add_option("study", paths->first, "Study file")->required();
  cmd->add_option("copy", paths->second, "New file for the copy")->required();
  cmd->callback([paths] {
    study_file::check(paths->first, Study::schema_version());
    {
      // A file in the way of the depth refuses the backup before anything is written.
      const Study source = open_study(paths->first, StudyAccess::ReadOnly);
      capture::plan_depth_copy(paths->first, paths->second, source.takes());
    }
    study_file::backup(paths->first, paths->second);
    const Study copy = open_study(paths->second, StudyAccess::ReadOnly);
    std::cout << "backed up " << paths->first << " to " << paths->second << " ("
              << copy.takes().size() << " takes, " << copy.participants().size()
              << " participants; quick_check ok)\n";
    const auto depth = capture::plan_depth_copy(paths->first, paths->second, copy.takes());
    const std::uintmax_t bytes = capture::copy_depth(depth);
    if (depth.shared && depth.takes_with_depth > 0) {
      std::cout << "the takes' depth stays in " << depth.folder.string()
                << ", which the copy shares with " << paths->first << " (the same folder)\n";
    } else if (!depth.shared && depth.takes_with_depth > 0) {
      std::cout << "copied the depth of " << depth.to_copy.size() << " takes ("
                << (bytes + 512 * 1024) / (1024 * 1024) << " MB) to " << depth.folder.string();
      if (depth.already_there > 0)
        std::cout << "; " << depth.already_there << " were there already, the same bytes";
      std::cout << "\n";
    }
    if (!depth.gone.empty()) {
      std::cout << "not beside the study (moved or deleted?), so not in the copy: the depth of "
                   "take";
      for (const auto& key : depth.gone) std::cout << " " << key;
      std::cout << "\n";
    }
  });
}

PAIRLAB_COMMAND(register_backup);

}  // namespace
}  // namespace pairlab::cli
