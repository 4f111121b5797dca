// Left and right from depth. Seen from the side, as the protocol sees its pairs, a person's two
// arms differ in depth by which one is in front, not by whose arm it is: which one is the left
// depends on where the person faces. So the forest learns sides as near and far (its "Right"
// joints and parts are the side nearer the sensor, whatever the person's own side), and the
// tracker turns them back into the person's left and right by the way the person faces: where
// the feet point (the foot joint is ahead of the ankle), else toward the partner (the pair face
// each other in every protocol PairLab runs).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "dataset/pose.h"
#include "tracker/joints.h"

namespace pairlab::tracker {

// True when the person's left shoulder is nearer the sensor than the right: training then swaps
// the person's sides so that "Right" is the near one.
bool left_is_near(const Pose& truth);

// Where the person faces, level (orthogonal to `up`, the floor's normal), not normalised: where
// both feet point ahead of their ankles, else toward `partner` (the other person's centre, when
// there is one); zero when neither says.
Eigen::Vector3f facing_of(const std::vector<JointGuess>& joints, const Eigen::Vector3f& centre,
                          const std::optional<Eigen::Vector3f>& partner, const Eigen::Vector3f& up);

// `joints` (kinect_v2, near = Right) to the person's own sides: swapped when the person faces
// (facing_of) so that the near side is its left.
void to_own_sides(std::vector<JointGuess>& joints, const Eigen::Vector3f& centre,
                  const Eigen::Vector3f& facing, const Eigen::Vector3f& up);

// Every left joint's entry exchanged with its right one.
template <typename T>
void swap_sides(std::vector<T>& per_joint);

}  // namespace pairlab::tracker
