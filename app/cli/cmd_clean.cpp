// pairlab clean STUDY TAKE swap|trim|fill-gaps|smooth|mirror|undo|list: a take's cleaning
// recipe. Steps are stored, never applied to the recorded frames. `--every-take` in place of
// TAKE adds a step to every take's recipe at once (a study of thousands of tracked takes).
#include <iostream>
#include <memory>

#include "annotate/recipe.h"
#include "annotate/records.h"
#include "app/cli/annotate_util.h"
#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "dataset/errors.h"

namespace pairlab::cli {
namespace {

using namespace pairlab::annotate;

struct CleanArgs {
  std::string study;
  std::string take;
  bool every_take = false;
  std::string annotator;
  std::string range;
  int max_gap = 5;
  std::string filter = "savitzky-golay";
  int window = 7;
  int order = 2;
  double min_cutoff = 1.0;
  double beta = 0.5;
  double d_cutoff = 1.0;
  float plane_x = 0.0f;
  int position = 0;
};

CLI::App* operation(CLI::App* parent, const char* name, const char* help, CleanArgs& args) {
  auto* cmd = parent->add_subcommand(name, help);
  cmd->add_option("--annotator", args.annotator, "Your name")->required();
  return cmd;
}

// The one take TAKE names; refused with --every-take (undo and list work on one take's recipe).
Take one_take(const Study& study, const CleanArgs& args, const std::string& operation) {
  if (args.every_take && !args.take.empty())
    throw UsageError("clean: name a take or give --every-take, not both");
  if (args.every_take)
    throw UsageError("clean " + operation + " works on one take's recipe: name the take");
  if (args.take.empty()) throw UsageError("clean: name a take (or give --every-take)");
  return find_take_arg(study, args.take);
}

void store(const CleanArgs& args, const std::function<CleaningStep()>& make) {
  Study study = open_study(args.study);
  const CleaningStep step = make();
  if (args.every_take && args.take.empty()) {
    const int takes = add_cleaning_to_every_take(study, step, args.annotator);
    std::cout << "added " << step.operation << " " << step.parameters << " to the recipes of "
              << takes << " takes\n";
    return;
  }
  const Take take = one_take(study, args, step.operation);
  add_cleaning(study, take.id, step, args.annotator);
  const auto steps = study.cleaning_steps(take.id);
  std::cout << "take " << take.key << ": added step " << steps.back().position << " "
            << step.operation << " " << step.parameters << "; the cleaned take has "
            << cleaned_frames(study, take.id).size() << " frames\n";
}

void register_clean(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "clean", "Add to a take's cleaning recipe (the recorded frames never change)");
  cmd->require_subcommand(1);
  auto args = std::make_shared<CleanArgs>();
  // STUDY TAKE come before the operation: `pairlab clean demo.pairlab T1 trim 10:80`.
  cmd->add_option("study", args->study, "Study file")->required();
  cmd->add_option("take", args->take, "Take key or id");
  cmd->add_flag("--every-take", args->every_take,
                "Add the step to every take's recipe instead, all or none (not for undo or list)");

  operation(cmd, "swap", "Swap persons A and B", *args)->callback([args] {
    store(*args, [] { return swap_persons_step(); });
  });

  auto* trim = operation(cmd, "trim", "Keep frames START..END (inclusive)", *args);
  trim->add_option("range", args->range, "START:END in the take's numbering")->required();
  trim->callback([args] {
    store(*args, [&] {
      const auto [start, end] = parse_trim(args->range);
      return trim_step(start, end);
    });
  });

  auto* fill = operation(cmd, "fill-gaps", "Interpolate short runs of untracked joints", *args);
  number_option(fill, "--max-gap", args->max_gap, "Longest run filled, in frames (default 5)", 1,
                100000);
  fill->callback([args] { store(*args, [&] { return fill_gaps_step(args->max_gap); }); });

  auto* smooth = operation(cmd, "smooth", "Smooth the joints (Savitzky-Golay or one-euro)", *args);
  smooth->add_option("--filter", args->filter, "savitzky-golay (default) or one-euro");
  number_option(smooth, "--window", args->window, "Savitzky-Golay window, odd, frames (7)", 1,
                1001);
  number_option(smooth, "--order", args->order, "Savitzky-Golay polynomial order (2)", 0, 10);
  number_option(smooth, "--min-cutoff", args->min_cutoff, "one-euro minimum cut-off, Hz (1.0)", 0.0,
                1000.0, true);
  number_option(smooth, "--beta", args->beta, "one-euro speed coefficient (0.5)", 0.0, 1000.0);
  number_option(smooth, "--d-cutoff", args->d_cutoff, "one-euro derivative cut-off, Hz (1.0)", 0.0,
                1000.0, true);
  smooth->callback([args] {
    store(*args, [&] {
      SmoothingParameters p;
      p.filter = args->filter;
      p.window = args->window;
      p.order = args->order;
      p.min_cutoff_hz = args->min_cutoff;
      p.beta = args->beta;
      p.d_cutoff_hz = args->d_cutoff;
      return smooth_step(p);
    });
  });

  auto* mirror = operation(cmd, "mirror", "Mirror left and right (hand labels follow)", *args);
  number_option(mirror, "--plane-x", args->plane_x, "Mirror plane x = this, metres (0)", -100.0,
                100.0);
  mirror->callback([args] { store(*args, [&] { return mirror_step(args->plane_x); }); });

  auto* undo = operation(cmd, "undo", "Deactivate the step at a position of the recipe", *args);
  number_option(undo, "position", args->position, "Step position (see: clean list)", 1, 1000000)
      ->required();
  undo->callback([args] {
    Study study = open_study(args->study);
    const Take take = one_take(study, *args, "undo");
    undo_cleaning(study, take.id, args->position, args->annotator);
    std::cout << "take " << take.key << ": step " << args->position << " undone\n";
  });

  auto* list = cmd->add_subcommand("list", "Show a take's cleaning recipe and its history");
  list->callback([args] {
    Study study = open_study(args->study);
    const Take take = one_take(study, *args, "list");
    TextTable table({"position", "operation", "parameters", "active", "annotator", "time"});
    for (const auto& s : study.cleaning_history(take.id)) {
      table.add({std::to_string(s.position), s.operation, s.parameters, s.active ? "yes" : "no",
                 s.annotator, s.created_at});
    }
    table.print(std::cout);
    std::cout << study.cleaning_steps(take.id).size() << " steps in force, "
              << cleaned_frames(study, take.id).size() << " of " << take.frame_count
              << " frames after cleaning\n";
  });
}

}  // namespace
PAIRLAB_COMMAND(register_clean);
}  // namespace pairlab::cli
