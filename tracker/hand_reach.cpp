#include "tracker/hand_reach.h"

#include <algorithm>

#include "tracker/arms.h"
#include "tracker/kinematics.h"

namespace pairlab::tracker {
namespace {

// Frames of the trunk in view before its length is fixed (half a second).
constexpr std::size_t kSamples = 15;
// A hand nearer its elbow than this share of its length shows no forearm direction of its own
// (its votes collapsed onto the elbow or onto the forearm's side): it goes out along the last
// forearm seen. Depth-only session, seeds 41/42/43, suggestions within 2 frames: 68.8/56.2/56.2 %
// at 0.3, 87.5/68.8/62.5 % at 0.6, 75.0/62.5/62.5 % at 0.8.
constexpr float kOwnDirection = 0.6f;
// A hand moved by more than this share of its length was not where the depth showed it: it
// keeps its state (it hangs on a Tracked elbow at the person's own length) at half its
// confidence. Reported Inferred instead, the suggestion weighed it less than the short hands
// around it: seeds 41/42/43 within 2 frames 87.5/68.8/62.5 % against 87.5/75.0/62.5 %.
constexpr float kMovedFar = 0.25f;

}  // namespace

// Why the stature's ratio and not the forearm measured in the take's first frames: the arm the
// partner's fist is met with is often the far one, behind the trunk until it reaches out, and
// the near arm hanging at rest was voted short as well (seed 41: 24 cm from elbow to hand
// against 33); the trunk is in view from the first frame.
void HandReach::put_out(TrackedBody& body) {
  Pose& pose = body.pose;
  if (trunk_ <= 0) {
    if (pose.state[sim::kSpineBase] == JointState::Tracked &&
        pose.state[sim::kSpineShoulder] == JointState::Tracked)
      trunk_samples_.push_back(
          (pose.position.col(sim::kSpineShoulder) - pose.position.col(sim::kSpineBase)).norm());
    if (trunk_samples_.size() < kSamples) return;
    std::nth_element(trunk_samples_.begin(), trunk_samples_.begin() + kSamples / 2,
                     trunk_samples_.end());
    trunk_ = trunk_samples_[kSamples / 2];
  }
  for (std::size_t a = 0; a < kArms.size(); ++a)
    if (arm_in_view(pose, kArms[a])) put_out_arm(body, a, true);
}

void HandReach::put_out_under_hidden_shoulders(TrackedBody& body) {
  if (trunk_ <= 0) return;
  for (std::size_t a = 0; a < kArms.size(); ++a) {
    const Arm& arm = kArms[a];
    if (body.pose.state[static_cast<std::size_t>(arm.shoulder)] != JointState::Tracked &&
        body.pose.state[static_cast<std::size_t>(arm.elbow)] == JointState::Tracked)
      put_out_arm(body, a, false);
  }
}

void HandReach::put_out_arm(TrackedBody& body, std::size_t a, bool in_view) {
  Pose& pose = body.pose;
  const std::vector<float>& share = bone_share_of_trunk();
  const Arm& arm = kArms[a];
  const int wrist = arm.end[0];
  const int hand = arm.end[1];
  const auto hu = static_cast<std::size_t>(hand);
  if (!pose.known(hand)) return;
  const float to_wrist = trunk_ * share[static_cast<std::size_t>(wrist)];
  const float forearm = to_wrist + trunk_ * share[hu];
  const Eigen::Vector3f elbow = pose.position.col(arm.elbow);
  const Eigen::Vector3f to_hand = pose.position.col(hand) - elbow;
  const float length = to_hand.norm();
  const bool own_direction = length >= kOwnDirection * forearm;
  if (own_direction) direction_[a] = to_hand / length;
  // Under a hidden shoulder only the hand's own direction: the last one seen may be from
  // before the arm went behind the trunk.
  if (length >= forearm || (!in_view && !own_direction)) return;
  if (direction_[a].isZero()) {
    // Nowhere to put it: not confidently short.
    pose.state[hu] = JointState::Inferred;
    body.confidence[hu] *= 0.5f;
    return;
  }
  const Eigen::Vector3f along = in_view ? direction_[a] : Eigen::Vector3f(to_hand / length);
  const Eigen::Vector3f shift = elbow + along * forearm - pose.position.col(hand);
  for (int j : {hand, arm.end[2], arm.end[3]})
    if (pose.known(j)) pose.position.col(j) += shift;
  if (pose.known(wrist) && (pose.position.col(wrist) - elbow).norm() < to_wrist)
    pose.position.col(wrist) = elbow + along * to_wrist;
  if (shift.norm() > kMovedFar * forearm) body.confidence[hu] *= 0.5f;
}

}  // namespace pairlab::tracker
