#include "tracker/sides.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <utility>

#include "dataset/layout.h"
#include "sim/body.h"

namespace pairlab::tracker {

bool left_is_near(const Pose& truth) {
  const float left =
      truth.position.col(sim::kShoulderLeft).norm() + truth.position.col(sim::kHipLeft).norm();
  const float right =
      truth.position.col(sim::kShoulderRight).norm() + truth.position.col(sim::kHipRight).norm();
  return left < right;
}

template <typename T>
void swap_sides(std::vector<T>& per_joint) {
  const Layout& layout = kinect_v2_layout();
  for (std::size_t j = 0; j < per_joint.size() && j < layout.mirror.size(); ++j) {
    const auto m = static_cast<std::size_t>(layout.mirror[j]);
    if (m > j) std::swap(per_joint[j], per_joint[m]);
  }
}

template void swap_sides(std::vector<JointGuess>&);
template void swap_sides(std::vector<Eigen::Vector3f>&);

Eigen::Vector3f facing_of(const std::vector<JointGuess>& joints, const Eigen::Vector3f& centre,
                          const std::optional<Eigen::Vector3f>& partner,
                          const Eigen::Vector3f& up) {
  auto level = [&](Eigen::Vector3f v) { return Eigen::Vector3f(v - up * up.dot(v)); };
  Eigen::Vector3f facing = Eigen::Vector3f::Zero();
  const float feet_seen =
      std::min({joints[sim::kFootLeft].support, joints[sim::kFootRight].support,
                joints[sim::kAnkleLeft].support, joints[sim::kAnkleRight].support});
  if (feet_seen >= 1.0f) {
    facing = level(joints[sim::kFootLeft].position - joints[sim::kAnkleLeft].position +
                   joints[sim::kFootRight].position - joints[sim::kAnkleRight].position);
  }
  if (facing.norm() < 0.05f && partner) facing = level(*partner - centre);
  if (facing.norm() < 1e-3f) return Eigen::Vector3f::Zero();
  return facing;
}

void to_own_sides(std::vector<JointGuess>& joints, const Eigen::Vector3f& centre,
                  const Eigen::Vector3f& facing, const Eigen::Vector3f& up) {
  if (facing.norm() < 1e-3f) return;
  // The person's left is up x facing; it is the far side when it points away from the sensor.
  const Eigen::Vector3f left = up.cross(facing);
  if (left.dot(centre) < 0) swap_sides(joints);
}

}  // namespace pairlab::tracker
