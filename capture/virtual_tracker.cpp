#include "capture/virtual_tracker.h"

#include <cstdio>
#include <exception>

#include "capture/openni_threads.h"
#include "capture/take_depth.h"
#include "dataset/errors.h"

namespace pairlab::capture {
namespace {

// The virtual Kinect is software: when it refuses to open, it is the URI (its scenario options,
// or a URI that is not the virtual Kinect's) that is wrong, refused input rather than a device
// that failed (dataset/errors.h). Still a TrackerError for the code that catches those.
class UriRefused : public TrackerError, public Kinded {
 public:
  explicit UriRefused(const std::string& what)
      : TrackerError(what), Kinded(ErrorKind::RefusedInput) {}
};

// The driver's own words for a scenario it refused (capture/driver/virtual_kinect.cpp), the
// only channel across OpenNI2 is its extended error text.
bool scenario_refused(const SensorError& e) {
  return e.detail().find("virtual Kinect scenario: ") != std::string::npos;
}

}  // namespace

VirtualTracker::VirtualTracker(const std::string& uri, StreamRequest request,
                               const std::filesystem::path& oni)
    : uri_(uri) {
  bool folder_made = false;
  bool file_begun = false;
  try {
    sensor_.open(uri);
    if (!sensor_.is_virtual() || sensor_.is_playback()) {
      throw UriRefused("the virtual body tracker needs the virtual Kinect; " + uri +
                       " is not it (use NiTE2 for other devices)");
    }
    if (!oni.empty()) {
      folder_made = begin_depth_recording(sensor_, oni, "depth of " + uri);
      file_begun = true;  // from here on the file is this stream's (never one that was there)
    }
    request.color = false;
    sensor_.start(request);
  } catch (const SensorError& e) {
    sensor_.close();
    if (file_begun) remove_unkept_depth(oni, folder_made);  // a stream that never ran
    const std::string what = std::string("virtual tracker on ") + uri + ": " + e.what();
    if (scenario_refused(e)) throw UriRefused(what);
    throw TrackerError(what);
  }
}

VirtualTracker::~VirtualTracker() {
  sensor_.close();
}

const Layout& VirtualTracker::layout() const {
  return kinect_v2_layout();
}

std::string VirtualTracker::description() const {
  return uri_ + " (virtual Kinect ground truth: " + sensor_.virtual_scenario() + ")";
}

std::optional<BodyFrame> VirtualTracker::next_frame(std::chrono::milliseconds timeout) {
  try {
    auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      auto frame = sensor_.read(std::max(left, std::chrono::milliseconds(0)));
      if (!frame) return std::nullopt;
      if (frame->kind != StreamKind::Depth) continue;
      BodyFrame out;
      out.sequence = frame->index;
      out.device_time_us = static_cast<long long>(frame->device_time_us);
      out.host_time_us = frame->host_time_us();
      if (!frame->depth.empty()) {
        out.depth = sensor_.depth_image(*frame);
      }
      last_truth_ = sensor_.virtual_bodies(*frame);
      if (awaiting_new_take_ && last_truth_) {
        // Bounded, should a driver of another build not count: a second of old frames at most.
        if (last_truth_->performance != performances_ % 256 && ++skipped_ <= kMaxStaleFrames) {
          continue;
        }
        awaiting_new_take_ = false;
      }
      if (last_truth_) {
        for (const auto& body : last_truth_->bodies) {
          if (!body.tracked) continue;
          out.bodies.push_back({static_cast<int>(body.body_id), body.pose});
        }
      }
      return out;
    }
  } catch (const SensorError& e) {
    throw TrackerError(std::string("virtual tracker on ") + uri_ + ": " + e.what());
  }
}

bool VirtualTracker::perform(const std::string& cell_query) {
  try {
    sensor_.virtual_perform(cell_query);
  } catch (const SensorError& e) {
    throw TrackerError(std::string("virtual tracker on ") + uri_ + ": " + e.what());
  }
  ++performances_;
  awaiting_new_take_ = true;
  skipped_ = 0;
  return true;
}

std::string virtual_cell_query(const Participant& a, const Participant& b,
                               const HandCombination& hands, Height height, int repetition) {
  char heights[64];
  std::snprintf(heights, sizeof heights, "a_height=%.3f&b_height=%.3f", a.height_m, b.height_m);
  return "a_code=" + a.code + "&b_code=" + b.code + "&" + heights +
         "&a_handedness=" + handedness_code(a.handedness) +
         "&b_handedness=" + handedness_code(b.handedness) + "&hands=" + hands.code() +
         "&height=" + height_code(height) + "&repetition=" + std::to_string(repetition);
}

std::string virtual_kinect_uri(const Participant& a, const Participant& b,
                               const Condition& condition, int repetition, unsigned seed,
                               const std::string& extra) {
  std::string uri = "pairlab-virtual://kinect/0?seed=" + std::to_string(seed) + "&" +
                    virtual_cell_query(a, b, condition.hands, condition.height, repetition);
  if (!extra.empty()) uri += "&" + extra;
  return uri;
}

TrackerProbe probe_tracker(const std::string& uri, const TrackerRequest& request) {
  TrackerProbe probe;
  std::exception_ptr failure;
  OpenniThreads::run([&] {
    try {
      auto tracker = open_tracker(uri, request);
      probe.layout = tracker->layout().name;
      probe.description = tracker->description();
    } catch (...) {
      failure = std::current_exception();
    }
  })->wait();
  if (failure) std::rethrow_exception(failure);
  return probe;
}

}  // namespace pairlab::capture
