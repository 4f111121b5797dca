#include "trainer/report.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "trainer/method_type.h"
#include "trainer/run_configuration.h"

namespace pairlab::trainer {
namespace {

Stat stat(const std::vector<double>& v) {
  Stat s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  return s;
}

std::string labels_of(const TrainingRun& run) {
  try {
    return labels_text(RunConfiguration::from_json(run.hyperparameters));
  } catch (const std::invalid_argument&) {
    return "not readable";  // a configuration this version does not know
  }
}

}  // namespace

std::optional<PaperRow> paper_row(Method method) {
  return method_type(method).paper_row();
}

std::vector<ReportRow> report_table(const Study& study, std::optional<Id> split, StartPose start) {
  const std::string variant = start_pose_code(start);
  // method -> labels -> metric name -> one value per run
  std::map<std::string, std::map<std::string, std::map<std::string, std::vector<double>>>> values;
  for (const auto& run : study.runs()) {
    if (run.status != RunStatus::Complete || (split && run.split_id != *split)) continue;
    auto& per_name = values[run.method][labels_of(run)];
    for (const auto& m : study.metrics(run.id)) {
      if (m.take_id || m.variant != variant) continue;
      per_name[m.name].push_back(m.value);
    }
  }
  std::vector<ReportRow> rows;
  for (Method method : all_methods()) {
    const auto found = values.find(method_code(method));
    if (found == values.end()) continue;
    for (auto& [labels, v] : found->second) {
      ReportRow row;
      row.method = method;
      row.labels = labels;
      row.rmse_cm = stat(v["rmse_cm"]);
      row.bone_std_cm = stat(v["bone_std_cm"]);
      row.contact_frame_error = stat(v["contact_frame_error"]);
      row.hand_error_cm = stat(v["hand_error_cm"]);
      row.jerk_cm = stat(v["jerk_cm"]);
      row.runs = row.rmse_cm.n;
      row.paper = paper_row(method);
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace pairlab::trainer
