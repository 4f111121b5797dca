// pairlab report: table 1 of the paper from the study's runs, by split, mean ± sd over seeds,
// with the paper's numbers beside, and the label policy of the runs (runs on other labels are
// other rows); --csv for scripts. The texts of the cells are trainer/report.h's, as the studio's.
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
          "contact_frame_error_sd,hand_error_cm,hand_error_cm_sd,jerk,labels,split,seeds\n");
    } else {
      std::printf(
          "| split | method | runs | labels | RMSE cm | bone-length std cm | contact-frame error | "
          "hand error at contact cm | jerk cm | paper (RMSE / bone / frame / hand) |\n");
      std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    }
    for (const auto& row : rows) {
      const std::string code = trainer::method_code(row.method);
      const trainer::Stat s[] = {row.rmse_cm, row.bone_std_cm, row.contact_frame_error,
                                 row.hand_error_cm, row.jerk_cm};
      if (args->csv) {
        // One seed has no spread: the sd cells stay empty rather than read 0.
        const auto sd = [](const trainer::Stat& stat) {
          char cell[32] = "";
          if (stat.n > 1) std::snprintf(cell, sizeof cell, "%.4f", stat.sd);
          return std::string(cell);
        };
        std::printf("%s,%d,%.4f,%s,%.4f,%s,%.4f,%s,%.4f,%s,%.4f,%s,%s,%d\n", code.c_str(), row.runs,
                    s[0].mean, sd(s[0]).c_str(), s[1].mean, sd(s[1]).c_str(), s[2].mean,
                    sd(s[2]).c_str(), s[3].mean, sd(s[3]).c_str(), s[4].mean, row.labels.c_str(),
                    row.split.c_str(), row.seeds);
        continue;
      }
      const trainer::ReportCells c = trainer::report_cells(row);
      // A method with runs of several configurations has a row per configuration: say which.
      std::string labels = c.labels;
      if (std::count_if(rows.begin(), rows.end(), [&](const trainer::ReportRow& r) {
            return r.method == row.method && r.split_id == row.split_id;
          }) > 1)
        labels += "; " + row.configuration;
      else if (!row.base.empty())
        labels += "; from " + row.base;  // a fine-tuned run says which base it started from
      const std::string paper = row.paper ? c.rmse_cm.paper + " / " + c.bone_std_cm.paper + " / " +
                                                c.contact_frame_error.paper + " / " +
                                                c.hand_error_cm.paper
                                          : "—";
      std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", c.split.c_str(),
                  c.method.c_str(), c.runs.c_str(), labels.c_str(), c.rmse_cm.ours.c_str(),
                  c.bone_std_cm.ours.c_str(), c.contact_frame_error.ours.c_str(),
                  c.hand_error_cm.ours.c_str(), c.jerk_cm.ours.c_str(), paper.c_str());
    }
  });
}

PAIRLAB_COMMAND(register_report);

}  // namespace
}  // namespace pairlab::cli
