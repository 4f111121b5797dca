// pairlab crossval: participant-disjoint K-fold cross-validation over training sizes, methods
// and augmentation, every run stored; a summary table, CSV and a learning-curve PNG.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "app/cli/flag_refusal.h"
#include "app/cli/hyper_flags.h"
#include "app/cli/learning_curve_png.h"
#include "app/cli/work_submit.h"
#include "dataset/errors.h"
#include "trainer/crossval.h"

namespace pairlab::cli {
namespace {

std::vector<std::string> comma_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// The method table's compared-by-default methods, as --methods would name them.
std::string default_methods_text() {
  std::string text;
  for (trainer::Method m : trainer::methods_compared_by_default())
    text += (text.empty() ? "" : ",") + trainer::method_code(m);
  return text;
}

std::vector<int> parse_sizes(const std::string& text) {
  try {
    return trainer::parse_train_sizes(text);
  } catch (const RefusedInput& e) {
    throw CLI::ValidationError("--train-sizes", e.what());
  }
}

std::string cell(double v, int digits = 2) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string with_interval(const trainer::Interval& i) {
  return cell(i.mean) + " [" + cell(i.low) + ", " + cell(i.high) + "]";
}

// The table on stdout, and the CSV and the PNG where asked, of a run or of a stored one.
void report(const std::vector<trainer::CrossvalRow>& rows, int folds, const std::string& study,
            const std::string& csv, const std::string& plot) {
  const auto summary = trainer::summarise(rows);
  TextTable table({"method", "augment", "size", "train takes", "folds", "RMSE cm [95%]",
                   "hand error cm [95%]", "contact-frame error"});
  for (const auto& s : summary) {
    table.add({trainer::method_code(s.method), s.augment ? "on" : "off",
               trainer::size_label(s.size), cell(s.train_takes, 1), std::to_string(s.rmse_cm.n),
               with_interval(s.rmse_cm), with_interval(s.hand_error_cm),
               cell(s.contact_frame_error.mean)});
  }
  table.print(std::cout);
  if (!csv.empty()) {
    std::ofstream out(csv, std::ios::trunc);
    out << trainer::crossval_csv(rows, summary);
    if (!out) throw std::runtime_error(csv + ": cannot write");
  }
  if (!plot.empty()) {
    write_learning_curve_png(summary, plot,
                             "PairLab learning curve: " + std::to_string(folds) +
                                 " participant-disjoint folds of " + study);
  }
}

// --stored: the cross-validation with these folds and seed, as the study keeps it.
void report_stored(const std::string& path, int folds, unsigned seed, const std::string& csv,
                   const std::string& plot) {
  const Study study = open_study(path, StudyAccess::ReadOnly);
  std::string kept;
  for (const auto& stored : trainer::stored_crossvals(study)) {
    if (stored.folds == folds && stored.seed == seed) {
      // A queued one says how far its workers are; the table has the cells done so far.
      if (stored.queued.total() > 0)
        std::cout << "runs: " << trainer::counts_text(stored.queued) << "\n";
      return report(stored.rows, folds, path, csv, plot);
    }
    kept += (kept.empty() ? "" : ", ") + std::to_string(stored.folds) + " folds seed " +
            std::to_string(stored.seed);
  }
  throw RefusedInput(path + " keeps no cross-validation with " + std::to_string(folds) +
                     " folds and seed " + std::to_string(seed) + " (it keeps " +
                     (kept.empty() ? std::string("none") : kept) + ")");
}

void register_crossval(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "crossval", "Participant-disjoint cross-validation: a learning curve per method");
  struct Args {
    std::string study, sizes = trainer::kDefaultTrainSizes, methods, augment = "both",
                       labels = "adjudicated-or-sole", csv, plot, hyper_json;
    int folds = 5;
    unsigned seed = 1;
    bool stored = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("study", args->study, "study file")->required();
  number_option(cmd, "--folds", args->folds, "folds (participant-disjoint)", 2, 100);
  cmd->add_option("--train-sizes", args->sizes, "training takes per run, e.g. 9,24,48,all");
  cmd->add_option("--methods", args->methods,
                  "comma-separated method codes (default: " + default_methods_text() + ")");
  cmd->add_option("--augment", args->augment, "on | off | both")
      ->check(CLI::IsMember({"on", "off", "both"}));
  cmd->add_option("--labels", args->labels, "label policy, as for train");
  // Every hyper-parameter but --augment (crossval's own, above) and --seed (below).
  const auto hyper_flags =
      std::make_shared<HyperFlags>(cmd, std::set<std::string>{"augment", "seed"});
  number_option(cmd, "--seed", args->seed, "seed of the folds' training order and of every run");
  cmd->add_option("--hyper", args->hyper_json,
                  "hyper-parameters as JSON over each method's defaults (flags override)");
  cmd->add_option("--csv", args->csv, "write every fold's row and the summary as CSV");
  cmd->add_option("--plot", args->plot, "write the learning curve as a PNG");
  cmd->add_flag("--stored", args->stored,
                "train nothing: report the study's stored cross-validation of --folds and --seed "
                "(with its queued runs' pending / running / done / failed counts)");
  auto work = std::make_shared<WorkOptions>();
  add_work_options(cmd, *work);
  cmd->callback([=] {
    if (args->stored)
      return report_stored(args->study, args->folds, args->seed, args->csv, args->plot);
    trainer::CrossvalRequest request;
    request.folds = args->folds;
    request.train_sizes = parse_sizes(args->sizes);
    if (cmd->count("--methods") == 0) request.methods = trainer::methods_compared_by_default();
    for (const std::string& code : comma_list(args->methods)) {
      try {
        request.methods.push_back(trainer::method_from_code(code));
      } catch (const std::exception& e) {
        refuse_flag("--methods", e);
      }
    }
    if (request.methods.empty()) throw CLI::ValidationError("--methods", "no methods given");
    request.augment = args->augment == "both" ? std::vector<bool>{false, true}
                      : args->augment == "on" ? std::vector<bool>{true}
                                              : std::vector<bool>{false};
    request.labels = annotate::LabelPolicy::from_code(args->labels);
    request.seed = args->seed;
    std::vector<std::string> codes;
    for (trainer::Method m : request.methods) codes.push_back(trainer::method_code(m));
    hyper_flags->refuse_unused(codes);
    request.hyper = [=](trainer::Method m) {
      auto hp = args->hyper_json.empty()
                    ? trainer::default_hyperparameters(m)
                    : trainer::hyperparameters_over_defaults(m, args->hyper_json);
      hyper_flags->apply(hp, trainer::method_code(m));
      hp.seed = args->seed;
      return hp;
    };
    for (trainer::Method m : request.methods) trainer::check_hyperparameters(request.hyper(m));
    if (work->queued()) {
      int queued = 0, claimable = 0;
      {
        Study study = open_study(args->study);
        queued = static_cast<int>(trainer::queue_crossval(study, request).size());
        claimable = trainer::count_states(study.pending_runs()).pending;
      }
      hand_to_workers(args->study, *work, queued, claimable);
      if (!work->slurm) report_stored(args->study, args->folds, args->seed, args->csv, args->plot);
      return;
    }
    Study study = open_study(args->study);
    const auto rows = trainer::run_crossval(
        study, request, [](const std::string& what) { std::cerr << what << "\n"; });
    report(rows, args->folds, args->study, args->csv, args->plot);
  });
}

}  // namespace

PAIRLAB_COMMAND(register_crossval);

}  // namespace pairlab::cli
