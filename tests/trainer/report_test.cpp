// Table 1 from stored runs: what `pairlab report` and the Train page show.
#include "trainer/report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "dataset/split.h"
#include "tests/support/simulated_study.h"

namespace pairlab::trainer {
namespace {

namespace fs = std::filesystem;

struct ReportStudy : ::testing::Test {
  // One file per test: ctest runs the tests of this suite in parallel processes.
  fs::path path = fs::temp_directory_path() /
                  (std::string("pairlab_report_") +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".pairlab");
  Study study = create(path);
  Id main_split = 0, other_split = 0;
  unsigned next_seed = 100;

  static Study create(const fs::path& p) {
    fs::remove(p);
    return Study::create(p, StudyInfo{});
  }
  void SetUp() override {
    test_support::add_simulated_takes(study, 4, 3);
    main_split = study.find_split("main")->id;
    write_split(study, SplitOptions{"other", SplitKind::Stratified, 2, 0.25});
    other_split = study.find_split("other")->id;
  }
  void TearDown() override {
    fs::remove(path);
    fs::remove(path.string() + "-wal");
    fs::remove(path.string() + "-shm");
  }

  // A run with the four metrics and jerk, each `value`, for both start-pose variants (the
  // mean-pose one shifted by 100 so a mix-up shows), plus a per-take value that must not count.
  // Each run its own seed unless one is given (runs of one seed repeat one experiment).
  Id add_run(Method method, Id split, double value, RunStatus status = RunStatus::Complete,
             const std::string& hyperparameters = "{}", std::optional<unsigned> seed = {}) {
    TrainingRun run;
    run.seed = seed ? *seed : next_seed++;
    run.split_id = split;
    run.method = method_code(method);
    run.hyperparameters = hyperparameters;
    run.status = status;
    const Id id = study.add_run(run);
    std::vector<Metric> metrics;
    for (const char* name :
         {"rmse_cm", "bone_std_cm", "contact_frame_error", "hand_error_cm", "jerk_cm"}) {
      metrics.push_back(
          {id, std::nullopt, name, start_pose_code(StartPose::TrueFirstFrame), value});
      metrics.push_back(
          {id, std::nullopt, name, start_pose_code(StartPose::MeanPose), value + 100});
      metrics.push_back(
          {id, study.takes().front().id, name, start_pose_code(StartPose::TrueFirstFrame), 1000.0});
    }
    study.add_metrics(metrics);
    return id;
  }
};

TEST_F(ReportStudy, RowsAreMeanAndSampleSdOverCompleteRunsInTableOrder) {
  add_run(method_from_code("proposed"), main_split, 3.0);
  add_run(method_from_code("proposed"), main_split, 5.0);
  add_run(method_from_code("proposed"), main_split, 7.0);
  add_run(method_from_code("proposed"), main_split, 50.0, RunStatus::Failed);
  add_run(method_from_code("vogt"), main_split, 8.0);

  const auto rows = report_table(study, main_split);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].method, method_from_code("vogt"));  // the paper's order: conventional first
  EXPECT_EQ(rows[1].method, method_from_code("proposed"));
  const ReportRow& proposed = rows[1];
  EXPECT_EQ(proposed.runs, 3);
  EXPECT_DOUBLE_EQ(proposed.rmse_cm.mean, 5.0);
  EXPECT_DOUBLE_EQ(proposed.rmse_cm.sd, 2.0);  // sample sd of 3, 5, 7
  EXPECT_DOUBLE_EQ(proposed.hand_error_cm.mean, 5.0);
  EXPECT_DOUBLE_EQ(proposed.jerk_cm.mean, 5.0);
  ASSERT_TRUE(proposed.paper.has_value());
  EXPECT_DOUBLE_EQ(proposed.paper->rmse_cm, 3.64);
  EXPECT_EQ(rows[0].runs, 1);
  EXPECT_DOUBLE_EQ(rows[0].rmse_cm.sd, 0.0);
  // What both the studio and `pairlab report` print: one run has no spread to show.
  EXPECT_EQ(stat_text(proposed.rmse_cm, 2), "5.00 ± 2.00");
  EXPECT_EQ(stat_text(rows[0].rmse_cm, 2), "8.00 ± —");
  EXPECT_EQ(stat_text(Stat{}, 2), "—");
  EXPECT_EQ(runs_text(proposed), "3");
}

