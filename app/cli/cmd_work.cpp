// pairlab work: one worker of a queued cross-validation or sweep (docs/cluster.md). Claims a
// pending run, trains it as crossval would, stores it, and takes the next until none is left
// (or --runs are done). SIGTERM (scancel, a job's time limit) or Ctrl-C stores the run being
// trained as cancelled, so another worker claims it again.
#include <atomic>
#include <csignal>
#include <iostream>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "trainer/pending_runs.h"

namespace pairlab::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void stop_working(int) {
  g_stop = true;
}

void register_work(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "work", "Train the study's pending runs (queued by crossval or sweep) until none is left");
  struct Args {
    std::string study;
    int runs = 0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("study", args->study, "study file or server")->required();
  number_option(cmd, "--runs", args->runs, "train at most N runs, then stop", 1, 1000000);
  cmd->callback([=] {
    Study study = open_study(args->study);
    g_stop = false;
    struct sigaction action {};
    action.sa_handler = stop_working;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, nullptr);
    ::sigaction(SIGTERM, &action, nullptr);
    std::string first_failure;
    const auto report = trainer::work_pending_runs(
        study, args->runs,
        [&](const TrainingRun& run) {
          std::cerr << "run " << run.id << ": " << terminal_safe(study.split(run.split_id).name)
                    << ", " << run.method << ", seed " << run.seed << "\n";
        },
        [&](const TrainingRun& run, const std::string& why) {
          if (first_failure.empty())
            first_failure = "run " + std::to_string(run.id) + ": " + terminal_safe(why);
        },
        &g_stop);
    std::cout << "trained " << report.trained << (report.trained == 1 ? " run" : " runs") << ", "
              << report.failed << " failed" << (report.cancelled ? "; cancelled" : "") << "\n";
    if (report.cancelled) std::cout << "the run being trained is claimable again\n";
    if (report.failed > 0) {
      // The runs are stored failed with their reasons (pairlab report shows them).
      throw std::runtime_error(std::to_string(report.failed) +
                               (report.failed == 1 ? " run" : " runs") + " failed in " +
                               args->study + "; the first, " + first_failure);
    }
  });
}

}  // namespace

PAIRLAB_COMMAND(register_work);

}  // namespace pairlab::cli
