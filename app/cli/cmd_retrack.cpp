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
    // A take whose recording program died (a killed session) still reads `recording` until
    // the next writer marks it, as a session or `pairlab record` does on opening the study.
    Study study = open_study(args.study);
    for (const Id stale : study.mark_stale_recordings_interrupted()) {
      std::cout << "take " << terminal_safe(study.take(stale).key)
                << ": interrupted (the program recording it is gone)\n";
    }
    take_id = find_take_arg(study, args.take).id;
  }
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
  if (r.depth_finished) {
    std::cout << "its depth was never closed (the recording was stopped before it could end the "
                 "file): finished with its "
              << r.depth_frames << " frames\n";
  }
  if (r.untracked > 0) {
    std::cout << "its last " << r.untracked
              << " frames have no depth (the recording stopped before it was written): no body "
                 "in the new version\n";
  }
  std::cout << "take " << terminal_safe(r.take_key) << ": version " << r.version
            << " of its frames, " << r.frames << " frames by " << terminal_safe(r.tracker_detail)
            << "; ";
  if (r.in_use) {
    std::cout << "in use now\n";
  } else {
    std::cout << "the take still reads version 1 (pairlab take use-frames " << args.study << " "
              << terminal_safe(r.take_key) << " --version " << r.version << " to use it)\n";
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
