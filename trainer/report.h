// Table 1 of the paper from a study's complete runs: one row per method and configuration
// (every hyper-parameter but the seed, and the labels), mean ± sd over runs (seeds), with the
// paper's numbers beside: a 4-epoch and a 30-epoch run are two rows, never averaged. `pairlab
// report` prints it; the studio's Train page shows it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dataset/study.h"
#include "trainer/method_type.h"

namespace pairlab::trainer {

struct Stat {
  double mean = 0.0, sd = 0.0;  // sd over runs (0 with one run)
  int n = 0;
};

struct ReportRow {
  Method method = Method::Proposed;
  // The runs' label policy code (run_configuration.h), "not recorded" for older runs: runs on
  // other labels are other rows, never averaged together.
  std::string labels;
  // What the runs of the row share, in words: "hidden 256 · 1 layer · 30 epochs · batch 32 ·
  // lr 0.003 · patience 10" (the conventional method: its window, PCA sizes and hidden units).
  std::string configuration;
  std::vector<Id> run_ids;  // the runs averaged, oldest first
  int runs = 0;
  Stat rmse_cm, bone_std_cm, contact_frame_error, hand_error_cm, jerk_cm;
  std::optional<PaperRow> paper;  // the seed paper's table 1, where it has the method
};

// The configuration in words, as ReportRow::configuration (the hyper-parameters the method uses).
std::string configuration_text(Method method, const HyperParameters& hyper);

// The paper's table 1 row for a method, if it has one.
std::optional<PaperRow> paper_row(Method method);

// Rows in table order (all_methods(), then labels) for the methods with complete runs; `split`
// limits to runs on that split; `start` picks the evaluation variant.
std::vector<ReportRow> report_table(const Study& study, std::optional<Id> split = std::nullopt,
                                    StartPose start = StartPose::TrueFirstFrame);

}  // namespace pairlab::trainer
