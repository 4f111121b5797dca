// `pairlab train` and `pairlab report` as a user runs them. Ctrl-C during training stops at
// the end of the epoch under way, stores the run as cancelled with the best model so far and
// evaluates it; the report prints table 1, or the CSV scripts read.
#include <gtest/gtest.h>

#include <csignal>
#include <sstream>
#include <vector>

#include "dataset/study.h"
#include "schema/version.h"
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
  PairlabProcess train(
      {"train", path, "--method", "lstm-rel", "--split", "main", "--epochs", "100000", "--patience",
       "100000", "--hidden", "8", "--batch", "4", "--labels", "simulator"},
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
    r = run_pairlab("train " + path +
                    " --method vogt --split main --epochs 2 --labels simulator --seed " + seed);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }

  r = run_pairlab("report " + path + " --split main");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("| main | conventional (Vogt et al.) | 2 | simulator | "),
            std::string::npos)
      << r.output;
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
            "contact_frame_error_sd,hand_error_cm,hand_error_cm_sd,jerk,labels,split,seeds");
  const auto values = fields(row);
  ASSERT_EQ(values.size(), 14u) << row;
  EXPECT_EQ(values[11], "simulator");
  EXPECT_EQ(values[12], "main");
  EXPECT_EQ(values[13], "2");
  EXPECT_EQ(values[0], "vogt");
  EXPECT_EQ(values[1], "2");
  const double rmse = std::stod(values[2]);
  EXPECT_GT(rmse, 0.0);
  EXPECT_LT(rmse, 100.0);  // centimetres: a fist bump's partner, not metres or millimetres

  // Every stored run names the code that trained it, down to the commit, as --version does.
  const Study study = Study::open(path, StudyAccess::ReadOnly);
  for (const auto& run : study.runs()) {
    EXPECT_EQ(run.code_version, code_version() + ", model format 1");
    EXPECT_NE(run.code_version.find(source_commit()), std::string::npos);
  }
  r = run_pairlab("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output, code_version() + "\n");
  EXPECT_NE(source_commit(), "") << "a commit, or 'unknown' outside git";

  r = run_pairlab("report " + path + " --split nope");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no split named 'nope'"), std::string::npos) << r.output;
}

// A lab's first recording: takes imported from CSV without annotations, then suggestions.
// Training refuses until the labels are named, and says how many takes lack labels and why.
TEST(TrainCommand, ImportedTakesWithoutAnnotationsTrainOnlyOnLabelsAskedFor) {
  testing::ScratchDir dir("pairlab-train-labels");
  const std::string simulated = small_study(dir);
  auto r = run_pairlab("export " + simulated + " " + dir / "csv" + " --no-annotations");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string path = dir / "lab.pairlab";
  r = run_pairlab("import " + path + " " + dir / "csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_pairlab("split " + path + " --name main --seed 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto training_takes = Study::open(path).find_split("main")->train.size();
  const std::string n = std::to_string(training_takes);
  const std::string train = "train " + path + " --method vogt --split main --epochs 2";

  r = run_pairlab(train);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(
      r.output.find(n + " training takes left out: " + n + " without an annotation by a person"),
      std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("pairlab annotate suggest " + path + " then --labels suggested"),
            std::string::npos)
      << r.output;

  r = run_pairlab("annotate suggest " + path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_pairlab(train);  // suggestions are not a person's labels
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find(n + " without an annotation by a person"), std::string::npos) << r.output;
  EXPECT_TRUE(Study::open(path).runs().empty());

  r = run_pairlab(train + " --labels suggested");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("labels: suggested"), std::string::npos) << r.output;
  r = run_pairlab("report " + path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("| main | conventional (Vogt et al.) | 1 | suggested | "),
            std::string::npos)
      << r.output;
  // One run has no spread: "± —", never "± 0.00".
  EXPECT_EQ(r.output.find("± 0.00 |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" ± — |"), std::string::npos) << r.output;

  r = run_pairlab(train + " --labels truth");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("unknown labels 'truth'"), std::string::npos) << r.output;
}

// Table 1 on a first day: a run on a second split is its own row, named; the same command run
// twice with the default seed is one seed done twice, not two independent runs.
TEST(ReportCommand, SplitsAreRowsOfTheirOwnAndARepeatedSeedIsCountedOnce) {
  testing::ScratchDir dir("pairlab-report-seeds");
  const std::string path = small_study(dir);
  auto r = run_pairlab("split " + path + " --name other --seed 9");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string train = "train " + path + " --method vogt --epochs 2 --labels simulator";
  for (const char* split : {"main", "main", "other"}) {
    r = run_pairlab(train + " --split " + split);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  r = run_pairlab("report " + path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("| main | conventional (Vogt et al.) | 2 runs, 1 seed | simulator | "),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("| other | conventional (Vogt et al.) | 1 | simulator | "),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("± 0.00 |"), std::string::npos) << r.output;
  // main's rows come before other's: grouped by split.
  EXPECT_LT(r.output.find("| main |"), r.output.find("| other |")) << r.output;
}

}  // namespace
}  // namespace pairlab
