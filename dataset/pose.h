// One person's skeleton in one frame, and the pose math the rest of PairLab builds on:
// absolute joint positions <-> the relative representation (root + bone vectors along the
// kinematic tree), bone lengths and left/right mirroring. Joints that are not tracked are
// first-class: every function says what it does with them.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dataset/layout.h"

namespace pairlab {

using Positions = Eigen::Matrix<float, 3, Eigen::Dynamic>;  // metres, camera space, [3 x joints]

struct Pose {
  Positions position;             // [3 x joints]; a NotTracked joint's column is meaningless
  std::vector<JointState> state;  // one per joint

  Pose() = default;
  explicit Pose(int joints)
      : position(Positions::Zero(3, joints)), state(joints, JointState::NotTracked) {}
  int joint_count() const { return static_cast<int>(state.size()); }
  bool known(int joint) const { return state[joint] != JointState::NotTracked; }
  // True when no joint is tracked or inferred: the person is absent from this frame.
  bool absent() const;
  bool operator==(const Pose& other) const;
};

// The relative representation of one pose: column `root` holds the root's position, every
// other column j holds position[j] - position[parent[j]] (the bone vector). A bone is known
// only when both of its ends are known; `known` says so per column.
struct RelativePose {
  Positions vector;  // [3 x joints]
  std::vector<bool> known;
};

RelativePose to_relative(const Layout& layout, const Pose& pose);
// Sums bone vectors along the tree from the root. A joint whose chain to the root has an
// unknown bone comes out NotTracked; the others come out Tracked.
Pose to_absolute(const Layout& layout, const RelativePose& relative);

// Length of every bone (indexed by child joint; the root's entry is 0), NaN when unknown.
Eigen::VectorXf bone_lengths(const Layout& layout, const Pose& pose);

// Mirror image through the plane x = plane_x, with left and right joints swapped, so a
// right-handed person becomes a left-handed one standing mirrored.
Pose mirrored(const Layout& layout, const Pose& pose, float plane_x = 0.0f);

// One frame of a take: both persons. Times are the device's and the host's clocks.
struct Frame {
  int index = 0;               // 0-based within the take
  double time_s = 0.0;         // seconds since the take's first frame (device clock)
  long long host_time_us = 0;  // host monotonic arrival, microseconds; 0 when unknown (imports)
  Pose a;
  Pose b;
  bool operator==(const Frame& other) const;
};

}  // namespace pairlab