TEST_F(ReportStudy, SplitAndStartPoseSelectTheirOwnRuns) {
  add_run(method_from_code("lstm-rel"), main_split, 4.0);
  add_run(method_from_code("lstm-rel"), other_split, 6.0);
  add_run(method_from_code("no-residual"), other_split, 9.0);

  const auto on_main = report_table(study, main_split);
  ASSERT_EQ(on_main.size(), 1u);
  EXPECT_DOUBLE_EQ(on_main[0].rmse_cm.mean, 4.0);

  // Runs on two splits are never averaged: a row per split, grouped by split, each named.
  const auto everywhere = report_table(study);
  ASSERT_EQ(everywhere.size(), 3u);
  EXPECT_EQ(everywhere[0].split, "main");
  EXPECT_EQ(everywhere[0].method, method_from_code("lstm-rel"));
  EXPECT_EQ(everywhere[0].runs, 1);
  EXPECT_DOUBLE_EQ(everywhere[0].rmse_cm.mean, 4.0);
  EXPECT_EQ(everywhere[1].split, "other");
  EXPECT_EQ(everywhere[1].method, method_from_code("lstm-rel"));
  EXPECT_DOUBLE_EQ(everywhere[1].rmse_cm.mean, 6.0);
  EXPECT_EQ(everywhere[2].split, "other");
  EXPECT_FALSE(everywhere[2].paper.has_value());  // the ablation is not in the paper's table

  const auto mean_start = report_table(study, main_split, StartPose::MeanPose);
  ASSERT_EQ(mean_start.size(), 1u);
  EXPECT_DOUBLE_EQ(mean_start[0].rmse_cm.mean, 104.0);
}

TEST_F(ReportStudy, RunsOfOtherConfigurationsAreOtherRowsAndSeedsAreAveraged) {
  const auto complete = RunStatus::Complete;
  add_run(method_from_code("proposed"), main_split, 3.0, complete, R"({"epochs": 4, "seed": 1})");
  add_run(method_from_code("proposed"), main_split, 5.0, complete, R"({"epochs": 30, "seed": 1})");
  add_run(method_from_code("proposed"), main_split, 7.0, complete, R"({"epochs": 30, "seed": 2})");
  // The same configuration with the seed typed: which fields were given is not what was trained.
  add_run(method_from_code("proposed"), main_split, 9.0, complete,
          R"({"epochs": 30, "seed": 3, "given": ["seed"]})");

  const auto rows = report_table(study, main_split);
  ASSERT_EQ(rows.size(), 2u);  // a 4-epoch run is never averaged with 30-epoch ones
  EXPECT_EQ(rows[0].runs, 1);
  EXPECT_DOUBLE_EQ(rows[0].rmse_cm.mean, 3.0);
  EXPECT_NE(rows[0].configuration.find("4 epochs"), std::string::npos) << rows[0].configuration;
  EXPECT_EQ(rows[1].runs, 3);
  EXPECT_DOUBLE_EQ(rows[1].rmse_cm.mean, 7.0);
  EXPECT_NE(rows[1].configuration.find("30 epochs"), std::string::npos) << rows[1].configuration;
  EXPECT_EQ(rows[1].run_ids.size(), 3u);
}

