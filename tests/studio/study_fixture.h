// A small real study file for the studio tests, built through the Study API with frames
// computed here: two pairings (P01–P02, P03–P04), the 15 conditions once each (30 plan cells),
// and five takes of a simple fist bump in four cells:
//   P01–P02 RR-high   accepted  1 take  (simulator contact annotation at frame 20)
//   P01–P02 RR-middle recorded  2 takes (a retake)
//   P01–P02 RL-low    rejected  1 take
//   P03–P04 BB-middle recorded  1 take  (source import)
// Every other cell is pending.
#pragma once

#include <QString>
#include <QTemporaryDir>
#include <filesystem>
#include <vector>

#include "dataset/study.h"

namespace pairlab::studio::testing {

inline constexpr int kFramesPerTake = 40;
inline constexpr int kContactFrame = 20;

// One frame of the fixture's motion: A at x=+0.45, B at x=-0.45, 3 m from the sensor; A's
// right hand travels to the midpoint by the contact frame. A's left hand tip is NotTracked and
// B's left elbow Inferred in every frame (the far arm, occluded).
Frame fixture_frame(int index);

struct FixtureStudy {
  QTemporaryDir dir;
  std::filesystem::path path;
  Id first_take = 0;   // P01–P02 RR-high
  Id import_take = 0;  // P03–P04 BB-middle
  Id p01 = 0;
  Id p03 = 0;
};

// Builds the file in a fresh temporary folder and closes it.
void build_fixture(FixtureStudy& fixture);

}  // namespace pairlab::studio::testing
