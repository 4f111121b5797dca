#include "capture/retrack.h"

#include <cmath>
#include <optional>
#include <vector>

#include "capture/depth_stream.h"
#include "capture/oni_finish.h"
#include "capture/oni_trim.h"
#include "capture/pairlab_tracker.h"
#include "dataset/errors.h"
#include "dataset/pair_assignment.h"
#include "dataset/study.h"

namespace pairlab::capture {
namespace {

struct TrackedFrame {
  long long device_time_us = 0;
  Frame frame;
};

// Every frame of the file through the tracker and pair assignment, in order: both are stateful,
// and live they saw the same frames in the same order.
std::vector<TrackedFrame> track_file(const std::filesystem::path& file, const std::string& what,
                                     const RetrackOptions& options, std::string& description) {
  const std::filesystem::path tracker_file =
      options.tracker_file.empty() ? default_tracker_file() : options.tracker_file;
  auto depth = std::make_unique<DepthStream>(file.string());
  const int total = depth->sensor().playback_frame_count();
  auto tracker = open_pairlab_tracker(std::move(depth), tracker_file);
  description = tracker->description();
  PairAssigner assigner(tracker->layout());
  std::vector<TrackedFrame> out;
  while (true) {
    std::optional<BodyFrame> frame;
    try {
      frame = tracker->next_frame(std::chrono::milliseconds(2000));
    } catch (const TrackerError&) {
      break;  // the end of the recording
    }
    if (!frame) {
      throw EnvironmentFailed(ErrorKind::Device,
                              what + ": no depth frame from " + file.string() + " in 2 s");
    }
    TrackedFrame tracked;
    tracked.device_time_us = frame->device_time_us;
    tracked.frame = assigner.assign(*frame).frame;
    out.push_back(std::move(tracked));
    if (options.progress && !options.progress(static_cast<int>(out.size()), total)) {
      throw RetrackCancelled(what + ": retrack cancelled; nothing written");
    }
  }
  return out;
}

float centre_distance(const Pose& x, const Pose& y) {
  const auto cx = body_centre(x);
  const auto cy = body_centre(y);
  if (!cx || !cy) return 0.0f;
  return (*cx - *cy).norm();
}

}  // namespace

std::filesystem::path take_depth_file(const std::filesystem::path& study, const Take& take) {
  const std::filesystem::path oni = take.oni_path;
  if (oni.is_absolute() || StudyLocation::parse(study.string()).is_server()) return oni;
  return study.parent_path() / oni;
}

RetrackResult retrack_take(const std::filesystem::path& study_path, Id take_id,
                           const RetrackOptions& options) {
  std::vector<Frame> recorded;
  Take take;
  {
    const Study study = Study::open(study_path, StudyAccess::ReadOnly);
    take = study.take(take_id);
    recorded = study.frames(take_id, 1);
  }
  const std::string what = "take " + take.key;
  if (take.status == TakeStatus::Recording) throw RefusedInput(what + " is still recording");
  if (take.source == TakeSource::Generated) {
    throw RefusedInput(what + " is generated; only recorded takes have depth to track again");
  }
  if (take.oni_path.empty()) {
    throw RefusedInput(what +
                       " was recorded without its depth (no .oni kept); there is nothing "
                       "to track again");
  }
  const std::filesystem::path file = take_depth_file(study_path, take);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    // Moved or deleted: say where the take looks for it, so the user can put it back.
    const bool beside = !std::filesystem::path(take.oni_path).is_absolute() &&
                        !StudyLocation::parse(study_path.string()).is_server();
    throw RefusedInput(what + ": its depth " + file.string() + " is missing (moved or deleted?); " +
                       (beside ? "the take looks for it beside the study file, as " +
                                     take.oni_path + ": put it back there to retrack the take"
                               : "put it back there to retrack the take"));
  }