// Two runs of the default seed are one experiment done twice: "2 runs, 1 seed", no spread; a
// third seed makes two seeds, each the mean of its runs.
TEST_F(ReportStudy, RepeatedSeedsAreOneSeedNotIndependentRuns) {
  const auto complete = RunStatus::Complete;
  add_run(method_from_code("proposed"), main_split, 4.0, complete, "{}", 1u);
  add_run(method_from_code("proposed"), main_split, 6.0, complete, "{}", 1u);
  auto rows = report_table(study, main_split);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].runs, 2);
  EXPECT_EQ(rows[0].seeds, 1);
  EXPECT_EQ(rows[0].rmse_cm.n, 1);
  EXPECT_DOUBLE_EQ(rows[0].rmse_cm.mean, 5.0);
  EXPECT_EQ(runs_text(rows[0]), "2 runs, 1 seed");
  EXPECT_EQ(stat_text(rows[0].rmse_cm, 2), "5.00 ± —");

  add_run(method_from_code("proposed"), main_split, 9.0, complete, "{}", 2u);
  rows = report_table(study, main_split);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(runs_text(rows[0]), "3 runs, 2 seeds");
  EXPECT_EQ(rows[0].rmse_cm.n, 2);
  EXPECT_DOUBLE_EQ(rows[0].rmse_cm.mean, 7.0);  // seeds 5 and 9, not runs 4, 6 and 9
  EXPECT_DOUBLE_EQ(rows[0].rmse_cm.sd, std::sqrt(8.0));
}

// A cross-validation's fold splits are its learning curve's, not rows of table 1 (unless asked
// for by name).
TEST_F(ReportStudy, CrossValidationFoldsStayOutOfTableOneUnlessAskedFor) {
  write_split(study, SplitOptions{"cv-s1-k2-f1-n9", SplitKind::Stratified, 3, 0.25});
  const Id fold = study.find_split("cv-s1-k2-f1-n9")->id;
  add_run(method_from_code("proposed"), fold, 4.0);
  add_run(method_from_code("proposed"), main_split, 6.0);
  const auto rows = report_table(study);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].split, "main");
  ASSERT_EQ(report_table(study, fold).size(), 1u);
}

// Five models of "proposed seed 1" told apart: split, labels, epochs trained, test RMSE.
TEST_F(ReportStudy, ARunsDescriptionNamesItsSplitLabelsEpochsAndRmse) {
  const Id run = add_run(method_from_code("proposed"), other_split, 4.2109, RunStatus::Complete,
                         R"({"epochs": 30, "labels": "simulator"})", 1u);
  std::vector<Metric> curve;
  for (int e = 1; e <= 12; ++e) {
    curve.push_back({run, std::nullopt, "train_loss", "epoch=" + std::to_string(e), 1.0});
    curve.push_back({run, std::nullopt, "validation_loss", "epoch=" + std::to_string(e), 1.0});
  }
  study.add_metrics(curve);
  EXPECT_EQ(run_description(study, study.run(run)),
            "run #" + std::to_string(run) +
                " proposed on other · labels simulator · 12 of 30 epochs · RMSE 4.21 cm · seed 1");
  TrainingRun cancelled;
  cancelled.split_id = main_split;
  cancelled.method = "vogt";
  cancelled.seed = 1;
  cancelled.hyperparameters = R"({"epochs": 5})";
  cancelled.status = RunStatus::Cancelled;
  const Id other = study.add_run(cancelled);
  EXPECT_EQ(run_description(study, study.run(other)),
            "run #" + std::to_string(other) +
                " vogt on main · labels not recorded · 5 epochs · no test RMSE · seed 1 "
                "(cancelled)");
}

TEST(ReportConfiguration, NamesWhatTheMethodUses) {
  const auto vogt = configuration_text(method_from_code("vogt"),
                                       default_hyperparameters(method_from_code("vogt")));
  EXPECT_NE(vogt.find("window"), std::string::npos) << vogt;
  EXPECT_EQ(vogt.find("layer"), std::string::npos) << vogt;
  const auto lstm = configuration_text(method_from_code("proposed"),
                                       default_hyperparameters(method_from_code("proposed")));
  EXPECT_NE(lstm.find("layer"), std::string::npos) << lstm;
  EXPECT_EQ(lstm.find("window"), std::string::npos) << lstm;
}

