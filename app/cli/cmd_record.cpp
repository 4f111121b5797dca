// pairlab record STUDY --cell N: one take of a plan cell, headless. Frames go through the body
// tracker, pair assignment and the crash-safe recorder; "committed N" lines on stdout follow
// the recorder's commits, so a supervising script (and the crash test) knows what is safe.
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "capture/pair_assignment.h"
#include "capture/recorder.h"
#include "capture/take_depth.h"
#include "capture/tracker_choice.h"
#include "capture/virtual_tracker.h"
#include "dataset/cell_take.h"
#include "dataset/errors.h"
#include "dataset/study.h"

namespace pairlab::cli {
namespace {

volatile std::sig_atomic_t g_stop_requested = 0;
void request_stop(int) {
  g_stop_requested = 1;
}

struct RecordArgs {
  std::string study;
  Id cell = 0;
  double duration_s = 5.0;
  std::string uri;
  std::string virtual_options = "speed=1";
  unsigned seed = 0;
  double fps = 30.0;
  std::string tracker;  // empty: capture::default_tracker(uri)
  std::string tracker_file;
  std::string oni;
  bool no_oni = false;
};

// Where PairLab's tracker keeps the take's depth (capture/take_depth.h, the rule sessions
// follow too); none with --no-oni or another tracker.
std::filesystem::path depth_file(const RecordArgs& args, const Take& take,
                                 capture::TrackerChoice choice, std::string& stored) {
  if (args.no_oni || choice != capture::TrackerChoice::Pairlab) return {};
  capture::DepthFile depth = capture::new_depth_file(args.study, take.key, args.oni);
  stored = depth.stored;
  return depth.file;
}

void record(const RecordArgs& args) {
  using namespace capture;
  Study study = open_study(args.study);
  study.mark_stale_recordings_interrupted();
  CellPeople people;
  try {
    people = cell_people(study, args.cell);
  } catch (const StudyError& e) {
    throw UsageError("--cell " + std::to_string(args.cell) + ": " + e.what());
  }
  const PlanCell& cell = people.cell;
  const Participant& a = people.a;
  const Participant& b = people.b;
  const Condition& condition = people.condition;
  const unsigned seed = args.seed != 0 ? args.seed : static_cast<unsigned>(cell.id);
  const std::string uri = args.uri.empty() ? virtual_kinect_uri(a, b, condition, cell.repetition,
                                                                seed, args.virtual_options)
                                           : args.uri;

  Take take = cell_take(study, people);
  TrackerRequest request;
  if (!args.tracker.empty()) request.choice = tracker_choice_from_code(args.tracker);
  request.tracker_file = args.tracker_file;
  request.oni_path =
      depth_file(args, take, request.choice.value_or(default_tracker(uri)), take.oni_path);
  std::unique_ptr<BodyTracker> tracker;
  try {
    tracker = open_tracker(uri, request);
  } catch (...) {
    // Nothing recorded: no empty depth folder left beside the study either.
    std::error_code ignored;
    if (!request.oni_path.empty() && args.oni.empty())
      std::filesystem::remove(request.oni_path.parent_path(), ignored);
    throw;
  }
  take.fps = args.fps;
  take.layout = tracker->layout().name;
  take.source = is_virtual_kinect_uri(uri) ? TakeSource::Virtual : TakeSource::Live;
  take.source_detail = tracker->description();
  take.tracker = tracker->name();
  take.tracker_detail = tracker->description();

  std::mutex out_mutex;
  RecorderOptions options;
  options.fps = args.fps;
  options.on_commit = [&](const RecorderStats& stats) {
    std::lock_guard lock(out_mutex);
    std::cout << "committed " << stats.committed << std::endl;
  };
  Recorder recorder(args.study, take, options);
  {
    std::lock_guard lock(out_mutex);
    std::cout << "recording take " << recorder.take_id() << " " << take.key << " from " << uri
              << std::endl;
  }

  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  PairAssigner assigner(tracker->layout());
  std::string lost;
  // A failed write (a full disk) ends the take at once: later frames could not be kept.
  while (!g_stop_requested && !recorder.error()) {
    std::optional<BodyFrame> frame;
    try {
      frame = tracker->next_frame(std::chrono::milliseconds(500));
    } catch (const TrackerError& e) {
      lost = e.what();
      break;
    }
    if (!frame) continue;
    const PairedFrame paired = assigner.assign(*frame);
    if (args.duration_s > 0 && paired.frame.time_s >= args.duration_s) break;
    recorder.push(paired.frame);
  }
  TakeStatus status = TakeStatus::Interrupted;
  try {
    status = lost.empty() ? recorder.finish() : recorder.interrupt("device lost: " + lost);
  } catch (const RecorderError&) {
    if (!recorder.error()) throw;  // not a failed write (e.g. the disk too slow to finish)
    // A failed write: reported below with the frames that were saved before it.
  }
  const std::optional<std::string> write_error = recorder.error();
  // Whether or not the disk let the recorder write `interrupted`, the take ended here; with
  // the writer gone every reader and the next recording treat it as interrupted.
  if (write_error) status = TakeStatus::Interrupted;
  const RecorderStats stats = recorder.stats();
  std::lock_guard lock(out_mutex);
  std::cout << "take " << recorder.take_id() << " " << take.key << ": " << take_status_code(status)
            << ", " << stats.committed << " frames, " << stats.dropped
            << " dropped, p99 arrival->commit " << format_fixed(stats.p99_latency_ms, 1) << " ms"
            << std::endl;
  for (const auto& warning : assigner.report().warnings()) {
    std::cout << "warning: " << warning << std::endl;
  }
  // Exit codes by whose failure it was (docs/cli.md): the disk or the server that did not take
  // the frames, the sensor that was lost.
  if (write_error) {
    throw Error(recorder.error_kind(), "take " + take.key + " interrupted after " +
                                           std::to_string(stats.committed) +
                                           " saved frames: " + *write_error);
  }
  if (!lost.empty()) {
    throw EnvironmentFailed(ErrorKind::Device,
                            "take " + take.key + " interrupted: device lost: " + lost);
  }
}

void register_record(CLI::App& root) {
  auto* cmd = root.add_subcommand("record", "Record one take of a plan cell, without a display");
  auto args = std::make_shared<RecordArgs>();
  cmd->add_option("study", args->study, "Study file")->required();
  number_option(cmd, "--cell", args->cell, "Plan cell id (see `pairlab info`)", 1)->required();
  number_option(cmd, "--duration", args->duration_s,
                "Seconds of device time to record; 0: until Ctrl-C", 0.0, 3600.0)
      ->capture_default_str();
  cmd->add_option("--uri", args->uri,
                  "Device URI; default: the virtual Kinect playing the cell's condition "
                  "(pairlab-virtual://...: its ground truth by default)");
  cmd->add_option("--tracker", args->tracker,
                  "Skeleton tracker: " + capture::tracker_choice_codes() +
                      " (default: virtual for the virtual Kinect, else NiTE2 where installed, "
                      "else PairLab's; see `pairlab devices`)");
  cmd->add_option("--tracker-file", args->tracker_file,
                  "PairLab tracker file (default: the built one, or PAIRLAB_TRACKER_FILE)");
  cmd->add_option("--oni", args->oni,
                  "With --tracker pairlab: keep the depth here (default: <study>-depth/<take>.oni "
                  "beside a study file), for `pairlab retrack`");
  cmd->add_flag("--no-oni", args->no_oni, "Keep no depth (the take cannot be retracked)");
  cmd->add_option("--virtual", args->virtual_options,
                  "Extra virtual Kinect scenario keys for the default URI, e.g. "
                  "speed=0&depth=off&disconnect_after=90")
      ->capture_default_str();
  number_option(cmd, "--seed", args->seed, "Simulator seed for the default URI (default: cell id)");
  cmd->callback([args] { record(*args); });
}

}  // namespace
PAIRLAB_COMMAND(register_record);
}  // namespace pairlab::cli
