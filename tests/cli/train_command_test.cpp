// `pairlab train` and `pairlab report` as a user runs them. Ctrl-C during training stops at
// the end of the epoch under way, stores the run as cancelled with the best model so far and
// evaluates it; the report prints table 1, or the CSV scripts read.
#include <gtest/gtest.h>

#include <csignal>
#include <sstream>
#include <vector>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"
#include "tests/support/simulated_study.h"

namespace pairlab {
namespace {

using test_support::PairlabProcess;
using test_support::run_pairlab;

std::string small_study(const testing::ScratchDir& dir) {
  const std::string path = dir / "study.pairlab";
  Study study = Study::create(path, StudyInfo{});
  test_support::add_simulated_takes(study, 12, 5);
  return path;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) out.push_back(field);
  return out;
}

TEST(TrainCommand, CtrlCStopsCleanlyAndKeepsTheBestModelSoFar) {
  testing::ScratchDir dir("pairlab-train-interrupt");
  const std::string path = small_study(dir);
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
  const auto eval = run_pairlab("eval " + path + " --run " + std::to_string(runs[0].id));
  EXPECT_EQ(eval.exit_code, 0) << eval.output;
  EXPECT_NE(eval.output.find("RMSE"), std::string::npos) << eval.output;
}

TEST(ReportCommand, PrintsTableOneAndTheCsvScriptsRead) {
  testing::ScratchDir dir("pairlab-report-command");
  const std::string path = small_study(dir);
  auto r = run_pairlab("report " + path);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no complete runs"), std::string::npos) << r.output;
  for (const char* seed : {"1", "2"}) {
    r = run_pairlab("train " + path + " --method vogt --split main --epochs 2 --seed " + seed);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }

  r = run_pairlab("report " + path + " --split main");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("| conventional (Vogt et al.) | 2 | "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("8.18 / 4.91 / 12.74 / 54.4"), std::string::npos) << r.output;

  r = run_pairlab("report " + path + " --csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::stringstream lines(r.output);
  std::string header, row, extra;
  std::getline(lines, header);
  std::getline(lines, row);
  EXPECT_FALSE(std::getline(lines, extra)) << "one row per method: " << r.output;
  EXPECT_EQ(header,
            "method,runs,rmse_cm,rmse_cm_sd,bone_std_cm,bone_std_cm_sd,contact_frame_error,"
            "contact_frame_error_sd,hand_error_cm,hand_error_cm_sd,jerk");
  const auto values = fields(row);
  ASSERT_EQ(values.size(), 11u) << row;
  EXPECT_EQ(values[0], "vogt");
  EXPECT_EQ(values[1], "2");
  const double rmse = std::stod(values[2]);
  EXPECT_GT(rmse, 0.0);
  EXPECT_LT(rmse, 100.0);  // centimetres: a fist bump's partner, not metres or millimetres

  r = run_pairlab("report " + path + " --split nope");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no split named 'nope'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace pairlab
