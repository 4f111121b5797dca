// pairlab backup STUDY COPY: a consistent copy of a study that may be in use (recording,
// annotating), through SQLite's online backup. Copying the file with cp while PairLab has it
// open can give a torn copy, and misses what is still in the -wal beside it.
#include <iostream>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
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
    study_file::backup(paths->first, paths->second);
    const Study copy = open_study(paths->second, StudyAccess::ReadOnly);
    std::cout << "backed up " << paths->first << " to " << paths->second << " ("
              << copy.takes().size() << " takes, " << copy.participants().size()
              << " participants; quick_check ok)\n";
  });
}

PAIRLAB_COMMAND(register_backup);

}  // namespace
}  // namespace pairlab::cli
