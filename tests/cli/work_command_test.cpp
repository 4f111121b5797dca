// `pairlab work` and the queued forms of crossval (docs/cluster.md) through the real program:
// local workers store the curve one process stores, bit for bit; workers racing for one study
// (one of them killed mid-run) never train a run twice; SIGTERM leaves a run claimable again.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <memory>
#include <set>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"
#include "tests/cli/work_checks.h"
#include "trainer/crossval.h"
#include "trainer/method_schema.h"
#include "trainer/pending_runs.h"
#include "trainer/run_configuration.h"

namespace pairlab {
namespace {

using test_support::PairlabProcess;
using test_support::run_pairlab;

using work_checks::expect_each_run_trained_once;
using work_checks::kTinyCrossval;
using work_checks::make_study;
using work_checks::stored_metrics;

TEST(CrossvalCommand, LocalWorkersStoreTheCurveOneProcessStoresBitForBit) {
  testing::ScratchDir dir("pairlab-crossval-jobs");
  const std::string alone = dir / "alone.pairlab", shared = dir / "shared.pairlab";
  make_study(alone);
  make_study(shared);
  const auto one = run_pairlab("crossval " + alone + kTinyCrossval);
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto two = run_pairlab("crossval " + shared + kTinyCrossval + " --jobs 2");
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_NE(two.output.find("queued 4 runs"), std::string::npos) << two.output;
  EXPECT_NE(two.output.find("runs: 0 pending, 0 running, 4 done, 0 failed"), std::string::npos)
      << two.output;
  const auto expected = stored_metrics(alone);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(stored_metrics(shared), expected);  // every value, to the last bit
  expect_each_run_trained_once(shared);

  // Asked again, the curve is there: nothing is queued or trained twice.
  const auto again = run_pairlab("crossval " + shared + kTinyCrossval + " --jobs 2");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("queued 0 runs; 0 to train"), std::string::npos) << again.output;
  expect_each_run_trained_once(shared);
  const auto stored = run_pairlab("crossval " + shared + " --folds 2 --stored");
  EXPECT_NE(stored.output.find("4 done"), std::string::npos) << stored.output;
  // Local workers or a cluster, not both; sbatch's options only with --slurm.
  EXPECT_EQ(run_pairlab("crossval " + shared + " --jobs 2 --slurm").exit_code, 2);
  EXPECT_EQ(run_pairlab("crossval " + shared + " --slurm-args '--time=5'").exit_code, 2);
}

// Several rounds: three workers race for one study's runs while a fourth is killed with its
// first run claimed; every run ends trained once and the workers' counts add up.
TEST(WorkCommand, WorkersRacingForOneStudyNeverTrainARunTwice) {
  for (int round = 0; round < 3; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    testing::ScratchDir dir("pairlab-work-race");
    const std::string path = dir / "study.pairlab";
    make_study(path);
    {
      Study study = Study::open(path);
      trainer::CrossvalRequest request;
      request.folds = 2;
      request.train_sizes = {1, 2, 0};
      request.methods = {trainer::method_from_code("vogt")};
      request.labels = annotate::LabelPolicy::from_code("simulator");
      request.hyper = [](trainer::Method m) {
        auto h = trainer::default_hyperparameters(m);
        trainer::hyper_field("vogt_hidden")->set(h, 8);
        h.epochs = 1;
        h.threads = 1;
        return h;
      };
      ASSERT_EQ(trainer::queue_crossval(study, request).size(), 6u);
    }
    PairlabProcess doomed({"work", path}, PairlabProcess::Stream::Stderr);
    std::vector<std::unique_ptr<PairlabProcess>> workers;
    for (int w = 0; w < 3; ++w) {
      workers.push_back(std::make_unique<PairlabProcess>(std::vector<std::string>{"work", path},
                                                         PairlabProcess::Stream::Stdout));
    }
    std::string line;
    ASSERT_TRUE(doomed.read_line(line));
    ASSERT_EQ(line.rfind("run ", 0), 0u) << line;  // it has claimed a run
    doomed.send(SIGKILL);
    doomed.wait();
    int trained = 0;
    for (auto& w : workers) {
      std::string said;
      while (w->read_line(line)) said += line + "\n";
      const int status = w->wait();
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << said;
      int n = 0;
      EXPECT_EQ(std::sscanf(said.c_str(), "trained %d", &n), 1) << said;
      trained += n;
    }
    // The killed worker's run was claimable once it died; a worker ending before it did left
    // it, and this last worker takes it.
    const auto last = run_pairlab("work " + path);
    ASSERT_EQ(last.exit_code, 0) << last.output;
    int n = 0;
    std::sscanf(last.output.substr(last.output.find("trained ")).c_str(), "trained %d", &n);
    trained += n;
    expect_each_run_trained_once(path);
    // The killed worker trained none, or one if its run ended in the instant before the kill.
    EXPECT_GE(trained, 5);
    EXPECT_LE(trained, 6);
    const Study study = Study::open(path, StudyAccess::ReadOnly);
    int interrupted = 0;
    for (const TrainingRun& run : study.runs()) interrupted += run.status == RunStatus::Interrupted;
    EXPECT_LE(interrupted, 1);  // the killed worker's, kept as every run is
  }
}

// A small network on the simulated study's split.
trainer::RunRequest small_run(int epochs) {
  trainer::RunRequest request;
  request.split = "main";
  request.method = trainer::method_from_code("vogt");
  request.hyper = trainer::default_hyperparameters(trainer::method_from_code("vogt"));
  trainer::hyper_field("vogt_hidden")->set(request.hyper, 8);
  request.hyper.epochs = epochs;
  request.hyper.threads = 1;
  request.labels = annotate::LabelPolicy::from_code("simulator");
  return request;
}

TEST(WorkCommand, SigtermStoresTheRunCancelledAndItIsClaimableAgain) {
  testing::ScratchDir dir("pairlab-work-term");
  const std::string path = dir / "study.pairlab";
  make_study(path);
  {
    Study study = Study::open(path);
    trainer::RunRequest request = small_run(1000000);  // ends only when told
    request.hyper.patience = 1000000;
    ASSERT_EQ(trainer::queue_runs(study, {request}).size(), 1u);
  }
  PairlabProcess worker({"work", path}, PairlabProcess::Stream::Both);
  std::string line, said;
  ASSERT_TRUE(worker.read_line(line));
  ASSERT_EQ(line.rfind("run ", 0), 0u) << line;
  worker.send(SIGTERM);
  while (worker.read_line(line)) said += line + "\n";
  const int status = worker.wait();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << said;
  EXPECT_NE(said.find("trained 0 runs, 0 failed; cancelled"), std::string::npos) << said;
  Study study = Study::open(path);
  const auto pending = study.pending_runs();
  ASSERT_EQ(pending.size(), 1u);
  EXPECT_EQ(pending[0].state, PendingRun::State::Pending);
  EXPECT_EQ(study.run(pending[0].run_id.value()).status, RunStatus::Cancelled);
  const auto again = study.claim_pending_run();
  ASSERT_TRUE(again);
  EXPECT_NE(again->id, *pending[0].run_id);
}

TEST(WorkCommand, StopsAfterTheRunsAskedForAndTrainsNothingWhenNothingIsQueued) {
  testing::ScratchDir dir("pairlab-work-runs");
  const std::string path = dir / "study.pairlab";
  make_study(path);
  const auto idle = run_pairlab("work " + path);
  ASSERT_EQ(idle.exit_code, 0) << idle.output;
  EXPECT_NE(idle.output.find("trained 0 runs, 0 failed"), std::string::npos) << idle.output;
  {
    Study study = Study::open(path);
    const trainer::RunRequest request = small_run(1);
    auto second = request;
    second.hyper.seed = 2;
    ASSERT_EQ(trainer::queue_runs(study, {request, second}).size(), 2u);
    // The same runs again are not queued twice.
    EXPECT_TRUE(trainer::queue_runs(study, {request, second}).empty());
  }
  const auto one = run_pairlab("work " + path + " --runs 1");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_NE(one.output.find("trained 1 run, 0 failed"), std::string::npos) << one.output;
  const Study study = Study::open(path, StudyAccess::ReadOnly);
  EXPECT_EQ(trainer::counts_text(trainer::count_states(study.pending_runs())),
            "1 pending, 0 running, 1 done, 0 failed");
  EXPECT_EQ(run_pairlab("work " + path + " --runs 0").exit_code, 2);
}

}  // namespace
}  // namespace pairlab

