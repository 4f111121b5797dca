// pairlab report: table 1 of the paper from the study's runs, mean ± sd over seeds, with the
// paper's numbers beside; --csv for scripts.
#include <cmath>
#include <cstdio>
#include <map>

#include "app/cli/command.h"
#include "dataset/study.h"
#include "trainer/method.h"

namespace pairlab::cli {
namespace {

struct Paper {
  double rmse, bone, frame, hand;
};
const std::map<std::string, Paper>& paper_table() {
  static const std::map<std::string, Paper> t{{"vogt", {8.18, 4.91, 12.74, 54.4}},
                                              {"lstm-abs", {3.96, 3.58, 4.45, 17.6}},
                                              {"lstm-rel", {3.92, 3.32, 4.39, 16.3}},
                                              {"proposed", {3.64, 3.10, 3.69, 13.4}}};
  return t;
}

struct Stat {
  double mean = NAN, sd = NAN;
  int n = 0;
};
Stat stat(const std::vector<double>& v) {
  Stat s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / v.size();
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(ss / (v.size() - 1)) : 0.0;
  return s;
}

void register_report(CLI::App& root) {
  auto* cmd = root.add_subcommand("report", "Print table 1 for the study's complete runs");
  struct Args {
    std::string study, split, start = "true";
    bool csv = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("study", args->study, "study file")->required();
  cmd->add_option("--split", args->split, "only runs on this split");
  cmd->add_option("--y0", args->start, "start pose of the evaluation: true | mean")
      ->check(CLI::IsMember({"true", "mean"}));
  cmd->add_flag("--csv", args->csv, "one CSV row per method");
  cmd->callback([args] {
    Study study = Study::open(args->study);
    std::optional<Id> split;
    if (!args->split.empty()) {
      const auto s = study.find_split(args->split);
      if (!s) throw UsageError("no split named '" + args->split + "' in " + args->study);
      split = s->id;
    }
    const std::string variant = "y0=" + args->start;
    const std::vector<std::string> names{"rmse_cm", "bone_std_cm", "contact_frame_error",
                                         "hand_error_cm", "jerk_cm"};
    std::map<std::string, std::map<std::string, std::vector<double>>> values;
    for (const auto& run : study.runs()) {
      if (run.status != RunStatus::Complete || (split && run.split_id != *split)) continue;
      bool any = false;
      for (const auto& m : study.metrics(run.id)) {
        if (m.take_id || m.variant != variant) continue;
        values[run.method][m.name].push_back(m.value);
        any = true;
      }
      if (!any) values[run.method];
    }
    if (values.empty()) throw UsageError("no complete runs with metrics in " + args->study);
    if (args->csv) {
      std::printf(
          "method,runs,rmse_cm,rmse_cm_sd,bone_std_cm,bone_std_cm_sd,contact_frame_error,"
          "contact_frame_error_sd,hand_error_cm,hand_error_cm_sd,jerk\n");
    } else {
      std::printf(
          "| method | runs | RMSE cm | bone-length std cm | contact-frame error | hand error at "
          "contact cm | jerk cm | paper (RMSE / bone / frame / hand) |\n");
      std::printf("|---|---|---|---|---|---|---|---|\n");
    }
    for (trainer::Method method : trainer::all_methods()) {
      const std::string code = trainer::method_code(method);
      if (!values.count(code)) continue;
      auto& v = values[code];
      std::vector<Stat> s;
      for (const auto& n : names) s.push_back(stat(v[n]));
      const int runs = static_cast<int>(std::max<std::size_t>(v["rmse_cm"].size(), 0));
      if (args->csv) {
        std::printf("%s,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", code.c_str(), runs,
                    s[0].mean, s[0].sd, s[1].mean, s[1].sd, s[2].mean, s[2].sd, s[3].mean, s[3].sd,
                    s[4].mean);
        continue;
      }
      const auto p = paper_table().find(code);
      char paper[96] = "—";
      if (p != paper_table().end()) {
        std::snprintf(paper, sizeof paper, "%.2f / %.2f / %.2f / %.1f", p->second.rmse,
                      p->second.bone, p->second.frame, p->second.hand);
      }
      std::printf(
          "| %s | %d | %.2f ± %.2f | %.2f ± %.2f | %.2f ± %.2f | %.1f ± %.1f | %.3f | %s |\n",
          trainer::method_title(method).c_str(), runs, s[0].mean, s[0].sd, s[1].mean, s[1].sd,
          s[2].mean, s[2].sd, s[3].mean, s[3].sd, s[4].mean, paper);
    }
  });
}

PAIRLAB_COMMAND(register_report);

}  // namespace
}  // namespace pairlab::cli