TEST(ReportConfiguration, TellsAugmentedAndParticipantValidatedRunsApart) {
  HyperParameters plain = default_hyperparameters(method_from_code("proposed"));
  plain.augment = false;
  plain.validate_by_participant = false;
  HyperParameters small = plain;
  small.augment = true;
  small.validate_by_participant = true;
  const auto a = configuration_text(method_from_code("proposed"), plain);
  const auto b = configuration_text(method_from_code("proposed"), small);
  EXPECT_NE(a, b);
  EXPECT_EQ(a.find("augmented"), std::string::npos) << a;
  EXPECT_NE(a.find("random clips"), std::string::npos) << a;
  EXPECT_NE(b.find("augmented"), std::string::npos) << b;
  EXPECT_NE(b.find("held-back participants"), std::string::npos) << b;
}

TEST_F(ReportStudy, AStudyWithoutCompleteRunsHasAnEmptyTable) {
  add_run(method_from_code("proposed"), main_split, 3.0, RunStatus::Running);
  EXPECT_TRUE(report_table(study).empty());
}

// The texts the Train page's table 1 and `pairlab report` show for a row (report_cells).
TEST(ReportCells, ShowOursAtTheColumnsDecimalsWithThePapersValueAndWhySeedsAreFewer) {
  ReportRow row;
  row.split = "main";
  row.method = method_from_code("proposed");
  row.labels = "simulator";
  row.configuration = "hidden 8 · 1 layer · 3 epochs";
  row.runs = 3;
  row.seeds = 2;
  row.rmse_cm = {4.2149, 0.1251, 2};
  row.bone_std_cm = {2.0, 0.5, 2};
  row.contact_frame_error = {3.456, 1.0, 2};
  row.hand_error_cm = {12.34, 1.26, 2};
  row.jerk_cm = {0.01234, 0.002, 2};
  row.paper = paper_row(row.method);
  const ReportCells c = report_cells(row);
  EXPECT_EQ(c.split, "main");
  EXPECT_EQ(c.method, method_title(row.method));
  EXPECT_EQ(c.runs, "3 runs, 2 seeds");
  EXPECT_NE(c.runs_note.find("same seed repeat one experiment"), std::string::npos) << c.runs_note;
  EXPECT_EQ(c.labels, "simulator");
  EXPECT_EQ(c.configuration, "hidden 8 · 1 layer · 3 epochs");
  EXPECT_EQ(c.rmse_cm.ours, "4.21 ± 0.13");
  EXPECT_EQ(c.rmse_cm.paper, "3.64");
  EXPECT_EQ(c.bone_std_cm.ours, "2.00 ± 0.50");
  EXPECT_EQ(c.bone_std_cm.paper, "3.10");
  EXPECT_EQ(c.contact_frame_error.ours, "3.46 ± 1.00");
  EXPECT_EQ(c.contact_frame_error.paper, "3.69");
  EXPECT_EQ(c.hand_error_cm.ours, "12.3 ± 1.3");  // centimetres at contact: one decimal
  EXPECT_EQ(c.hand_error_cm.paper, "13.4");
  EXPECT_EQ(c.jerk_cm.ours, "0.012");  // the mean alone; the paper has no jerk
  EXPECT_EQ(c.jerk_cm.paper, "");
}

TEST(ReportCells, AMethodThePaperLacksAndOneSeedPerRunShowNoPaperAndNoNote) {
  ReportRow row;
  row.split = "other";
  row.method = method_from_code("mean-pose");
  row.runs = 1;
  row.seeds = 1;
  row.rmse_cm = {9.5, 0.0, 1};
  const ReportCells c = report_cells(row);
  EXPECT_EQ(c.runs, "1");
  EXPECT_EQ(c.runs_note, "");
  EXPECT_EQ(c.rmse_cm.ours, "9.50 ± —");  // one seed: no spread to show
  EXPECT_EQ(c.rmse_cm.paper, "");
  EXPECT_EQ(c.hand_error_cm.ours, "—");  // no seed measured it
  EXPECT_EQ(c.hand_error_cm.paper, "");
  EXPECT_EQ(c.jerk_cm.ours, "—");
}

}  // namespace
}  // namespace pairlab::trainer
