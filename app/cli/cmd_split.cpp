// pairlab split STUDY: a train/test split of the complete takes, stored in the study; --list
// the study's splits; --show NAME the takes of one, a line per take (its side and key, by key:
// two studies of the same takes compare with diff); --delete NAME one that no training run uses.
#include <algorithm>
#include <iostream>
#include <memory>
#include <utility>
#include <vector>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "dataset/split.h"

namespace pairlab::cli {
namespace {

void register_split(CLI::App& root) {
  auto* cmd = root.add_subcommand("split", "Split the complete takes into train and test (3:1)");
  auto study_path = std::make_shared<std::string>();
  auto options = std::make_shared<SplitOptions>();
  auto kind = std::make_shared<std::string>("stratified");
  auto list = std::make_shared<bool>(false);
  auto remove = std::make_shared<std::string>();
  auto show = std::make_shared<std::string>();
  cmd->add_option("study", *study_path, "Study file")->required();
  cmd->add_option("--name", options->name, "Split name (default: <kind>-<seed>)");
  cmd->add_option("--kind", *kind, "stratified (by condition) or participant-disjoint")
      ->check(CLI::IsMember({"stratified", "participant-disjoint"}))
      ->capture_default_str();
  number_option(cmd, "--seed", options->seed, "Seed of the shuffle")->capture_default_str();
  number_option(cmd, "--test-fraction", options->test_fraction, "Share of takes in test", 0.01,
                0.99)
      ->capture_default_str();
  auto* list_flag = cmd->add_flag("--list", *list, "List the study's splits instead");
  auto* delete_option =
      cmd->add_option("--delete", *remove,
                      "Delete the split of this name instead (refused while training runs use it)")
          ->excludes(list_flag);
  cmd->add_option("--show", *show,
                  "List the takes of the split of this name instead: train or test, and the key")
      ->excludes(list_flag)
      ->excludes(delete_option);
  cmd->callback([=] {
    // Listing only reads: it works on read-only media and beside a writer.
    const bool reads = *list || !show->empty();
    Study study = open_study(*study_path, reads ? StudyAccess::ReadOnly : StudyAccess::ReadWrite);
    if (!show->empty()) {
      const auto split = study.find_split(*show);
      if (!split) throw UsageError("no split named '" + *show + "' in " + *study_path);
      std::vector<std::pair<std::string, const char*>> takes;
      for (const Id id : split->train) takes.emplace_back(study.take(id).key, "train");
      for (const Id id : split->test) takes.emplace_back(study.take(id).key, "test");
      std::sort(takes.begin(), takes.end());
      for (const auto& [key, side] : takes) std::cout << side << ' ' << terminal_safe(key) << '\n';
      return;
    }
    if (!remove->empty()) {
      const auto split = study.find_split(*remove);
      if (!split) throw UsageError("no split named '" + *remove + "' in " + *study_path);
      try {
        study.delete_split(*remove);
      } catch (const StudyError& e) {
        throw UsageError(std::string(e.what()) + " in " + *study_path);
      }
      std::cout << "deleted split " << terminal_safe(split->name) << " (" << split->train.size()
                << " train, " << split->test.size() << " test takes; the takes stay)\n";
      return;
    }
    if (*list) {
      TextTable table({"split", "kind", "seed", "train", "test", "created"});
      for (const auto& s : study.splits()) {
        table.add({s.name, split_kind_code(s.kind), std::to_string(s.seed),
                   std::to_string(s.train.size()), std::to_string(s.test.size()), s.created_at});
      }
      table.print(std::cout);
      return;
    }
    options->kind = split_kind_from_code(*kind);
    const Split split = write_split(study, *options);
    std::cout << "split " << terminal_safe(split.name) << ": " << split.train.size() << " train, "
              << split.test.size() << " test takes (" << split_kind_code(split.kind) << ", seed "
              << split.seed << ")\n";
  });
}

}  // namespace
PAIRLAB_COMMAND(register_split);
}  // namespace pairlab::cli
