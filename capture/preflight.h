// Pre-flight before a take: is everything in place to record? The checks, in order:
//   sensor     the device is open
//   streaming  a frame arrived within max_frame_age_s
//   tracker    the body tracker produces frames
//   bodies     exactly two bodies in view
//   range      A and B both 0.5 to 4.5 m from the sensor (depth z of their centre)
//   sides      A stands on the plan's side of B (a_side: +1 = the sensor's left, +x)
// Pure decisions on a snapshot, so the studio, the terminal session and the tests agree.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace pairlab::capture {

struct PreflightOptions {
  double min_distance_m = 0.5;  // Kinect v2 body detection range
  double max_distance_m = 4.5;
  double max_frame_age_s = 0.5;
  int a_side = +1;
};

struct PreflightInput {
  bool sensor_open = false;
  std::string sensor_error;         // why it is not open, when known
  double since_last_frame_s = 1e9;  // host time since the last frame
  bool tracker_running = false;
  int bodies_in_view = 0;
  std::optional<Eigen::Vector3f> a;  // centres of A and B (metres, camera space)
  std::optional<Eigen::Vector3f> b;
};

struct PreflightCheck {
  std::string name;  // sensor streaming tracker bodies range sides
  bool ok = false;
  std::string detail;  // what the operator should know or do
};

struct PreflightReport {
  std::vector<PreflightCheck> checks;
  bool ok() const;
  // The first failing check's detail, or "ready".
  std::string summary() const;
};

PreflightReport run_preflight(const PreflightInput& input, const PreflightOptions& options = {});

}  // namespace pairlab::capture