  RetrackResult result;
  result.take_id = take_id;
  result.take_key = take.key;
  // A take killed mid-recording left its depth unclosed: finished first, so it plays.
  if (const auto finished = finish_unclosed_recording(file)) {
    result.depth_finished = true;
    result.depth_frames = finished->frames;
  } else {
    trim_closed_recording(file);  // one closed before OpenNI2's padding was cut (oni_trim.h)
  }
  const auto tracked = track_file(file, what, options, result.tracker_detail);
  if (tracked.empty())
    throw RefusedInput(what + ": its depth " + file.string() + " holds no frame");

  // The take's frame i is the file's frame at the take's time since the first frame.
  const double half_frame_s = 0.5 / take.fps;
  std::vector<Frame> frames;
  frames.reserve(recorded.size());
  std::size_t j = 0;
  for (const Frame& mine : recorded) {
    const auto since_first = [&](std::size_t k) {
      return static_cast<double>(tracked[k].device_time_us - tracked[0].device_time_us) * 1e-6;
    };
    while (j < tracked.size() && since_first(j) < mine.time_s - half_frame_s) ++j;
    if (j >= tracked.size() && (result.depth_finished || take.status == TakeStatus::Interrupted)) {
      // A take cut short (killed, or its device lost) whose study kept this frame before the
      // recorder wrote its depth: no depth, so no body was seen, and the index keeps meaning
      // the same moment.
      Frame f(mine);
      f.a = Pose(mine.a.joint_count());
      f.b = Pose(mine.b.joint_count());
      frames.push_back(std::move(f));
      ++result.untracked;
      continue;
    }
    if (j >= tracked.size() || std::abs(since_first(j) - mine.time_s) > half_frame_s) {
      throw RefusedInput(what + ": its depth " + file.string() + " has no frame at frame " +
                         std::to_string(mine.index) + " (" + std::to_string(mine.time_s) +
                         " s); the file does not belong to this take");
    }
    Frame f = tracked[j].frame;
    f.index = mine.index;
    f.time_s = mine.time_s;
    f.host_time_us = mine.host_time_us;
    frames.push_back(std::move(f));
    ++j;
  }
  // Who is A: as in the recorded frames (the live pair assignment may have had the plan's side).
  double kept = 0.0;
  double swapped = 0.0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    kept +=
        centre_distance(frames[i].a, recorded[i].a) + centre_distance(frames[i].b, recorded[i].b);
    swapped +=
        centre_distance(frames[i].a, recorded[i].b) + centre_distance(frames[i].b, recorded[i].a);
  }
  if (swapped < kept) {
    for (Frame& f : frames) std::swap(f.a, f.b);
  }

  Study study = Study::open(study_path);
  FrameVersion about;
  about.tracker = "pairlab";
  about.tracker_detail = result.tracker_detail;
  result.version = study.add_frame_version(take_id, about, frames);
  result.frames = static_cast<int>(frames.size());
  if (options.use) {
    study.use_frame_version(take_id, result.version);
    result.in_use = true;
  }
  result.reads_version = result.in_use ? result.version : study.take(take_id).frames_in_use;
  return result;
}

std::vector<std::string> mark_gone_recordings(const std::filesystem::path& study_path) {
  Study study = Study::open(study_path);
  std::vector<std::string> lines;
  for (const Id gone : study.mark_stale_recordings_interrupted())
    lines.push_back("take " + study.take(gone).key +
                    ": interrupted (the program recording it is gone)");
  return lines;
}

std::vector<std::string> retrack_report(const RetrackResult& r) {
  std::vector<std::string> lines;
  if (r.depth_finished) {
    lines.push_back(
        "its depth was never closed (the recording was stopped before it could end the file): "
        "finished with its " +
        std::to_string(r.depth_frames) + " frames");
  }
  if (r.untracked > 0) {
    lines.push_back("its last " + std::to_string(r.untracked) +
                    " frames have no depth (the recording stopped before it was written): no "
                    "body in the new version");
  }
  lines.push_back("take " + r.take_key + ": version " + std::to_string(r.version) +
                  " of its frames, " + std::to_string(r.frames) + " frames by " + r.tracker_detail +
                  "; " +
                  (r.in_use ? std::string("in use now")
                            : "the take still reads version " + std::to_string(r.reads_version)));
  return lines;
}

}  // namespace pairlab::capture
