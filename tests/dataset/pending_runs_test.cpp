// Pending runs and their claims (docs/cluster.md): many workers, each its own connection or
// process, take runs from one study; none is trained twice, none is lost with a dead worker.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <set>
#include <thread>

#include "backend.h"
#include "dataset/study.h"
#include "fixtures.h"

namespace pairlab {
namespace {

using testing::TempDir;

// A study with one split and `count` pending runs (seeds 1..count); every connection closed,
// so the test may fork.
Id study_with_pending_runs(const std::filesystem::path& path, int count) {
  Study study = Study::create(testing::study_at(path), {});
  const auto [a, b] = testing::add_two_participants(study);
  Split split;
  split.name = "fold-1";
  split.train = {study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(3))};
  split.test = {study.add_take(testing::sample_take("t2", a, b), testing::sample_frames(3))};
  const Id split_id = study.add_split(split);
  std::vector<PendingRun> runs;
  for (int i = 1; i <= count; ++i) {
    PendingRun run;
    run.split_id = split_id;
    run.method = i % 2 ? "proposed" : "vogt";
    run.hyperparameters = R"({"epochs":2})";
    run.seed = static_cast<unsigned>(i);
    runs.push_back(run);
  }
  study.add_pending_runs(runs);
  return split_id;
}

void finish(Study& study, TrainingRun run, RunStatus status) {
  run.status = status;
  study.update_run(run);
}

std::size_t count_in(const std::vector<PendingRun>& runs, PendingRun::State state) {
  return static_cast<std::size_t>(
      std::count_if(runs.begin(), runs.end(), [&](const auto& r) { return r.state == state; }));
}

// Claims one run in a child process that then dies with it, as a killed worker would.
void claim_and_die(const std::filesystem::path& path) {
  const pid_t worker = ::fork();
  ASSERT_GE(worker, 0);
  if (worker == 0) {
    bool claimed = false;
    try {
      Study study = Study::open(testing::study_at(path));
      claimed = study.claim_pending_run().has_value();
    } catch (...) {
    }
    ::_exit(claimed ? 0 : 1);
  }
  int status = 0;
  ::waitpid(worker, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

TEST(PendingRuns, TwoWorkersEachClaimADifferentRunUntilNoneIsLeft) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  const Id split_id = study_with_pending_runs(path, 5);
  Study first = Study::open(testing::study_at(path));
  Study second = Study::open(testing::study_at(path));
  std::set<unsigned> seeds;
  for (int i = 0; i < 5; ++i) {
    Study& worker = i % 2 ? second : first;
    const auto run = worker.claim_pending_run();
    ASSERT_TRUE(run) << "claim " << i;
    EXPECT_EQ(run->status, RunStatus::Running);
    EXPECT_EQ(run->split_id, split_id);
    EXPECT_EQ(run->hyperparameters, R"({"epochs":2})");
    EXPECT_FALSE(run->code_version.empty());
    seeds.insert(run->seed);
  }
  EXPECT_EQ(seeds, (std::set<unsigned>{1, 2, 3, 4, 5}));
  EXPECT_FALSE(first.claim_pending_run());
  EXPECT_FALSE(second.claim_pending_run());
  const auto pending = first.pending_runs();
  ASSERT_EQ(pending.size(), 5u);
  EXPECT_EQ(count_in(pending, PendingRun::State::Running), 5u);
  EXPECT_EQ(first.runs().size(), 5u);
}

TEST(PendingRuns, ARunWhoseWorkerDiedIsClaimedAgainAndItsOldRunReadsInterrupted) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  study_with_pending_runs(path, 2);
  claim_and_die(path);

  Study study = Study::open(testing::study_at(path));
  auto pending = study.pending_runs();
  ASSERT_EQ(pending.size(), 2u);
  EXPECT_EQ(pending[0].state, PendingRun::State::Pending);
  const Id dead_run = pending[0].run_id.value();
  EXPECT_EQ(study.run(dead_run).status, RunStatus::Interrupted);

  const auto again = study.claim_pending_run();
  ASSERT_TRUE(again);
  EXPECT_EQ(again->seed, 1u);
  EXPECT_NE(again->id, dead_run);
  pending = study.pending_runs();
  EXPECT_EQ(pending[0].run_id, std::optional<Id>(again->id));
  EXPECT_EQ(pending[0].state, PendingRun::State::Running);
  EXPECT_EQ(study.run(dead_run).status, RunStatus::Interrupted);  // kept, as every run is
}

// A worker whose connection to the server is gone while its process lives (a node cut off
// from the network, a node on another host that died: no process can be looked at there) has
// lost its claim on a server study, which ties the claim to the session; in a file the claim
// is the live process's.
TEST(PendingRuns, AClaimOnAServerEndsWithItsSessionEvenWhileItsProcessLives) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  study_with_pending_runs(path, 1);
  int claimed[2], release[2];
  ASSERT_EQ(::pipe(claimed), 0);
  ASSERT_EQ(::pipe(release), 0);
  const pid_t worker = ::fork();
  ASSERT_GE(worker, 0);
  if (worker == 0) {
    char ok = 'n';
    try {
      Study study = Study::open(testing::study_at(path));
      if (study.claim_pending_run()) ok = 'y';
    } catch (...) {
    }
    (void)!::write(claimed[1], &ok, 1);  // the study is closed: its session has ended
    char any;
    (void)!::read(release[0], &any, 1);
    ::_exit(0);
  }
  char ok = 'n';
  ASSERT_EQ(::read(claimed[0], &ok, 1), 1);
  ASSERT_EQ(ok, 'y');
  Study study = Study::open(testing::study_at(path));
  if (testing::on_server()) {
    // The server drops the session's locks as it ends it, a moment after the client left.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (study.pending_runs()[0].state != PendingRun::State::Pending &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_EQ(study.pending_runs()[0].state, PendingRun::State::Pending);
    EXPECT_TRUE(study.claim_pending_run());
  } else {
    EXPECT_EQ(study.pending_runs()[0].state, PendingRun::State::Running);
    EXPECT_FALSE(study.claim_pending_run());
  }
  (void)!::write(release[1], "x", 1);
  int status = 0;
  ::waitpid(worker, &status, 0);
  for (int fd : {claimed[0], claimed[1], release[0], release[1]}) ::close(fd);
}

