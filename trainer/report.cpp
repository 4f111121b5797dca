#include "trainer/report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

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

std::string configuration_text(Method method, const HyperParameters& h) {
  std::ostringstream out;
  out << std::setprecision(3);
  if (method == Method::Vogt) {
    out << "window " << h.vogt_window << " · PCA " << h.vogt_pca_input << "/" << h.vogt_pca_output
        << " · hidden " << h.vogt_hidden;
  } else {
    out << "hidden " << h.hidden << " · " << h.layers << (h.layers == 1 ? " layer" : " layers");
  }
  out << " · " << h.epochs << " epochs · batch " << h.batch << " · lr " << h.learning_rate
      << " · patience " << h.patience;
  if (method != Method::Vogt && (h.w_rel != 1.0 || h.w_abs != 1.0))
    out << " · weights " << h.w_rel << "/" << h.w_abs;
  // Rows that differ only in these were indistinguishable in the table before.
  if (h.augment) out << " · augmented";
  if (h.epoch_clips > 0) out << " · " << h.epoch_clips << " clips/epoch";
  if (h.input_dropout > 0) out << " · dropout " << h.input_dropout;
  if (h.weight_decay > 0) out << " · decay " << h.weight_decay;
  if (h.multi_answer) out << " · multi-answer";
  out << (h.validate_by_participant ? " · validated on held-back participants"
                                    : " · validated on random clips");
  return out.str();
}

std::vector<ReportRow> report_table(const Study& study, std::optional<Id> split, StartPose start) {
  const std::string variant = start_pose_code(start);
  struct Group {
    std::string labels, configuration;
    std::vector<Id> runs;
    std::map<std::string, std::vector<double>> values;  // metric name -> one value per run
  };
  // method -> (labels, configuration key) -> group, in the order runs were made
  std::map<std::string, std::map<std::pair<std::string, std::string>, Group>> groups;
  for (const auto& run : study.runs()) {
    if (run.status != RunStatus::Complete || (split && run.split_id != *split)) continue;
    std::string key = run.hyperparameters, text = "not readable";
    try {
      const Method method = method_from_code(run.method);
      RunConfiguration c = RunConfiguration::from_json(run.hyperparameters);
      text = configuration_text(method, c.hyper);
      // Seeds are what a row averages over; threads change the speed, not the model.
      c.hyper.seed = 0;
      c.hyper.threads = 0;
      c.labels.reset();
      key = c.to_json();
    } catch (const std::invalid_argument&) {
      // A configuration this version cannot read is a row of its own.
    }
    Group& g = groups[run.method][{labels_of(run), key}];
    g.labels = labels_of(run);
    g.configuration = text;
    g.runs.push_back(run.id);
    for (const auto& m : study.metrics(run.id)) {
      if (m.take_id || m.variant != variant) continue;
      g.values[m.name].push_back(m.value);
    }
  }
  std::vector<ReportRow> rows;
  for (Method method : all_methods()) {
    const auto found = groups.find(method_code(method));
    if (found == groups.end()) continue;
    std::vector<const Group*> ordered;
    for (const auto& [key, g] : found->second) ordered.push_back(&g);
    std::sort(ordered.begin(), ordered.end(), [](const Group* a, const Group* b) {
      return std::tie(a->labels, a->runs.front()) < std::tie(b->labels, b->runs.front());
    });
    for (const Group* g : ordered) {
      auto v = g->values;
      ReportRow row;
      row.method = method;
      row.labels = g->labels;
      row.configuration = g->configuration;
      row.run_ids = g->runs;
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
