// pairlab check STUDY: is the study intact? SQLite's integrity check (files) and PairLab's
// invariants (files and servers), each problem on its own located line; exit 1 on damage, so a
// script or a backup job can stop before copying a damaged file over a good one.
#include <iostream>
#include <memory>

#include "app/cli/command.h"
#include "dataset/study.h"
#include "dataset/study_integrity.h"

namespace pairlab::cli {
namespace {

class DamagedStudy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void register_check(CLI::App& root) {
  auto path = std::make_shared<std::string>();
  auto* cmd = root.add_subcommand(
      "check", "Check a study for damage: SQLite's integrity check and PairLab's invariants");
  cmd->add_option("study", *path, "Study file or server URI")->required();
  cmd->callback([path] {
    const StudyCheck check = check_study(*path);
    for (const auto& line : check.sqlite) std::cout << "sqlite: " << line << "\n";
    for (const auto& line : check.invariants) std::cout << "invariant: " << line << "\n";
    if (!check.ok()) {
      throw DamagedStudy(*path + " is damaged: " + std::to_string(check.sqlite.size()) +
                         " SQLite problems, " + std::to_string(check.invariants.size()) +
                         " broken invariants (listed above)");
    }
    std::cout << *path << ": ok (" << check.takes << " takes, " << check.frames << " frames, "
              << check.annotations << " annotation versions)\n";
  });
}

PAIRLAB_COMMAND(register_check);

}  // namespace
}  // namespace pairlab::cli
