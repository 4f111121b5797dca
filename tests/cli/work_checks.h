// What the tests of queued training (work_command_test, slurm_crossval_test) check on a study:
// that every queued run was trained once, and that two studies hold the same results.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <tuple>

#include "dataset/study.h"
#include "tests/support/simulated_study.h"

namespace pairlab::work_checks {

// Four runs of a second or so each.
inline constexpr const char* kTinyCrossval =
    " --folds 2 --train-sizes 2,all --methods vogt --augment off --epochs 1 "
    "--labels simulator";
// Two runs of several seconds each, long enough to be stopped while they train.
inline constexpr const char* kSlowCrossval =
    " --folds 2 --train-sizes all --methods vogt --augment off --epochs 40 --patience 40 "
    "--labels simulator";

inline void make_study(const std::string& path) {
  Study study = Study::create(path, StudyInfo{});
  test_support::add_simulated_takes(study, 16, 5);
}

// Every complete run's metrics by (split, method, metric, variant, take).
using Cell = std::tuple<std::string, std::string, std::string, std::string, Id>;
inline std::map<Cell, double> stored_metrics(const std::string& path) {
  const Study study = Study::open(path, StudyAccess::ReadOnly);
  std::map<Cell, double> out;
  for (const TrainingRun& run : study.runs()) {
    if (run.status != RunStatus::Complete) continue;
    const std::string split = study.split(run.split_id).name;
    for (const Metric& m : study.metrics(run.id))
      out[{split, run.method, m.name, m.variant, m.take_id.value_or(0)}] = m.value;
  }
  return out;
}

// Each queued run trained exactly once: done, by its own complete run, and no other run
// complete.
inline void expect_each_run_trained_once(const std::string& path) {
  const Study study = Study::open(path, StudyAccess::ReadOnly);
  const auto pending = study.pending_runs();
  ASSERT_FALSE(pending.empty());
  int complete = 0;
  for (const TrainingRun& run : study.runs()) complete += run.status == RunStatus::Complete;
  EXPECT_EQ(complete, static_cast<int>(pending.size()));
  for (const PendingRun& p : pending) {
    EXPECT_EQ(p.state, PendingRun::State::Done) << "pending run " << p.id;
    ASSERT_TRUE(p.run_id);
    EXPECT_EQ(study.run(*p.run_id).status, RunStatus::Complete);
  }
}

}  // namespace pairlab::work_checks
