#include "capture/virtual_tracker.h"

#include <cstdio>

#include "capture/nite2_tracker.h"

namespace pairlab::capture {

VirtualTracker::VirtualTracker(const std::string& uri, StreamRequest request) : uri_(uri) {
  try {
    sensor_.open(uri);
    if (!sensor_.is_virtual() || sensor_.is_playback()) {
      throw TrackerError("the virtual body tracker needs the virtual Kinect; " + uri +
                         " is not it (use NiTE2 for other devices)");
    }
    request.color = false;
    sensor_.start(request);
  } catch (const SensorError& e) {
    throw TrackerError(std::string("virtual tracker on ") + uri + ": " + e.what());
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
        out.depth = std::make_shared<const DepthImage>(
            DepthImage{frame->width, frame->height, std::move(frame->depth)});
      }
      if (auto truth = sensor_.virtual_bodies(*frame)) {
        for (auto& body : truth->bodies) {
          if (!body.tracked) continue;
          out.bodies.push_back({static_cast<int>(body.body_id), std::move(body.pose)});
        }
      }
      return out;
    }
  } catch (const SensorError& e) {
    throw TrackerError(std::string("virtual tracker on ") + uri_ + ": " + e.what());
  }
}

std::string virtual_kinect_uri(const Participant& a, const Participant& b,
                               const Condition& condition, int repetition, unsigned seed,
                               const std::string& extra) {
  char heights[64];
  std::snprintf(heights, sizeof heights, "a_height=%.3f&b_height=%.3f", a.height_m, b.height_m);
  std::string uri =
      "pairlab-virtual://kinect/0?seed=" + std::to_string(seed) + "&" + heights +
      "&a_handedness=" + handedness_code(a.handedness) +
      "&b_handedness=" + handedness_code(b.handedness) + "&hands=" + condition.hands.code() +
      "&height=" + height_code(condition.height) + "&repetition=" + std::to_string(repetition);
  if (!extra.empty()) uri += "&" + extra;
  return uri;
}

std::unique_ptr<BodyTracker> open_tracker(const std::string& uri) {
  if (uri.rfind("pairlab-virtual://", 0) == 0) return std::make_unique<VirtualTracker>(uri);
  return std::make_unique<Nite2Tracker>();
}

}  // namespace pairlab::capture
