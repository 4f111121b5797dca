// pairlab plan STUDY: write the recording plan for the study's participants, show it, extend
// it for participants who joined later (--extend) or re-plan its cells without takes (--replan).
#include <iostream>
#include <map>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "dataset/plan.h"
#include "dataset/plan_change.h"

namespace pairlab::cli {
namespace {

struct PlanArgs {
  std::string study;
  bool show = false;
  bool extend = false;
  bool replan = false;
  bool pairing_given = false;
  bool repetitions_given = false;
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

// What a user who ran `pairlab plan` on a planned study can do instead.
std::string already_planned(const std::string& path, const PlanState& state) {
  const auto outside = participants_outside_plan(state);
  std::string text =
      path + " already has a plan of " + std::to_string(state.cells.size()) + " cells; ";
  if (!outside.empty()) {
    std::string codes;
    for (std::size_t i = 0; i < outside.size() && i < 5; ++i) {
      codes += (i ? ", " : "") + outside[i].code;
    }
    if (outside.size() > 5) codes += " and " + std::to_string(outside.size() - 5) + " more";
    text += "--extend adds pairings for the participants not in it (" + codes + "), ";
  }
  return text + "--replan --repetitions N changes its cells without takes";
}

void write(const PlanArgs& args) {
  Study study = open_study(args.study);
  if (args.extend || args.replan) {
    PlanUpdate update;
    update.kind = args.extend ? PlanChangeKind::Extend : PlanChangeKind::Replan;
    if (args.pairing_given) update.pairing = pairing_rule_from_code(args.pairing);
    if (args.repetitions_given) update.repetitions = args.repetitions;
    if (args.total >= 0) update.total = args.total;
    std::cout << update_plan(study, update).summary() << "\n";
    return;
  }
  const auto participants = study.participants().size();
  if (participants < 2) {
    throw UsageError(args.study + " has " + std::to_string(participants) +
                     " participants; a plan needs at least 2 (pairlab participants add)");
  }
  if (!study.plan_cells().empty()) throw UsageError(already_planned(args.study, plan_state(study)));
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
  auto* show =
      cmd->add_flag("--show", args->show, "List the plan's cells instead of writing a plan");
  auto* extend = cmd->add_flag(
      "--extend", args->extend,
      "Add pairings for the participants not in the plan (by its pairing rule, or --pairing), "
      "their cells appended; the cells there are stay as they are");
  auto* replan = cmd->add_flag("--replan", args->replan,
                               "Lay the plan's pairings out again for --repetitions (or --total): "
                               "missing cells appended, cells without takes it no longer has "
                               "removed; refused when such a cell has takes");
  extend->excludes(show);
  replan->excludes(show);
  replan->excludes(extend);
  auto* pairing = cmd->add_option("--pairing", args->pairing, "Pairing rule: ring or all-pairs")
                      ->check(CLI::IsMember({"ring", "all-pairs"}))
                      ->capture_default_str();
  auto* repetitions =
      number_option(cmd, "--repetitions", args->repetitions,
                    "Most takes per pairing and condition (--extend, --replan: default the "
                    "plan's)",
                    1, 1000)
          ->capture_default_str();
  auto* total = number_option(
      cmd, "--total", args->total,
      "Takes in the plan (default: 636 for the paper's 22 participants, else all)", 1, 10000000);
  total->excludes(extend);
  pairing->excludes(replan);
  cmd->callback([args, pairing, repetitions] {
    args->pairing_given = pairing->count() > 0;
    args->repetitions_given = repetitions->count() > 0;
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
