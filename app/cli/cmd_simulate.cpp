// pairlab simulate STUDY: the demo study from simulated performers (capture/simulate_study.h
// says how it is recorded); this file reads the flags into capture::SimulateOptions.
#include <iostream>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "capture/pairlab_tracker.h"
#include "capture/simulate_study.h"
#include "sim/pilot.h"

namespace pairlab::cli {
namespace {

void progress(std::size_t done, std::size_t total) {
  if (done % 50 == 0 || done == total) {
    std::cerr << "\rsimulated " << done << "/" << total << " takes" << std::flush;
  }
}

void simulate(const capture::SimulateOptions& options) {
  capture::SimulateReport report;
  try {
    report = capture::simulate_study(options, progress);
  } catch (const capture::SimulatedTakesFailed&) {
    std::cerr << "\n";
    throw;
  }
  std::cerr << "\n";
  std::cout << "simulated " << report.takes << " takes (" << report.frames << " frames) into "
            << options.study << (options.direct ? " in process" : " through the virtual Kinect")
            << " in " << format_fixed(report.seconds, 1) << " s (seed " << report.seed << ")\n";
}

void register_simulate(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "simulate",
      "Record simulated performers: creates the paper's study if the file is missing, "
      "else fills the plan's pending cells");
  auto args = std::make_shared<capture::SimulateOptions>();
  cmd->add_option("study", args->study, "Study file")->required();
  number_option(cmd, "--takes", args->takes, "Record at most N takes (default: every pending cell)",
                1, 1000000);
  number_option(cmd, "--seed", args->seed, "Simulator seed for a new study")->capture_default_str();
  number_option(cmd, "--threads", args->threads,
                "Takes recorded at once (default: twice the cores; --direct: the cores)", 1, 64);
  cmd->add_flag("--direct", args->direct,
                "Write the simulator's frames straight into the study, without the virtual "
                "Kinect, the tracker and the recorder");
  cmd->add_option("--sensor", args->sensor,
                  "The sensor model: ideal (the default) or realistic (bone lengths that vary, "
                  "depth-dependent jitter, hands lost at contact, arms lost for seconds, A on "
                  "either side; docs/simulator.md)")
      ->check(CLI::IsMember({"ideal", "realistic"}));
  auto tracker = std::make_shared<std::string>("virtual");
  auto tracker_file = std::make_shared<std::string>();
  cmd->add_option("--tracker", *tracker,
                  "Who finds the joints: virtual (the virtual Kinect's ground truth, the "
                  "default) or pairlab (PairLab's tracker on the rendered depth; with --virtual "
                  "bodies=off&body=clothed a depth-only session)")
      ->check(CLI::IsMember({"virtual", "pairlab"}));
  cmd->add_option("--tracker-file", *tracker_file,
                  "The tracker file of --tracker pairlab (default: the one PairLab finds)");
  auto no_oni = std::make_shared<bool>(false);
  cmd->add_flag("--no-oni", *no_oni,
                "With --tracker pairlab: keep no depth (by default each take keeps its .oni "
                "beside the study, <study>-depth/<take>.oni, for `pairlab retrack`)");
  cmd->add_option("--virtual", args->virtual_options,
                  "Extra virtual Kinect keys (faults, noise), e.g. noise=off&drop_frames=0,7 "
                  "or disconnect_after=60");
  // A pilot study: the flags fill a sim::PilotStudy, the plan and choreography are sim/'s.
  auto pilot = std::make_shared<sim::PilotStudy>();
  auto pilot_hands = std::make_shared<std::string>(pilot->hands.code());
  auto pilot_on = std::make_shared<bool>(false);
  auto* pilot_flag = cmd->add_flag("--pilot", *pilot_on,
                                   "Make a lab's pilot study instead of the paper's: a few pairs, "
                                   "one hand combination, a dozen repetitions, the pilot "
                                   "choreography (docs/simulator.md); needs --direct");
  number_option(cmd, "--pilot-pairs", pilot->pairs, "Pairs in a --pilot study (default 3)", 1, 20)
      ->needs(pilot_flag);
  number_option(cmd, "--pilot-repetitions", pilot->repetitions,
                "Takes per pair in a --pilot study (default 12)", 1, 200)
      ->needs(pilot_flag);
  cmd->add_option("--pilot-hands", *pilot_hands,
                  "Hand combination of a --pilot study: RR (default), RL, LR, LL or BB")
      ->check(CLI::IsMember({"RR", "RL", "LR", "LL", "BB"}))
      ->needs(pilot_flag);
  cmd->callback([args, pilot, pilot_hands, pilot_on, tracker, tracker_file, no_oni] {
    if (*no_oni && *tracker != "pairlab") throw UsageError("--no-oni is for --tracker pairlab");
    args->keep_depth = !*no_oni;
    if (*tracker == "pairlab") {
      args->tracker_file = tracker_file->empty() ? capture::default_tracker_file()
                                                 : std::filesystem::path(*tracker_file);
    } else if (!tracker_file->empty()) {
      throw UsageError("--tracker-file is for --tracker pairlab");
    }
    if (*pilot_on) {
      pilot->hands = HandCombination::from_code(*pilot_hands);
      pilot->validate();
      args->pilot = *pilot;
    }
    simulate(*args);
  });
}

}  // namespace
PAIRLAB_COMMAND(register_simulate);
}  // namespace pairlab::cli
