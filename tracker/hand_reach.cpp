#include "tracker/hand_reach.h"

#include <algorithm>

#include "tracker/arms.h"

namespace pairlab::tracker {
namespace {

// Frames of the arm in view before its lengths are fixed (half a second; the protocol starts
// at rest, the arms hanging in view).
constexpr std::size_t kSamples = 15;
// A hand nearer its elbow than this share of its length shows no forearm direction of its own
// (its votes collapsed onto the elbow): it goes out along the last forearm seen.
constexpr float kOwnDirection = 0.3f;
// A hand moved by more than this share of its length was not where the depth showed it: it is
// reported Inferred, at half its confidence.
constexpr float kMovedFar = 0.25f;

float median(std::vector<float> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

void HandReach::put_out(TrackedBody& body) {
  Pose& pose = body.pose;
  for (std::size_t a = 0; a < kArms.size(); ++a) {
    const Arm& arm = kArms[a];
    PerArm& per = arms_[a];
    const int wrist = arm.end[0];
    const int hand = arm.end[1];
    const auto hu = static_cast<std::size_t>(hand);
    if (!arm_in_view(pose, arm) || !pose.known(hand)) continue;
    const Eigen::Vector3f elbow = pose.position.col(arm.elbow);
    const Eigen::Vector3f to_hand = pose.position.col(hand) - elbow;
    const float length = to_hand.norm();
    if (per.hand <= 0) {
      if (pose.state[hu] == JointState::Tracked && pose.known(wrist)) {
        per.hand_samples.push_back(length);
        per.wrist_samples.push_back((pose.position.col(wrist) - elbow).norm());
        if (per.hand_samples.size() == kSamples) {
          per.hand = median(per.hand_samples);
          per.wrist = median(per.wrist_samples);
        }
      }
      continue;
    }
    if (length >= kOwnDirection * per.hand) per.direction = to_hand / length;
    if (length >= per.hand) continue;
    if (per.direction.isZero()) {
      // Nowhere to put it: not confidently short.
      pose.state[hu] = JointState::Inferred;
      body.confidence[hu] *= 0.5f;
      continue;
    }
    const Eigen::Vector3f shift = elbow + per.direction * per.hand - pose.position.col(hand);
    for (int j : {hand, arm.end[2], arm.end[3]})
      if (pose.known(j)) pose.position.col(j) += shift;
    if (pose.known(wrist) && (pose.position.col(wrist) - elbow).norm() < per.wrist)
      pose.position.col(wrist) = elbow + per.direction * per.wrist;
    if (shift.norm() > kMovedFar * per.hand) {
      pose.state[hu] = JointState::Inferred;
      body.confidence[hu] *= 0.5f;
    }
  }
}

}  // namespace pairlab::tracker
