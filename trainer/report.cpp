#include "trainer/report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "dataset/errors.h"
#include "trainer/crossval.h"
#include "trainer/method_type.h"
#include "trainer/run_configuration.h"

namespace pairlab::trainer {
namespace {

// One value per seed: the mean of the seed's runs (a repeated seed is one experiment).
Stat stat(const std::map<unsigned, std::vector<double>>& by_seed) {
  std::vector<double> v;
  for (const auto& [seed, values] : by_seed) {
    double sum = 0;
    for (double x : values) sum += x;
    if (!values.empty()) v.push_back(sum / static_cast<double>(values.size()));
  }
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
  } catch (const RefusedInput&) {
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
  const MethodType& type = method_type(method);
  out << type.size_text(h);
  out << " · " << h.epochs << " epochs · batch " << h.batch << " · lr " << h.learning_rate
      << " · patience " << h.patience;
  out << type.loss_weights_text(h);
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

std::string stat_text(const Stat& s, int decimals) {
  if (s.n == 0) return "—";
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << s.mean << " ± ";
  if (s.n == 1) {
    out << "—";
  } else {
    out << s.sd;
  }
  return out.str();
}

std::string runs_text(const ReportRow& row) {
  if (row.seeds == row.runs) return std::to_string(row.runs);
  return std::to_string(row.runs) + (row.runs == 1 ? " run, " : " runs, ") +
         std::to_string(row.seeds) + (row.seeds == 1 ? " seed" : " seeds");
}

ReportCells report_cells(const ReportRow& row) {
  const auto fixed = [](double value, int decimals) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(decimals) << value;
    return out.str();
  };
  const auto metric = [&](const Stat& ours, double PaperRow::*paper, int decimals) {
    return MetricCell{stat_text(ours, decimals),
                      row.paper ? fixed((*row.paper).*paper, decimals) : std::string()};
  };
  ReportCells c;
  c.split = row.split;
  c.method = method_title(row.method);
  c.runs = runs_text(row);
  c.labels = row.labels;
  c.configuration = row.configuration;
  if (row.seeds != row.runs)
    c.runs_note =
        "Runs of one configuration with the same seed repeat one experiment: the mean and spread "
        "are over distinct seeds.";
  c.rmse_cm = metric(row.rmse_cm, &PaperRow::rmse_cm, 2);
  c.bone_std_cm = metric(row.bone_std_cm, &PaperRow::bone_std_cm, 2);
  c.contact_frame_error = metric(row.contact_frame_error, &PaperRow::contact_frame_error, 2);
  c.hand_error_cm = metric(row.hand_error_cm, &PaperRow::hand_error_cm, 1);
  // The paper gives no jerk; the table has always shown its mean alone.
  c.jerk_cm.ours = row.jerk_cm.n ? fixed(row.jerk_cm.mean, 3) : "—";
  return c;
}

std::vector<ReportRow> report_table(const Study& study, std::optional<Id> split, StartPose start) {
  const std::string variant = start_pose_code(start);
  struct Group {
    std::string labels, configuration, base;
    std::vector<Id> runs;
    std::set<unsigned> seeds;  // of the runs with metrics
    int measured = 0;          // runs with metrics
    // metric name -> seed -> one value per run
    std::map<std::string, std::map<unsigned, std::vector<double>>> values;
  };
  std::map<Id, std::string> split_names;
  for (const Split& s : study.splits()) split_names[s.id] = s.name;
  // (split, method) -> (labels, configuration key) -> group, in the order runs were made
  std::map<std::pair<Id, std::string>, std::map<std::pair<std::string, std::string>, Group>> groups;
  for (const auto& run : study.runs()) {
    if (run.status != RunStatus::Complete || (split && run.split_id != *split)) continue;
    if (!split && is_crossval_split(split_names[run.split_id])) continue;
    std::string key = run.hyperparameters, text = "not readable", base;
    try {
      const Method method = method_from_code(run.method);
      RunConfiguration c = RunConfiguration::from_json(run.hyperparameters);
      text = configuration_text(method, c.hyper);
      // Fine-tuned runs are rows of their own (the base is part of the key below).
      if (c.base) base = base_model_text(c);
      if (c.base) text += " · from " + base;
      // Seeds are what a row averages over; threads change the speed, not the model.
      c.hyper.seed = 0;
      c.hyper.threads = 0;
      // Which fields a user typed is not what was trained: `--seed 2` and no flag are one row.
      c.hyper.given.clear();
      c.labels.reset();
      key = c.to_json();
    } catch (const RefusedInput&) {
      // A configuration this version cannot read is a row of its own.
    }
    Group& g = groups[{run.split_id, run.method}][{labels_of(run), key}];
    g.labels = labels_of(run);
    g.configuration = text;
    g.base = base;
    g.runs.push_back(run.id);
    bool measured = false;
    for (const auto& m : study.metrics(run.id)) {
      if (m.take_id || m.variant != variant) continue;
      g.values[m.name][run.seed].push_back(m.value);
      measured = measured || m.name == "rmse_cm";
    }
    if (measured) {
      ++g.measured;
      g.seeds.insert(run.seed);
    }
  }
  std::vector<ReportRow> rows;
  std::set<Id> split_ids;
  for (const auto& [key, g] : groups) split_ids.insert(key.first);
  for (Id split_id : split_ids) {
    for (Method method : all_methods()) {
      const auto found = groups.find({split_id, method_code(method)});
      if (found == groups.end()) continue;
      std::vector<const Group*> ordered;
      for (const auto& [key, g] : found->second) ordered.push_back(&g);
      std::sort(ordered.begin(), ordered.end(), [](const Group* a, const Group* b) {
        return std::tie(a->labels, a->runs.front()) < std::tie(b->labels, b->runs.front());
      });
      for (const Group* g : ordered) {
        auto v = g->values;
        ReportRow row;
        row.split_id = split_id;
        row.split = split_names[split_id];
        row.method = method;
        row.labels = g->labels;
        row.configuration = g->configuration;
        row.base = g->base;
        row.run_ids = g->runs;
        row.rmse_cm = stat(v["rmse_cm"]);
        row.bone_std_cm = stat(v["bone_std_cm"]);
        row.contact_frame_error = stat(v["contact_frame_error"]);
        row.hand_error_cm = stat(v["hand_error_cm"]);
        row.jerk_cm = stat(v["jerk_cm"]);
        row.runs = g->measured;
        row.seeds = static_cast<int>(g->seeds.size());
        row.paper = paper_row(method);
        rows.push_back(row);
      }
    }
  }
  return rows;
}

std::string run_description(const Study& study, const TrainingRun& run) {
  std::ostringstream out;
  out << "run #" << run.id << " " << run.method << " on ";
  try {
    out << study.split(run.split_id).name;
  } catch (const StudyError&) {
    out << "split " << run.split_id;
  }
  out << " · labels " << labels_of(run);
  int configured = 0;
  try {
    const auto configuration = RunConfiguration::from_json(run.hyperparameters);
    configured = configuration.hyper.epochs;
    if (configuration.base) out << " · from " << base_model_text(configuration);
  } catch (const RefusedInput&) {
  }
  int trained = 0;
  std::optional<double> rmse;
  const std::string variant = start_pose_code(StartPose::TrueFirstFrame);
  for (const auto& m : study.metrics(run.id)) {
    if (m.take_id) continue;
    if (m.name == "train_loss" && m.variant.rfind("epoch=", 0) == 0) ++trained;
    if (m.name == "rmse_cm" && m.variant == variant) rmse = m.value;
  }
  if (trained > 0 && configured > trained) {
    out << " · " << trained << " of " << configured << " epochs";
  } else if (trained > 0 || configured > 0) {
    const int epochs = trained > 0 ? trained : configured;
    out << " · " << epochs << (epochs == 1 ? " epoch" : " epochs");
  }
  if (rmse) {
    out << " · RMSE " << std::fixed << std::setprecision(2) << *rmse << " cm";
  } else {
    out << " · no test RMSE";
  }
  out << " · seed " << run.seed;
  if (run.status != RunStatus::Complete) out << " (" << run_status_code(run.status) << ")";
  return out.str();
}

}  // namespace pairlab::trainer
