#include "tracker/trunk_depth.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "sim/body.h"

namespace pairlab::tracker {
namespace {

// The sagittal plane is found along the rays only where they cross it at more than 30 degrees.
constexpr float kAcrossTheRay = 0.5f;
// Clothes only bring a surface nearer, and by less than this (docs/tracker.md, step 4's limits).
constexpr float kMostClothes = 0.10f;
// Frames kept for the median: the last ten seconds.
constexpr std::size_t kMoves = 300;
// Below joints.cpp's support of a Tracked joint: Inferred.
constexpr float kLessThanTracked = 2.9f;

constexpr std::array kSpine = {sim::kSpineBase, sim::kSpineMid, sim::kSpineShoulder};
constexpr std::array kTrunk = {sim::kSpineBase,    sim::kSpineMid,      sim::kSpineShoulder,
                               sim::kShoulderLeft, sim::kShoulderRight, sim::kHipLeft,
                               sim::kHipRight};

// The far shoulder lies behind the neck's sagittal plane by at least this share of what the
// near one lies in front of it (a trunk turned toward the partner brings them nearer the plane).
constexpr float kFarBehind = 0.5f;

float median(std::vector<float> values) {
  const auto mid = values.begin() + static_cast<long>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

void TrunkDepth::place(std::vector<JointGuess>& joints, const Eigen::Vector3f& facing,
                       const Eigen::Vector3f& up) {
  if (joints.size() < sim::kJoints) return;
  const Eigen::Vector3f across = up.cross(facing);  // the person's left
  const JointGuess& neck = joints[sim::kNeck];
  if (across.norm() > 1e-3f && state_of(neck) == JointState::Tracked) {
    const Eigen::Vector3f left = across.normalized();
    std::vector<float> moves;
    for (const int j : kSpine) {
      const JointGuess& joint = joints[static_cast<std::size_t>(j)];
      if (state_of(joint) == JointState::NotTracked || joint.position.norm() < 0.1f) continue;
      const Eigen::Vector3f ray = joint.position.normalized();
      const float crossing = ray.dot(left);
      if (std::abs(crossing) < kAcrossTheRay) continue;
      moves.push_back((neck.position - joint.position).dot(left) / crossing);
    }
    if (!moves.empty()) {
      if (moves_.size() == kMoves) moves_.erase(moves_.begin());
      moves_.push_back(median(std::move(moves)));
    }
  }
  if (moves_.empty()) return;
  const float move = median(moves_);
  if (move <= 0.0f || move > kMostClothes) return;
  for (const int j : kTrunk) {
    Eigen::Vector3f& p = joints[static_cast<std::size_t>(j)].position;
    if (p.norm() >= 0.1f) p += p.normalized() * move;
  }
}

void report_far_shoulder_in_front_unseen(std::vector<JointGuess>& joints,
                                         const Eigen::Vector3f& facing, const Eigen::Vector3f& up) {
  if (joints.size() < sim::kJoints) return;
  const JointGuess& neck = joints[sim::kNeck];
  const Eigen::Vector3f across = up.cross(facing);
  if (across.norm() < 1e-3f || state_of(neck) != JointState::Tracked || neck.position.norm() < 0.1f)
    return;
  Eigen::Vector3f away = across.normalized();  // the person's side away from the sensor
  const float crossing = away.dot(neck.position.normalized());
  if (std::abs(crossing) < kAcrossTheRay) return;
  if (crossing < 0) away = -away;
  JointGuess* near = &joints[sim::kShoulderLeft];
  JointGuess* far = &joints[sim::kShoulderRight];
  auto behind = [&](const JointGuess* j) { return (j->position - neck.position).dot(away); };
  if (behind(near) > behind(far)) std::swap(near, far);
  if (state_of(*near) != JointState::Tracked || state_of(*far) != JointState::Tracked) return;
  if (behind(far) >= kFarBehind * -behind(near)) return;
  // Its votes came from the trunk or the near shoulder: not seen, whatever their support.
  far->seen = 0;
  far->support = std::min(far->support, kLessThanTracked);
}

}  // namespace pairlab::tracker