TEST(PendingRuns, DoneAndFailedRunsAreCountedAndACancelledOneIsClaimedAgain) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  study_with_pending_runs(path, 3);
  Study study = Study::open(testing::study_at(path));
  finish(study, study.claim_pending_run().value(), RunStatus::Complete);
  finish(study, study.claim_pending_run().value(), RunStatus::Failed);
  const TrainingRun cancelled = study.claim_pending_run().value();
  finish(study, cancelled, RunStatus::Cancelled);
  auto pending = study.pending_runs();
  EXPECT_EQ(count_in(pending, PendingRun::State::Done), 1u);
  EXPECT_EQ(count_in(pending, PendingRun::State::Failed), 1u);
  EXPECT_EQ(count_in(pending, PendingRun::State::Pending), 1u);
  const auto again = study.claim_pending_run();
  ASSERT_TRUE(again);
  EXPECT_EQ(again->seed, cancelled.seed);
  EXPECT_FALSE(study.claim_pending_run());  // the failed one is not retried by itself
}

TEST(PendingRuns, APendingRunNamingAMissingSplitIsRefusedAndNothingIsStored) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  const Id split_id = study_with_pending_runs(path, 1);
  Study study = Study::open(testing::study_at(path));
  const std::string before = testing::study_state(path);
  PendingRun good;
  good.split_id = split_id;
  good.method = "proposed";
  PendingRun bad = good;
  bad.split_id = split_id + 100;
  try {
    study.add_pending_runs({good, bad});
    FAIL() << "a missing split was accepted";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("pending run 2: split " + std::to_string(split_id + 100) +
                                         " does not exist"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(testing::study_state(path), before);
  EXPECT_EQ(study.pending_runs().size(), 1u);
}

TEST(PendingRuns, ASplitWithPendingRunsCannotBeDeleted) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  study_with_pending_runs(path, 2);
  Study study = Study::open(testing::study_at(path));
  try {
    study.delete_split("fold-1");
    FAIL() << "the split was deleted under its pending runs";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("2 pending runs use it"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(study.find_split("fold-1"));
}

// Several rounds of worker processes racing for the runs of one study, after one worker died
// with a run claimed and while another dies mid-run if it gets one: every run ends trained
// once (one complete training run each), the dead workers' claims are taken over, and no run
// is stored but those and the dead workers' interrupted ones.
TEST(PendingRuns, WorkerProcessesRacingForRunsNeverTrainOneTwice) {
  constexpr int kRounds = 3;
  constexpr int kWorkers = 4;
  constexpr int kRuns = 12;
  for (int round = 0; round < kRounds; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    TempDir dir;
    const auto path = dir / "s.pairlab";
    study_with_pending_runs(path, kRuns);
    claim_and_die(path);
    std::vector<pid_t> workers;
    for (int w = 0; w < kWorkers; ++w) {
      const pid_t child = ::fork();
      ASSERT_GE(child, 0);
      if (child == 0) {
        int code = 0;
        try {
          Study study = Study::open(testing::study_at(path));
          while (auto run = study.claim_pending_run()) {
            if (w == 0) ::_exit(0);  // dies with its first run claimed
            finish(study, *run, RunStatus::Complete);
          }
        } catch (...) {
          code = 1;
        }
        ::_exit(code);
      }
      workers.push_back(child);
    }
    for (const pid_t child : workers) {
      int status = 0;
      ::waitpid(child, &status, 0);
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    }
    Study study = Study::open(testing::study_at(path));
    // A claim of the worker that died mid-run is still open if the others had ended first.
    while (auto run = study.claim_pending_run()) finish(study, *run, RunStatus::Complete);

    const auto pending = study.pending_runs();
    ASSERT_EQ(pending.size(), static_cast<std::size_t>(kRuns));
    EXPECT_EQ(count_in(pending, PendingRun::State::Done), pending.size());
    std::set<Id> claims;
    for (const auto& p : pending) claims.insert(p.run_id.value());
    EXPECT_EQ(claims.size(), pending.size());
    const auto runs = study.runs();
    const auto with = [&](RunStatus status) {
      return std::count_if(runs.begin(), runs.end(),
                           [&](const TrainingRun& r) { return r.status == status; });
    };
    EXPECT_EQ(with(RunStatus::Complete), kRuns);
    const auto interrupted = with(RunStatus::Interrupted);
    EXPECT_GE(interrupted, 1);  // the worker that died before the race
    EXPECT_LE(interrupted, 2);
    EXPECT_EQ(runs.size(), static_cast<std::size_t>(kRuns + interrupted));
  }
}

}  // namespace
}  // namespace pairlab
