// Posing a body: a handful of posture parameters (where the person stands, sway, lean, twist,
// where each hand should be) become the 25 kinect_v2 joint positions. Every bone is placed by
// a rigid motion or by an exact two-bone arm IK, so bone lengths never change.
#pragma once

#include <Eigen/Core>
#include <array>

#include "sim/body.h"

namespace pairlab::sim {

using JointPositions = std::array<Eigen::Vector3d, kJoints>;  // world (camera space), metres

struct Posture {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();    // floor point between the ankles
  Eigen::Vector3d forward = Eigen::Vector3d::UnitX();  // unit, horizontal: where the body faces
  double sway_pitch = 0.0;  // rad, whole body about the ankles; + tips toward `forward`
  double sway_roll = 0.0;   // rad, whole body about the ankles; + tips toward the person's left
  double lean = 0.0;        // rad, upper body about SpineBase; + toward `forward`
  double twist = 0.0;  // rad, upper body about the vertical; + brings the right shoulder forward
  // Where each Kinect hand joint should be (index Side): the IK reaches for it, and stops at
  // 99.9 % of full extension if it is out of reach.
  std::array<Eigen::Vector3d, 2> hand = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<double, 2> swivel = {
      0.0, 0.0};  // rad, elbow about the shoulder-hand line; + raises it outward
};

// The person's left in world coordinates for a facing direction (+y is up).
Eigen::Vector3d left_of(const Eigen::Vector3d& forward);

JointPositions pose_joints(const Body& body, const Posture& posture);

// Shoulder joint for a posture (the arms do not move it).
Eigen::Vector3d shoulder_position(const Body& body, const Posture& posture, Side side);
// Where the hand joint rests with the arm hanging relaxed at the side, elbow slightly bent.
Eigen::Vector3d hanging_hand(const Body& body, const Posture& posture, Side side);

}  // namespace pairlab::sim
