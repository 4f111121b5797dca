// pairlab copy SRC DST: a study between a file and a PostgreSQL server (either way), the same
// rows, ids, times and bytes, from one snapshot of the source and checked row for row against
// it. A new file is built aside and named only when whole; a copy to a server that was
// interrupted is finished by running it again (dataset/study_copy.h).
#include <iostream>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "dataset/study.h"
#include "dataset/study_copy.h"

namespace pairlab::cli {
namespace {

void register_copy(CLI::App& root) {
  auto places = std::make_shared<std::pair<std::string, std::string>>();
  auto* cmd = root.add_subcommand(
      "copy", "Copy a study between a file and a server (postgresql://...), resumable");
  cmd->add_option("source", places->first, "Study file or server URI to copy")->required();
  cmd->add_option("destination", places->second,
                  "Study file or server URI (new, or an unfinished copy of SOURCE)")
      ->required();
  cmd->callback([places] {
    { open_study(places->first, StudyAccess::ReadOnly); }  // the usual message for a typo
    const StudyLocation source = StudyLocation::parse(places->first);
    const StudyLocation destination = StudyLocation::parse(places->second);
    // Each table as it starts, so a long copy shows where it is (and where it stopped).
    const StudyCopyReport report = copy_study(source, destination, [](const std::string& table) {
      std::cout << "copying " << table << std::endl;
    });
    std::cout << "copied " << places->first << " to " << places->second << " (" << report.takes
              << " takes; " << report.rows_copied << " rows written, " << report.rows_kept
              << " already there; " << report.rows_compared
              << " rows compared equal to one snapshot of the source)\n";
  });
}

PAIRLAB_COMMAND(register_copy);

}  // namespace
}  // namespace pairlab::cli
