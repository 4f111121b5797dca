// pairlab sweep: one run per point of a hyper-parameter grid on one split, queued as pending
// runs and trained by `pairlab work` processes: local ones (--jobs, one by default) or a Slurm
// array job (--slurm). A table of the points and their test errors once they are trained.
#include <cstdio>
#include <iostream>
#include <map>
#include <tuple>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "app/cli/flag_refusal.h"
#include "app/cli/hyper_flags.h"
#include "app/cli/work_submit.h"
#include "dataset/errors.h"
#include "trainer/pending_runs.h"
#include "trainer/run_configuration.h"
#include "trainer/sweep.h"

namespace pairlab::cli {
namespace {

std::string cell(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// Each point's pending run as the study keeps it: its state and, when done, its test errors.
void report(const std::string& path, const std::vector<trainer::SweepPoint>& points) {
  const Study study = open_study(path, StudyAccess::ReadOnly);
  std::map<std::tuple<Id, std::string, std::string, unsigned>, PendingRun> latest;
  for (const PendingRun& p : study.pending_runs())
    latest[{p.split_id, p.method, p.hyperparameters, p.seed}] = p;  // the newest counts
  std::vector<std::string> header;
  for (const auto& [key, value] : points.front().values) header.push_back(key);
  for (const char* h : {"run", "state", "RMSE cm", "hand error cm"}) header.push_back(h);
  TextTable table(header);
  const Id split_id = study.find_split(points.front().request.split)->id;
  static const char* kStates[] = {"pending", "running", "done", "failed"};
  std::vector<PendingRun> mine;
  for (const auto& point : points) {
    std::vector<std::string> row;
    for (const auto& [key, value] : point.values) row.push_back(value);
    const auto& r = point.request;
    const auto found =
        latest.find({split_id, trainer::method_code(r.method),
                     trainer::RunConfiguration{r.hyper, r.labels, r.clips, std::nullopt}.to_json(),
                     r.hyper.seed});
    if (found == latest.end()) continue;
    const PendingRun& p = found->second;
    mine.push_back(p);
    row.push_back(p.run_id ? std::to_string(*p.run_id) : "-");
    row.push_back(kStates[static_cast<int>(p.state)]);
    std::string rmse = "-", hand = "-";
    if (p.state == PendingRun::State::Done) {
      for (const Metric& m : study.metrics(*p.run_id)) {
        if (m.take_id || m.variant != trainer::start_pose_code(trainer::StartPose::TrueFirstFrame))
          continue;
        if (m.name == "rmse_cm") rmse = cell(m.value);
        if (m.name == "hand_error_cm") hand = cell(m.value);
      }
    }
    row.push_back(rmse);
    row.push_back(hand);
    table.add(row);
  }
  std::cout << "runs: " << trainer::counts_text(trainer::count_states(mine)) << "\n";
  table.print(std::cout);
}

void register_sweep(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "sweep", "One run per point of a hyper-parameter grid on a split, trained by workers");
  struct Args {
    std::string study, split, method = trainer::method_code(trainer::Method()), grid,
                              labels = "adjudicated-or-sole", hyper_json;
    unsigned seed = 1;
    int threads = 0;
    bool stored = false;
  };
  auto args = std::make_shared<Args>();
  auto work = std::make_shared<WorkOptions>();
  cmd->add_option("study", args->study, "study file or server")->required();
  cmd->add_option("--split", args->split, "split every run trains and is tested on")->required();
  cmd->add_option("--method", args->method, trainer::method_codes_text());
  cmd->add_option("--grid", args->grid,
                  "hyper-parameters and their values, e.g. 'hidden=32,64,128;lr=1e-3,3e-3'")
      ->required();
  cmd->add_option("--labels", args->labels, "label policy, as for train");
  cmd->add_option("--hyper", args->hyper_json,
                  "hyper-parameters as JSON over the method's defaults (the grid overrides)");
  number_option(cmd, "--seed", args->seed, "seed of every run");
  auto* threads = number_option(cmd, "--threads", args->threads, "threads per run", 1, 64);
  cmd->add_flag("--stored", args->stored,
                "train nothing: show the sweep's runs as the study keeps them");
  add_work_options(cmd, *work);
  cmd->callback([=] {
    trainer::RunRequest base;
    base.method = method_of_flag(args->method);
    base.split = args->split;
    base.labels = annotate::LabelPolicy::from_code(args->labels);
    // --hyper's keys are given as train's are, so the study-size rule leaves them as typed.
    base.hyper = args->hyper_json.empty()
                     ? trainer::default_hyperparameters(base.method)
                     : trainer::hyperparameters_over_defaults(base.method, args->hyper_json);
    base.hyper.seed = args->seed;
    if (threads->count() > 0) base.hyper.threads = args->threads;
    std::vector<trainer::GridAxis> grid;
    std::vector<trainer::SweepPoint> points;
    try {
      grid = trainer::parse_grid(args->grid);
    } catch (const std::exception& e) {
      // The grid's own text is a usage error already naming --grid (trainer/sweep.cpp), rethrown
      // as it is.
      refuse_flag("--grid", e);
    }
    // A key the method does not read would make runs that differ in nothing (as a flag would).
    for (const trainer::GridAxis& axis : grid) {
      refuse_unread("--grid " + axis.key, *trainer::hyper_field(axis.key), {args->method});
    }
    try {
      points = trainer::sweep_points(base, grid);
    } catch (const std::exception& e) {
      // A point the hyper-parameters refuse is said as the flag's.
      refuse_flag("--grid", e);
    }
    if (args->stored) return report(args->study, points);
    int queued = 0, claimable = 0;
    {
      Study study = open_study(args->study);
      if (!study.find_split(args->split))
        throw RefusedInput("no split named '" + args->split + "' in " + args->study);
      std::vector<trainer::RunRequest> requests;
      for (const auto& p : points) requests.push_back(p.request);
      queued = static_cast<int>(trainer::queue_runs(study, requests).size());
      claimable = trainer::count_states(study.pending_runs()).pending;
    }
    WorkOptions options = *work;
    if (!options.queued()) options.jobs = 1;  // one worker: this machine, one run at a time
    hand_to_workers(args->study, options, queued, claimable);
    if (!options.slurm) report(args->study, points);
  });
}

}  // namespace

PAIRLAB_COMMAND(register_sweep);

}  // namespace pairlab::cli