namespace pairlab {
namespace {

TEST(SweepCommand, EveryGridPointIsOneRunTrainedOnceAndAWrongGridIsAUsageError) {
  testing::ScratchDir dir("pairlab-sweep");
  const std::string path = dir / "study.pairlab";
  work_checks::make_study(path);
  const std::string sweep = "sweep " + path +
                            " --split main --method vogt --labels simulator --hyper "
                            "'{\"epochs\":1}' --grid 'vogt_hidden=4,8;lr=1e-3,3e-3'";
  const auto r = test_support::run_pairlab(sweep + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("runs: 0 pending, 0 running, 4 done, 0 failed"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("vogt_hidden  learning_rate"), std::string::npos) << r.output;
  work_checks::expect_each_run_trained_once(path);
  {
    const Study study = Study::open(path, StudyAccess::ReadOnly);
    std::set<std::pair<int, float>> points;
    for (const TrainingRun& run : study.runs()) {
      const auto h = trainer::RunConfiguration::from_json(run.hyperparameters).hyper;
      points.insert({static_cast<int>(trainer::hyper_value(h, "vogt_hidden")), h.learning_rate});
      // --hyper's keys are the user's, as train's flags are: the study-size rule keeps them.
      EXPECT_EQ(h.given.count("epochs"), 1u) << run.hyperparameters;
      EXPECT_EQ(h.epochs, 1) << run.hyperparameters;
    }
    EXPECT_EQ(points,
              (std::set<std::pair<int, float>>{{4, 1e-3f}, {4, 3e-3f}, {8, 1e-3f}, {8, 3e-3f}}));
  }
  // Again: the grid is trained, nothing is queued twice.
  const auto again = test_support::run_pairlab(sweep + " --stored");
  EXPECT_NE(again.output.find("4 done"), std::string::npos) << again.output;

  const auto typo =
      test_support::run_pairlab("sweep " + path + " --split main --method vogt --grid 'hiden=3'");
  EXPECT_EQ(typo.exit_code, 2) << typo.output;
  EXPECT_NE(typo.output.find("'hiden' is not a hyper-parameter"), std::string::npos) << typo.output;
  const auto octal = test_support::run_pairlab("sweep " + path +
                                               " --split main --method vogt --grid 'hidden=010'");
  EXPECT_EQ(octal.exit_code, 2) << octal.output;
  EXPECT_EQ(testing::lines(octal.output), 1) << octal.output;
}

}  // namespace
}  // namespace pairlab
