// Helpers for the tests that drive the virtual Kinect through the real OpenNI2 runtime. Each
// test uses its own device path so fault state the driver keeps per URI never leaks between them.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "capture/sensor.h"

namespace pairlab::capture::testing {

inline std::string virtual_uri(const std::string& name, const std::string& query) {
  return "pairlab-virtual://kinect/" + name + "?" + query;
}

// The next depth frame; fails the test after 20 s without one (generous: the machine is shared).
inline SensorFrame next_depth(Sensor& sensor) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < until) {
    auto frame = sensor.read(std::chrono::milliseconds(200));
    if (frame && frame->kind == StreamKind::Depth) return *frame;
  }
  ADD_FAILURE() << "no depth frame from " << sensor.info().uri << " within 20 s";
  return {};
}

inline int pixel(const SensorFrame& frame, int u, int v) {
  return frame.depth[static_cast<std::size_t>(v) * frame.width + u];
}

// Records exactly `count` frames to `path`: in lockstep the driver waits for each
// acknowledgement, and the last frame stays unacknowledged until the recorder has been closed.
inline std::vector<SensorFrame> record(const std::string& uri, const std::filesystem::path& path,
                                       int count, std::optional<StreamMode> mode = {}) {
  Sensor live;
  live.open(uri);
  if (mode) live.set_mode(StreamKind::Depth, *mode);
  live.start_recording(path.string());
  EXPECT_TRUE(live.recording());
  StreamRequest request;
  request.auto_acknowledge = false;
  live.start(request);
  std::vector<SensorFrame> frames;
  for (int i = 0; i < count; ++i) {
    frames.push_back(next_depth(live));
    if (i + 1 < count) live.acknowledge(frames.back());
  }
  live.stop_recording();
  return frames;
}

// Plays the whole file; waits on the sensor's end-of-file state, not on any one read, so a
// loaded machine only makes it slower.
inline std::vector<SensorFrame> play_all(Sensor& player) {
  std::vector<SensorFrame> played;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!player.at_end() && std::chrono::steady_clock::now() < until) {
    auto frame = player.read(std::chrono::milliseconds(500));
    if (frame) played.push_back(std::move(*frame));
  }
  return played;
}

}  // namespace pairlab::capture::testing
