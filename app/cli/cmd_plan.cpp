// pairlab plan STUDY: write the recording plan for the study's participants, or show it.
#include <iostream>
#include <map>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "dataset/plan.h"

namespace pairlab::cli {
namespace {

struct PlanArgs {
  std::string study;
  bool show = false;
  std::string pairing = "ring";
  int repetitions = 2;
  int total = -1;  // -1: the paper's 636 when there are 22 participants, else the full grid
};

void show_plan(const Study& study) {
  std::map<Id, std::string> code;
  for (const auto& p : study.participants()) code[p.id] = p.code;
  std::map<Id, Pairing> pairings;
  for (const auto& p : study.pairings()) pairings[p.id] = p;
  TextTable table({"cell", "position", "pairing", "condition", "repetition", "status", "takes"});
  for (const auto& cell : study.plan_cells()) {
    const Pairing& pairing = pairings.at(cell.pairing_id);
    table.add({std::to_string(cell.id), std::to_string(cell.position),
               code[pairing.participant_a] + "-" + code[pairing.participant_b],
               study.condition(cell.condition_id).code(), std::to_string(cell.repetition),
               cell_status_code(cell.status), std::to_string(study.takes_of_cell(cell.id).size())});
  }
  table.print(std::cout);
}

void write(const PlanArgs& args) {
  Study study = open_study(args.study);
  const auto participants = study.participants().size();
  if (participants < 2) {
    throw UsageError(args.study + " has " + std::to_string(participants) +
                     " participants; a plan needs at least 2 (pairlab participants add)");
  }
  const WrittenPlan written =
      write_study_plan(study, pairing_rule_from_code(args.pairing), args.repetitions,
                       args.total >= 0 ? std::optional<int>(args.total) : std::nullopt);
  std::cout << "planned " << written.cells.size() << " takes over " << written.pairings.size()
            << " pairings (" << args.pairing << ", up to " << args.repetitions << " repetitions)\n";
}

void register_plan(CLI::App& root) {
  auto* cmd = root.add_subcommand("plan", "Write the recording plan, or show it (--show)");
  auto args = std::make_shared<PlanArgs>();
  cmd->add_option("study", args->study, "Study file")->required();
  cmd->add_flag("--show", args->show, "List the plan's cells instead of writing a plan");
  cmd->add_option("--pairing", args->pairing, "Pairing rule: ring or all-pairs")
      ->check(CLI::IsMember({"ring", "all-pairs"}))
      ->capture_default_str();
  cmd->add_option("--repetitions", args->repetitions, "Most takes per pairing and condition")
      ->check(whole_number(1, 1000))
      ->capture_default_str();
  cmd->add_option("--total", args->total,
                  "Takes in the plan (default: 636 for the paper's 22 participants, else all)")
      ->check(whole_number(1, 10000000));
  cmd->callback([args] {
    if (args->show) {
      show_plan(open_study(args->study, StudyAccess::ReadOnly));
    } else {
      write(*args);
    }
  });
}

}  // namespace
PAIRLAB_COMMAND(register_plan);
}  // namespace pairlab::cli
