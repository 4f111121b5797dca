// Helpers for the tests that drive the virtual Kinect through the real OpenNI2 runtime. Each
// test uses its own device path so fault state the driver keeps per URI never leaks between them.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <string>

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

}  // namespace pairlab::capture::testing
