// pairlab report: table 1 of the paper from the study's runs, mean ± sd over seeds, with the
// paper's numbers beside, and the label policy of the runs (runs on other labels are other
// rows); --csv for scripts.
#include <algorithm>
#include <cstdio>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "dataset/study.h"
#include "trainer/method.h"
#include "trainer/report.h"

namespace pairlab::cli {
namespace {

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
    Study study = open_study(args->study, StudyAccess::ReadOnly);
    std::optional<Id> split;
    if (!args->split.empty()) {
      const auto s = study.find_split(args->split);
      if (!s) throw UsageError("no split named '" + args->split + "' in " + args->study);
      split = s->id;
    }
    const auto rows = trainer::report_table(
        study, split,
        args->start == "mean" ? trainer::StartPose::MeanPose : trainer::StartPose::TrueFirstFrame);
    if (rows.empty()) throw UsageError("no complete runs with metrics in " + args->study);
    if (args->csv) {
      std::printf(
          "method,runs,rmse_cm,rmse_cm_sd,bone_std_cm,bone_std_cm_sd,contact_frame_error,"
          "contact_frame_error_sd,hand_error_cm,hand_error_cm_sd,jerk,labels\n");
    } else {
      std::printf(
          "| method | runs | labels | RMSE cm | bone-length std cm | contact-frame error | hand "
          "error at contact cm | jerk cm | paper (RMSE / bone / frame / hand) |\n");
      std::printf("|---|---|---|---|---|---|---|---|---|\n");
    }
    for (const auto& row : rows) {
      const std::string code = trainer::method_code(row.method);
      const trainer::Stat s[] = {row.rmse_cm, row.bone_std_cm, row.contact_frame_error,
                                 row.hand_error_cm, row.jerk_cm};
      if (args->csv) {
        std::printf("%s,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%s\n", code.c_str(),
                    row.runs, s[0].mean, s[0].sd, s[1].mean, s[1].sd, s[2].mean, s[2].sd, s[3].mean,
                    s[3].sd, s[4].mean, row.labels.c_str());
        continue;
      }
      // A method with runs of several configurations has a row per configuration: say which.
      std::string labels = row.labels;
      if (std::count_if(rows.begin(), rows.end(),
                        [&](const trainer::ReportRow& r) { return r.method == row.method; }) > 1)
        labels += "; " + row.configuration;
      char paper[96] = "—";
      if (row.paper) {
        std::snprintf(paper, sizeof paper, "%.2f / %.2f / %.2f / %.1f", row.paper->rmse_cm,
                      row.paper->bone_std_cm, row.paper->contact_frame_error,
                      row.paper->hand_error_cm);
      }
      std::printf(
          "| %s | %d | %s | %.2f ± %.2f | %.2f ± %.2f | %.2f ± %.2f | %.1f ± %.1f | %.3f | %s |\n",
          trainer::method_title(row.method).c_str(), row.runs, labels.c_str(), s[0].mean, s[0].sd,
          s[1].mean, s[1].sd, s[2].mean, s[2].sd, s[3].mean, s[3].sd, s[4].mean, paper);
    }
  });
}

PAIRLAB_COMMAND(register_report);

}  // namespace
}  // namespace pairlab::cli
