// What a take's numbers can plausibly be: the one rule every importer (PairLab CSV, NTU RGB+D,
// ELAN) applies before it stores anything and `pairlab check` applies to what is stored. A
// number can be well formed (dataset/number_text.h) and still impossible: a frame rate of
// 1e-300, a time of 1e308 s, a joint 3.4e38 m from the sensor, a contact 15 minutes into a
// 3.8 s take. Stored, such a value is "real data" to every later step (training, export: ELAN
// got TIME_VALUE="-9223372036854775808"), so it is refused at the door and found by check.
//
// The bounds, and why (docs/decisions/2026-12-24-plausible-values.md):
//   frame rate   1 to 500 frames per second. Depth sensors stream 5 (Azure Kinect's slowest
//                mode) to 90 (RealSense, Orbbec); optical motion capture exported as skeletons
//                runs at 100 to 360. Below 1 a take is a series of stills.
//   frame time   0 to 86400 s (one day) after the take's first frame, never going back. A take
//                is one performance, seconds long; recording until Stop can run for hours,
//                no session runs for a day.
//   coordinate   -20 to 20 m on each axis. Kinect v2 sees to 8 m (4.5 m specified) inside a
//                70 x 60 degree view, so no joint it tracks is 10 m away; 20 m leaves room
//                for other sensors and for coordinates from a room's corner. A damaged float
//                (1.85e38 for 0.54) and millimetres read as metres (540 for 0.54 m) are far
//                outside.
//   annotation   a time (ELAN) lies within the take: 0 to the end of its last frame.
// Each function returns "" when the value is plausible, else why not as a phrase to follow the
// place ("frames.csv line 7, column time_s: ...").
#pragma once

#include <optional>
#include <string>

#include "dataset/layout.h"
#include "dataset/pose.h"

namespace pairlab {

inline constexpr double kMinPlausibleFps = 1.0;
inline constexpr double kMaxPlausibleFps = 500.0;
inline constexpr double kMaxPlausibleFrameTimeS = 86400.0;
inline constexpr double kMaxPlausibleCoordinateM = 20.0;

std::string frame_rate_problem(double fps);
std::string frame_time_problem(double time_s);
// The time of a frame after one at `previous_s`.
std::string time_order_problem(double time_s, double previous_s);
std::string coordinate_problem(float metres);
// The first tracked or inferred joint of `pose` with an implausible coordinate, named by
// `layout`'s joint names: "HandLeft_y 1.85e+38 m is not within 20 m of the sensor".
std::string pose_problem(const Pose& pose, const Layout& layout);
// One stored frame: its time (after the frame before, when there is one) and both persons.
std::string frame_problem(double time_s, std::optional<double> previous_s, const Pose& a,
                          const Pose& b, const Layout& layout);
// An annotation's time in milliseconds, in a take that ends at `take_end_ms`.
std::string annotation_time_problem(long long ms, long long take_end_ms);

// A number as messages show it: the shortest text that reads back the same ("1e+308", "0.54").
std::string number_shown(double value);
std::string number_shown(float value);

}  // namespace pairlab
