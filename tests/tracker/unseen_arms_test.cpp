// What a session is given of an arm the depth does not show: NotTracked rather than a guess,
// and the near fist, which the forest's votes give to the far hand, given back to its own arm.
#include <gtest/gtest.h>

#include "sim/body.h"
#include "tests/tracker/tracker_support.h"
#include "tracker/kinematics.h"

namespace pairlab::tracker {
namespace {

// A person of 1.70 m seen from its right: trunk, legs and right arm Tracked, the left (far)
// arm behind the trunk, its shoulder and elbow only Inferred. The right arm reaches forward
// (+x); `reached` is where its fist is.
TrackedBody seen_from_the_right(const Eigen::Vector3f& reached) {
  TrackedBody body = testing::standing_person();
  const Eigen::Vector3f elbow = body.pose.position.col(sim::kElbowRight);
  const Eigen::Vector3f forearm = (reached - elbow).normalized();
  body.pose.position.col(sim::kWristRight) = elbow + 0.8f * (reached - elbow);
  body.pose.position.col(sim::kHandRight) = reached;
  body.pose.position.col(sim::kHandTipRight) = reached + 0.08f * forearm;
  for (int j : {sim::kShoulderLeft, sim::kElbowLeft}) {
    body.pose.state[static_cast<std::size_t>(j)] = JointState::Inferred;
    body.confidence[static_cast<std::size_t>(j)] = 0.3f;
  }
  return body;
}

// Where the right fist is with the forearm held straight forward.
Eigen::Vector3f forward_reach() {
  const sim::Body person = sim::make_body(1.70, Handedness::Right, 0);
  const Eigen::Vector3f elbow = person.rest[sim::kElbowRight].cast<float>();
  const float forearm = (person.rest[sim::kHandRight] - person.rest[sim::kElbowRight]).norm();
  return elbow + Eigen::Vector3f(forearm, 0.0f, 0.0f);
}

TEST(UnseenArms, AnArmBehindTheTrunkIsNotTrackedWhileALegKeepsItsInferredPlace) {
  TrackedBody body = seen_from_the_right(forward_reach());
  for (int j : {sim::kWristLeft, sim::kHandLeft, sim::kHandTipLeft, sim::kKneeLeft})
    body.pose.state[static_cast<std::size_t>(j)] = JointState::Inferred;
  body.pose.state[sim::kHandRight] = JointState::Inferred;  // the near fist hidden by the partner's
  report_unseen_arm_joints_not_tracked(body);
  for (int j :
       {sim::kShoulderLeft, sim::kElbowLeft, sim::kWristLeft, sim::kHandLeft, sim::kHandTipLeft}) {
    EXPECT_EQ(body.pose.state[static_cast<std::size_t>(j)], JointState::NotTracked) << j;
    EXPECT_EQ(body.confidence[static_cast<std::size_t>(j)], 0.0f) << j;
  }
  EXPECT_EQ(body.pose.state[sim::kThumbLeft], JointState::Tracked) << "what the depth shows stays";
  EXPECT_EQ(body.pose.state[sim::kKneeLeft], JointState::Inferred);
  EXPECT_EQ(body.pose.state[sim::kHandRight], JointState::Inferred)
      << "the end of an arm in view, hidden, keeps its Inferred place";
}

TEST(UnseenArms, TheNearFistVotedAsTheFarHandIsGivenBackToTheNearArm) {
  const Eigen::Vector3f fist = forward_reach();
  TrackedBody body = seen_from_the_right(fist);
  // The forest's far-hand votes from the near fist: the left hand Tracked there, the right hand
  // only Inferred and low, at its wrist.
  body.pose.position.col(sim::kHandLeft) = fist + Eigen::Vector3f(0.0f, 0.01f, 0.02f);
  body.pose.position.col(sim::kHandRight) = body.pose.position.col(sim::kWristRight);
  body.pose.state[sim::kHandRight] = JointState::Inferred;
  report_unseen_arm_joints_not_tracked(body);
  EXPECT_EQ(body.pose.state[sim::kHandRight], JointState::Tracked);
  EXPECT_LT((body.pose.position.col(sim::kHandRight) - fist).norm(), 0.03f);
  EXPECT_EQ(body.pose.state[sim::kHandLeft], JointState::NotTracked);

  // Both Tracked: the near arm's hand is the one at its forearm's length from the elbow.
  body = seen_from_the_right(fist);
  body.pose.position.col(sim::kHandLeft) = fist;
  body.pose.position.col(sim::kHandRight) = body.pose.position.col(sim::kWristRight);
  report_unseen_arm_joints_not_tracked(body);
  EXPECT_LT((body.pose.position.col(sim::kHandRight) - fist).norm(), 0.01f);
  EXPECT_EQ(body.pose.state[sim::kHandLeft], JointState::NotTracked);
}

TEST(UnseenArms, AFarHandAwayFromTheNearArmStaysTracked) {
  TrackedBody body = seen_from_the_right(forward_reach());
  const Eigen::Vector3f own = body.pose.position.col(sim::kHandLeft);  // hanging at its side
  report_unseen_arm_joints_not_tracked(body);
  EXPECT_EQ(body.pose.state[sim::kHandLeft], JointState::Tracked);
  EXPECT_EQ(body.pose.position.col(sim::kHandLeft), own);
  EXPECT_EQ(body.pose.state[sim::kHandRight], JointState::Tracked);
}

}  // namespace
}  // namespace pairlab::tracker
