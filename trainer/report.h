// Table 1 of the paper from a study's complete runs: one row per method, mean ± sd over runs
// (seeds), with the paper's numbers beside. `pairlab report` prints it; the studio's Train
// page shows it.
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
  int runs = 0;
  Stat rmse_cm, bone_std_cm, contact_frame_error, hand_error_cm, jerk_cm;
  std::optional<PaperRow> paper;  // the seed paper's table 1, where it has the method
};

// The paper's table 1 row for a method, if it has one.
std::optional<PaperRow> paper_row(Method method);

// Rows in table order (all_methods(), then labels) for the methods with complete runs; `split`
// limits to runs on that split; `start` picks the evaluation variant.
std::vector<ReportRow> report_table(const Study& study, std::optional<Id> split = std::nullopt,
                                    StartPose start = StartPose::TrueFirstFrame);

}  // namespace pairlab::trainer
