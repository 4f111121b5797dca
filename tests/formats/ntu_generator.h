// Writes NTU RGB+D .skeleton files as the Kinect v2 recorder of the dataset does (every field,
// 7 significant digits), so the importer is tested against text it did not write itself. Two
// people face each other at the sensor's left (+x) and right; a third body can walk in behind.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace pairlab::testing {

struct NtuScene {
  int frames = 40;
  std::uint64_t id_left = 72057594037931101ull;   // the body at +x
  std::uint64_t id_right = 72057594037931102ull;  // the body at -x
  bool right_first = true;             // write the -x body first (tracker order is arbitrary)
  int third_from = -1;                 // a third body from this frame on
  int empty_from = -1, empty_to = -1;  // frames [from, to) with 0 bodies
  int untracked_joint = 11;            // HandRight of the left body is not tracked every 5th frame
};

// A Kinect v2 standing pose (SDK joint order), metres, relative to the spine base.
inline const std::vector<std::array<float, 3>>& ntu_template_pose() {
  static const std::vector<std::array<float, 3>> pose = {
      {0.00f, 0.00f, 0.00f},    {0.00f, 0.30f, 0.00f},   {0.00f, 0.58f, 0.00f},
      {0.00f, 0.70f, 0.00f},    {-0.18f, 0.50f, 0.00f},  {-0.25f, 0.25f, 0.02f},
      {-0.27f, 0.02f, 0.05f},   {-0.28f, -0.06f, 0.06f}, {0.18f, 0.50f, 0.00f},
      {0.25f, 0.25f, 0.02f},    {0.27f, 0.02f, 0.05f},   {0.28f, -0.06f, 0.06f},
      {-0.09f, -0.05f, 0.00f},  {-0.10f, -0.48f, 0.02f}, {-0.10f, -0.88f, 0.00f},
      {-0.10f, -0.92f, -0.08f}, {0.09f, -0.05f, 0.00f},  {0.10f, -0.48f, 0.02f},
      {0.10f, -0.88f, 0.00f},   {0.10f, -0.92f, -0.08f}, {0.00f, 0.51f, 0.00f},
      {-0.29f, -0.13f, 0.07f},  {-0.25f, -0.04f, 0.09f}, {0.29f, -0.13f, 0.07f},
      {0.25f, -0.04f, 0.09f}};
  return pose;
}

// The position the generator writes for joint j of a body centred at (cx, cz) in frame f.
inline std::array<float, 3> ntu_joint(float cx, float cz, int f, int j) {
  const auto& t = ntu_template_pose()[static_cast<std::size_t>(j)];
  const float sway = 0.01f * std::sin(0.3f * static_cast<float>(f) + 0.1f * static_cast<float>(j));
  return {cx + t[0] + sway, 0.1f + t[1] + 0.5f * sway, cz + t[2] - sway};
}

inline void write_ntu_body(std::FILE* out, std::uint64_t id, float cx, float cz, int f,
                           int untracked) {
  std::fprintf(out, "%llu 0 1 1 0 0 0 0.02764709 -0.05745083 2\n25\n",
               static_cast<unsigned long long>(id));
  for (int j = 0; j < 25; ++j) {
    const auto p = ntu_joint(cx, cz, f, j);
    const int state = j == untracked ? 0 : (j == 3 && f % 7 == 2 ? 1 : 2);
    std::fprintf(out, "%.7g %.7g %.7g %.7g %.7g %.7g %.7g %.7g %.7g %.7g %.7g %d\n", p[0], p[1],
                 p[2], 256 + 365.5 * p[0] / p[2], 212 - 365.5 * p[1] / p[2],
                 960 + 1081.4 * p[0] / p[2], 540 - 1081.4 * p[1] / p[2], 0.9657194, -0.0591112,
                 0.2293822, -0.1063904, state);
  }
}

inline void write_ntu_file(const std::filesystem::path& path, const NtuScene& scene) {
  std::FILE* out = std::fopen(path.c_str(), "w");
  std::fprintf(out, "%d\n", scene.frames);
  for (int f = 0; f < scene.frames; ++f) {
    if (f >= scene.empty_from && f < scene.empty_to) {
      std::fprintf(out, "0\n");
      continue;
    }
    const bool third = scene.third_from >= 0 && f >= scene.third_from;
    std::fprintf(out, "%d\n", third ? 3 : 2);
    const int untracked = f % 5 == 0 ? scene.untracked_joint : -1;
    if (scene.right_first) write_ntu_body(out, scene.id_right, -0.45f, 3.1f, f, -1);
    write_ntu_body(out, scene.id_left, 0.45f, 3.0f, f, untracked);
    if (!scene.right_first) write_ntu_body(out, scene.id_right, -0.45f, 3.1f, f, -1);
    if (third) write_ntu_body(out, 72057594037931999ull, 1.9f, 4.2f, f, -1);
  }
  std::fclose(out);
}

}  // namespace pairlab::testing
