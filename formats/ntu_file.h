// The text of one NTU RGB+D .skeleton file, read and written record by record. Only what
// PairLab keeps is held: per body its id and the 25 joints' positions and tracking states.
#pragma once

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <vector>

#include "dataset/pose.h"

namespace pairlab::formats {

inline constexpr int kNtuJoints = 25;

struct NtuBody {
  std::uint64_t id = 0;
  Pose pose;  // kinect_v2 layout, metres, Kinect camera space
};

struct NtuFrame {
  std::vector<NtuBody> bodies;
};

// Throws FormatError naming the file and line: a count that is not a count, a number that is
// not a number, a joint count other than 25, a file that ends early or goes on after the
// last frame.
std::vector<NtuFrame> read_ntu_file(const std::filesystem::path& path);

// One frame's records: body count, then per body its line, 25 and the joints. Depth and
// colour pixel coordinates are projected with the Kinect v2's nominal intrinsics;
// orientations and hand states are written as unknown (zero).
void write_ntu_frame(std::ostream& out, const NtuFrame& frame);

}  // namespace pairlab::formats
