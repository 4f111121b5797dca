// Ctrl-C during `pairlab train` in a terminal: training stops at the end of the epoch under
// way, the run is stored as cancelled with the best model so far, and it is evaluated.
#include <gtest/gtest.h>

#include <csignal>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"
#include "tests/support/simulated_study.h"

namespace pairlab {
namespace {

using test_support::PairlabProcess;

TEST(TrainCommand, CtrlCStopsCleanlyAndKeepsTheBestModelSoFar) {
  testing::ScratchDir dir("pairlab-train-interrupt");
  const std::string path = dir / "study.pairlab";
  {
    Study study = Study::create(path, StudyInfo{});
    test_support::add_simulated_takes(study, 12, 5);
  }
  // Far more epochs than the test waits for, and no early stop: only the signal ends it.
  PairlabProcess train({"train", path, "--method", "lstm-rel", "--split", "main", "--epochs",
                        "100000", "--patience", "100000", "--hidden", "8", "--batch", "4"},
                       PairlabProcess::Stream::Stderr);
  ASSERT_TRUE(train.started());
  std::string line;
  int epochs_seen = 0;
  while (epochs_seen < 2 && train.read_line(line)) {
    if (line.find("] epoch ") != std::string::npos) ++epochs_seen;
  }
  ASSERT_EQ(epochs_seen, 2) << "training ended before it could be interrupted: " << line;
  train.send(SIGINT);
  while (train.read_line(line)) {
  }
  const int status = train.wait();
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);

  Study study = Study::open(path);
  const auto runs = study.runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].status, RunStatus::Cancelled);
  EXPECT_FALSE(study.metrics(runs[0].id).empty());  // the kept model was evaluated
  // The stored model answers: `pairlab eval` re-evaluates it.
  const auto eval =
      test_support::run_pairlab("eval " + path + " --run " + std::to_string(runs[0].id));
  EXPECT_EQ(eval.exit_code, 0) << eval.output;
  EXPECT_NE(eval.output.find("RMSE"), std::string::npos) << eval.output;
}

}  // namespace
}  // namespace pairlab
