// pairlab retrack STUDY --take T [--tracker FILE] [--use]: a take's recorded depth (.oni) tracked
// again with PairLab's tracker into a new version of its frames; the recorded frames are kept
// and stay in use unless --use (or `pairlab take use-frames`) chooses the new version.
#include <iostream>
#include <memory>

#include "app/cli/annotate_util.h"
#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "capture/retrack.h"
#include "dataset/study.h"

namespace pairlab::cli {
namespace {

struct RetrackArgs {
  std::string study;
  std::string take;
  std::string tracker_file;
  bool use = false;
};

void retrack(const RetrackArgs& args) {
  Id take_id = 0;
  {
    const Study study = open_study(args.study, StudyAccess::ReadOnly);
    take_id = find_take_arg(study, args.take).id;
  }
  // A take whose recording program died (a killed session) still reads `recording` until the
  // next writer marks it, as a session or `pairlab record` does on opening the study.
  for (const std::string& line : capture::mark_gone_recordings(args.study))
    std::cout << terminal_safe(line) << "\n";
  capture::RetrackOptions options;
  options.tracker_file = args.tracker_file;
  options.use = args.use;
  int shown = -1;
  // A line every 30 frames: a supervising script (and the kill test) sees it work.
  options.progress = [&shown](int done, int total) {
    if (done / 30 != shown) {
      shown = done / 30;
      std::cout << "tracked " << done << "/" << total << " frames" << std::endl;
    }
    return true;
  };
  const capture::RetrackResult r = capture::retrack_take(args.study, take_id, options);
  const auto lines = capture::retrack_report(r);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::cout << terminal_safe(lines[i]);
    if (i + 1 == lines.size() && !r.in_use) {
      std::cout << " (pairlab take use-frames " << args.study << " " << terminal_safe(r.take_key)
                << " --version " << r.version << " to use it)";
    }
    std::cout << "\n";
  }
}

void register_retrack(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "retrack", "Track a take's recorded depth again into a new version of its frames");
  auto args = std::make_shared<RetrackArgs>();
  cmd->add_option("study", args->study, "Study file")->required();
  cmd->add_option("--take", args->take, "Take key or id")->required();
  cmd->add_option("--tracker", args->tracker_file,
                  "PairLab tracker file (default: the built one, or PAIRLAB_TRACKER_FILE)");
  cmd->add_flag("--use", args->use, "Make the new version the one the take reads");
  cmd->callback([args] { retrack(*args); });
}

}  // namespace
PAIRLAB_COMMAND(register_retrack);
}  // namespace pairlab::cli
