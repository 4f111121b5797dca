#include "dataset/pose.h"

#include <cmath>
#include <limits>

namespace pairlab {

bool Pose::absent() const {
  for (auto s : state) {
    if (s != JointState::NotTracked) return false;
  }
  return true;
}

bool Pose::operator==(const Pose& other) const {
  if (state != other.state) return false;
  for (int j = 0; j < joint_count(); ++j) {
    if (known(j) && position.col(j) != other.position.col(j)) return false;
  }
  return true;
}

bool Frame::operator==(const Frame& other) const {
  return index == other.index && time_s == other.time_s && host_time_us == other.host_time_us &&
         a == other.a && b == other.b;
}

RelativePose to_relative(const Layout& layout, const Pose& pose) {
  const int n = layout.joint_count();
  RelativePose rel{Positions::Zero(3, n), std::vector<bool>(n, false)};
  for (int j = 0; j < n; ++j) {
    const int p = layout.parent[j];
    if (p < 0) {
      rel.known[j] = pose.known(j);
      if (rel.known[j]) rel.vector.col(j) = pose.position.col(j);
    } else if (pose.known(j) && pose.known(p)) {
      rel.known[j] = true;
      rel.vector.col(j) = pose.position.col(j) - pose.position.col(p);
    }
  }
  return rel;
}

Pose to_absolute(const Layout& layout, const RelativePose& rel) {
  Pose pose(layout.joint_count());
  for (int j : layout.order) {
    const int p = layout.parent[j];
    if (!rel.known[j]) continue;
    if (p < 0) {
      pose.position.col(j) = rel.vector.col(j);
    } else if (pose.known(p)) {
      pose.position.col(j) = pose.position.col(p) + rel.vector.col(j);
    } else {
      continue;
    }
    pose.state[j] = JointState::Tracked;
  }
  return pose;
}

Eigen::VectorXf bone_lengths(const Layout& layout, const Pose& pose) {
  const int n = layout.joint_count();
  Eigen::VectorXf length = Eigen::VectorXf::Zero(n);
  for (int j = 0; j < n; ++j) {
    const int p = layout.parent[j];
    if (p < 0) continue;
    length[j] = (pose.known(j) && pose.known(p))
                    ? (pose.position.col(j) - pose.position.col(p)).norm()
                    : std::numeric_limits<float>::quiet_NaN();
  }
  return length;
}

Pose mirrored(const Layout& layout, const Pose& pose, float plane_x) {
  Pose out(layout.joint_count());
  for (int j = 0; j < layout.joint_count(); ++j) {
    const int m = layout.mirror[j];
    out.state[m] = pose.state[j];
    out.position.col(m) = pose.position.col(j);
    out.position(0, m) = 2.0f * plane_x - pose.position(0, j);
  }
  return out;
}

}  // namespace pairlab
