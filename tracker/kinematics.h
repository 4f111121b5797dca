// The kinematic clean-up of one tracked person: joint states from the votes' support, a light
// temporal filter, and bone lengths learnt over the person's first frames and then kept, so a
// joint the depth hardly shows is placed at its bone's length from its parent.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "tracker/depth_tracker.h"
#include "tracker/joints.h"

namespace pairlab::tracker {

class Skeleton {
 public:
  TrackedBody update(const std::vector<JointGuess>& guesses);

 private:
  std::vector<Eigen::Vector3f> last_;
  std::vector<bool> had_;
  std::vector<std::vector<float>> lengths_;  // per bone (by child joint), samples so far
  std::vector<float> bone_;                  // per bone, the median once enough frames were seen
};

// Every bone's length (by its child joint) as a share of the trunk (SpineBase to SpineShoulder),
// from the simulator's anthropometric body (Winter's segment ratios, sim/body.h): adults differ
// by a few per cent.
const std::vector<float>& bone_share_of_trunk();

// The trunk (SpineBase to SpineShoulder) the bones' shares scale, when the depth shows both ends.
std::optional<float> trunk_length(const Pose& pose);

// What a session is given: the arm joints the depth does not show (Inferred) as NotTracked (why:
// kinematics.cpp). The tracker itself keeps them for the next frame, where its last skeleton
// says whose pixels are whose where the two persons touch.
void report_unseen_arm_joints_not_tracked(TrackedBody& body);

}  // namespace pairlab::tracker
