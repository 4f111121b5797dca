// Table 1 of the paper from a study's complete runs: one row per split, method and
// configuration (every hyper-parameter but the seed, and the labels), mean ± sd over seeds, with
// the paper's numbers beside: a 4-epoch and a 30-epoch run are two rows, never averaged, and
// neither are runs on two splits. Runs that repeat a seed of the same configuration are one
// experiment done twice, not two seeds: they are averaged into that seed's value, and the row
// says so ("2 runs, 1 seed"); a row of one seed has no spread ("4.21 ± —"). `pairlab report`
// prints it; the studio's Train page shows it, both through the texts below.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dataset/study.h"
#include "trainer/method_type.h"

namespace pairlab::trainer {

struct Stat {
  double mean = 0.0, sd = 0.0;  // over seeds, each the mean of its runs (sd 0 with one seed)
  int n = 0;                    // seeds with the metric
};

struct ReportRow {
  Id split_id = 0;
  std::string split;  // the split's name
  Method method;      // the proposed one unless set
  // The runs' label policy code (run_configuration.h), "not recorded" for older runs: runs on
  // other labels are other rows, never averaged together.
  std::string labels;
  // What the runs of the row share, in words: "hidden 256 · 1 layer · 30 epochs · batch 32 ·
  // lr 0.003 · patience 10" (the conventional method: its window, PCA sizes and hidden units).
  std::string configuration;
  // The base model the runs were fine-tuned from (base_model_text), empty when they started from
  // random weights.
  std::string base;
  std::vector<Id> run_ids;  // the runs averaged, oldest first
  int runs = 0;             // runs with metrics
  int seeds = 0;            // distinct seeds among them
  Stat rmse_cm, bone_std_cm, contact_frame_error, hand_error_cm, jerk_cm;
  std::optional<PaperRow> paper;  // the seed paper's table 1, where it has the method
};

// The configuration in words, as ReportRow::configuration (the hyper-parameters the method uses).
std::string configuration_text(Method method, const HyperParameters& hyper);

// The paper's table 1 row for a method, if it has one.
std::optional<PaperRow> paper_row(Method method);

// Rows in table order (by split, then all_methods(), then labels) for the methods with complete
// runs; `split` limits to runs on that split; without it, runs on a cross-validation's fold
// splits (crossval.h, shown as its learning curve) are left out. `start` picks the evaluation
// variant.
std::vector<ReportRow> report_table(const Study& study, std::optional<Id> split = std::nullopt,
                                    StartPose start = StartPose::TrueFirstFrame);

// "4.21 ± 0.13" over two seeds or more, "4.21 ± —" for one (no spread to show), "—" for none.
std::string stat_text(const Stat& stat, int decimals);
// The runs cell: "3" when every run has its own seed, "2 runs, 1 seed" when seeds repeat.
std::string runs_text(const ReportRow& row);

// A metric's cell: ours (stat_text; jerk its mean alone, to 3 decimals) and the paper's value at
// the same decimals, empty where the paper has none (a method it lacks, or jerk).
struct MetricCell {
  std::string ours, paper;
};

// The texts of one row of table 1, as the Train page's cells and `pairlab report`'s columns show
// them: one function so the two cannot drift, and GoogleTest pins what both show.
struct ReportCells {
  std::string split, method, runs, labels, configuration;
  // Why a row counts fewer seeds than runs (the Train page's tooltip on its runs cell); empty
  // when every run has its own seed.
  std::string runs_note;
  MetricCell rmse_cm, bone_std_cm, contact_frame_error, hand_error_cm, jerk_cm;
};
ReportCells report_cells(const ReportRow& row);

// A stored run (and its model) told apart from the others, as every list of models shows it:
// "run #3 proposed on main · labels simulator · 30 epochs · RMSE 4.21 cm · seed 1", with
// "5 of 60 epochs" for a run stopped early and " (cancelled)" for a run that was.
std::string run_description(const Study& study, const TrainingRun& run);

}  // namespace pairlab::trainer
