#include "dataset/plausibility.h"

#include <charconv>
#include <cmath>

namespace pairlab {

std::string number_shown(double value) {
  char text[40];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::string number_shown(float value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::string frame_rate_problem(double fps) {
  if (std::isfinite(fps) && fps >= kMinPlausibleFps && fps <= kMaxPlausibleFps) return {};
  return number_shown(fps) + " frames per second is not a sensor's frame rate (PairLab takes " +
         number_shown(kMinPlausibleFps) + " to " + number_shown(kMaxPlausibleFps) + ")";
}

std::string frame_time_problem(double time_s) {
  if (!std::isfinite(time_s)) return "the time is not a finite number";
  if (time_s < 0) {
    return "time " + number_shown(time_s) + " s is before the take's first frame (times count " +
           "seconds from it)";
  }
  if (time_s > kMaxPlausibleFrameTimeS) {
    return "time " + number_shown(time_s) + " s is longer after the take's start than any " +
           "take lasts (at most " + number_shown(kMaxPlausibleFrameTimeS) + " s, one day)";
  }
  return {};
}

std::string time_order_problem(double time_s, double previous_s) {
  if (time_s >= previous_s) return {};
  return "time " + number_shown(time_s) + " s goes back from the frame before's " +
         number_shown(previous_s) + " s (frame times never decrease)";
}

std::string coordinate_problem(float metres) {
  if (std::isfinite(metres) && std::abs(metres) <= kMaxPlausibleCoordinateM) return {};
  return number_shown(metres) + " m is not within " + number_shown(kMaxPlausibleCoordinateM) +
         " m of the sensor (a damaged value, or not metres)";
}

std::string pose_problem(const Pose& pose, const Layout& layout) {
  static const char* const kAxis[] = {"_x", "_y", "_z"};
  for (int j = 0; j < pose.joint_count(); ++j) {
    if (!pose.known(j)) continue;
    for (int c = 0; c < 3; ++c) {
      const std::string why = coordinate_problem(pose.position(c, j));
      if (why.empty()) continue;
      const std::string joint = j < layout.joint_count()
                                    ? layout.joints[static_cast<std::size_t>(j)]
                                    : "joint " + std::to_string(j);
      return joint + kAxis[c] + " " + why;
    }
  }
  return {};
}

std::string frame_problem(double time_s, std::optional<double> previous_s, const Pose& a,
                          const Pose& b, const Layout& layout) {
  if (std::string why = frame_time_problem(time_s); !why.empty()) return why;
  if (previous_s) {
    if (std::string why = time_order_problem(time_s, *previous_s); !why.empty()) return why;
  }
  if (std::string why = pose_problem(a, layout); !why.empty()) return "person A, " + why;
  if (std::string why = pose_problem(b, layout); !why.empty()) return "person B, " + why;
  return {};
}

std::string annotation_time_problem(long long ms, long long take_end_ms) {
  if (ms < 0) return "time " + std::to_string(ms) + " ms is before the take's start (0 ms)";
  if (ms > take_end_ms) {
    return "time " + std::to_string(ms) + " ms is after the take's end (" +
           std::to_string(take_end_ms) + " ms)";
  }
  return {};
}

}  // namespace pairlab
