// A hand is never nearer its elbow than its forearm is long: the fist half behind the partner's
// shows only its near side, its votes' centre lies back toward the elbow, and it is put out
// along its forearm to the length the person's trunk gives it (tracker/hand_reach.h).
#include "tracker/hand_reach.h"

#include <gtest/gtest.h>

#include "dataset/layout.h"
#include "sim/body.h"
#include "sim/body_model.h"
#include "tests/tracker/tracker_support.h"
#include "tracker/evaluation.h"

namespace pairlab::tracker {
namespace {

using testing::built_tracker;

// A person of 1.70 m, every joint Tracked, the right forearm held straight forward (+x).
TrackedBody reaching_forward() {
  const sim::Body person = sim::make_body(1.70, Handedness::Right, 0);
  TrackedBody body = testing::standing_person();
  const Eigen::Vector3f elbow = body.pose.position.col(sim::kElbowRight);
  const float to_wrist = (person.rest[sim::kWristRight] - person.rest[sim::kElbowRight]).norm();
  const float to_hand =
      to_wrist + (person.rest[sim::kHandRight] - person.rest[sim::kWristRight]).norm();
  body.pose.position.col(sim::kWristRight) = elbow + Eigen::Vector3f(to_wrist, 0, 0);
  body.pose.position.col(sim::kHandRight) = elbow + Eigen::Vector3f(to_hand, 0, 0);
  body.pose.position.col(sim::kHandTipRight) = elbow + Eigen::Vector3f(to_hand + 0.08f, 0, 0);
  return body;
}

// The person's trunk measured over the first half second, as a session starts.
HandReach measured_on(const TrackedBody& body) {
  HandReach reach;
  for (int f = 0; f < 15; ++f) {
    TrackedBody copy = body;
    reach.put_out(copy);
  }
  return reach;
}

TEST(HandReach, AFistStoppedShortOfItsForearmIsPutOutAlongIt) {
  const TrackedBody truth = reaching_forward();
  HandReach reach = measured_on(truth);
  TrackedBody body = truth;
  const Eigen::Vector3f elbow = body.pose.position.col(sim::kElbowRight);
  // Voted 30 % of the way back toward the elbow, a little off the forearm's line.
  body.pose.position.col(sim::kHandRight) =
      elbow + 0.7f * (truth.pose.position.col(sim::kHandRight) - elbow) +
      Eigen::Vector3f(0, 0.01f, 0);
  body.pose.position.col(sim::kHandTipRight) =
      body.pose.position.col(sim::kHandRight) + Eigen::Vector3f(0.08f, 0, 0);
  reach.put_out(body);
  EXPECT_LT(
      (body.pose.position.col(sim::kHandRight) - truth.pose.position.col(sim::kHandRight)).norm(),
      0.03f);
  EXPECT_LT(
      (body.pose.position.col(sim::kHandTipRight) - truth.pose.position.col(sim::kHandTipRight))
          .norm(),
      0.03f)
      << "the tip goes with its hand";
  EXPECT_EQ(body.pose.state[sim::kHandRight], JointState::Tracked)
      << "it hangs on a Tracked elbow at the person's own length";
  EXPECT_FLOAT_EQ(body.confidence[sim::kHandRight], 0.5f)
      << "the depth did not show it there: less confident than a hand seen";
}

TEST(HandReach, AHandAtItsForearmsLengthIsLeftWhereTheDepthShowedIt) {
  const TrackedBody truth = reaching_forward();
  HandReach reach = measured_on(truth);
  TrackedBody body = truth;
  body.pose.position.col(sim::kHandRight) += Eigen::Vector3f(0.03f, 0, 0);  // a wrist bent out
  const Eigen::Vector3f voted = body.pose.position.col(sim::kHandRight);
  reach.put_out(body);
  EXPECT_EQ(body.pose.position.col(sim::kHandRight), voted);
  EXPECT_EQ(body.pose.state[sim::kHandRight], JointState::Tracked);
  EXPECT_EQ(body.pose.position.col(sim::kHandLeft), truth.pose.position.col(sim::kHandLeft))
      << "the hanging arm is as long as it is";
}

TEST(HandReach, AHandCollapsedOntoItsElbowGoesOutAlongTheLastForearmSeen) {
  const TrackedBody truth = reaching_forward();
  HandReach reach = measured_on(truth);
  TrackedBody body = truth;
  const Eigen::Vector3f elbow = body.pose.position.col(sim::kElbowRight);
  body.pose.position.col(sim::kHandRight) = elbow + Eigen::Vector3f(0, -0.03f, 0.02f);
  reach.put_out(body);
  EXPECT_LT(
      (body.pose.position.col(sim::kHandRight) - truth.pose.position.col(sim::kHandRight)).norm(),
      0.03f);
}

TEST(HandReach, AShortHandWithNoForearmSeenYetIsInferredNotConfident) {
  TrackedBody truth = reaching_forward();
  const Eigen::Vector3f elbow = truth.pose.position.col(sim::kElbowRight);
  truth.pose.position.col(sim::kHandRight) = elbow + Eigen::Vector3f(0, 0, 0.02f);
  HandReach reach = measured_on(truth);
  TrackedBody body = truth;
  reach.put_out(body);
  EXPECT_EQ(body.pose.position.col(sim::kHandRight), truth.pose.position.col(sim::kHandRight));
  EXPECT_EQ(body.pose.state[sim::kHandRight], JointState::Inferred);
  EXPECT_LT(body.confidence[sim::kHandRight], 1.0f);
}

TEST(HandReach, AnArmTheDepthDoesNotShowIsLeftAlone) {
  const TrackedBody truth = reaching_forward();
  HandReach reach = measured_on(truth);
  TrackedBody body = truth;
  body.pose.state[sim::kElbowRight] = JointState::NotTracked;
  const Eigen::Vector3f elbow = body.pose.position.col(sim::kElbowRight);
  body.pose.position.col(sim::kHandRight) = elbow + Eigen::Vector3f(0.1f, 0, 0);
  reach.put_out(body);
  EXPECT_EQ(body.pose.position.col(sim::kHandRight), elbow + Eigen::Vector3f(0.1f, 0, 0));
  EXPECT_EQ(body.pose.state[sim::kHandRight], JointState::Tracked);
}

// The far arm reaching out from behind the trunk: its shoulder hidden (Inferred), its elbow and
// fist in view. In the depth-only session of seed 42 such fists stopped 10-15 cm short of the
// partner's at the contact and the contact's minimum came 6 frames late.
TEST(HandReach, AFistShortUnderAnUnseenShoulderIsPutOutAlongItsOwnForearm) {
  const TrackedBody truth = reaching_forward();
  HandReach reach = measured_on(truth);
  TrackedBody body = truth;
  body.pose.state[sim::kShoulderRight] = JointState::Inferred;
  const Eigen::Vector3f elbow = body.pose.position.col(sim::kElbowRight);
  body.pose.position.col(sim::kHandRight) =
      elbow + 0.7f * (truth.pose.position.col(sim::kHandRight) - elbow);
  TrackedBody in_view_only = body;
  reach.put_out(in_view_only);
  EXPECT_EQ(in_view_only.pose.position.col(sim::kHandRight),
            body.pose.position.col(sim::kHandRight))
      << "not before its elbow has been judged (tracker/misplaced_hands.h)";
  reach.put_out_under_hidden_shoulders(body);
  EXPECT_LT(
      (body.pose.position.col(sim::kHandRight) - truth.pose.position.col(sim::kHandRight)).norm(),
      0.01f);
}

TEST(HandReach, AHandCollapsedOntoItsElbowUnderAnUnseenShoulderIsLeftWhereVoted) {
  const TrackedBody truth = reaching_forward();
  HandReach reach = measured_on(truth);
  TrackedBody body = truth;
  body.pose.state[sim::kShoulderRight] = JointState::Inferred;
  const Eigen::Vector3f voted =
      body.pose.position.col(sim::kElbowRight) + Eigen::Vector3f(0, -0.03f, 0.02f);
  body.pose.position.col(sim::kHandRight) = voted;
  reach.put_out_under_hidden_shoulders(body);
  EXPECT_EQ(body.pose.position.col(sim::kHandRight), voted)
      << "no direction of its own, and the last forearm seen may be from before it was hidden";
}

// Take 2 of the default evaluation (seed 1000) on the clothed body, tracked from 25 frames
// before its contact as a session would: B's fist, half behind A's, was 12.3 cm off with its
// votes' centre back toward its elbow (tests/tracker/contact_hands_test.cpp); put out along its
// forearm, 7.9 cm (A's, in view, 3.4 cm).
TEST(HandReach, TheFistHalfBehindThePartnersReachesItAtTheContact) {
  const sim::TakeScenario scenario = evaluation_scenario(1000, 2);
  const sim::SimulatedTake take = sim::simulate_take(scenario);
  const std::vector<TrackedBody> bodies = testing::tracked_up_to_the_contact(scenario, take, 25);
  const Frame& truth = take.truth[static_cast<std::size_t>(take.contact_frame)];
  ASSERT_EQ(bodies.size(), 2u);
  const Layout& layout = kinect_v2_layout();
  for (const TrackedBody& body : bodies) {
    const auto c = body_centre(body.pose);
    ASSERT_TRUE(c);
    const bool is_a = (*c - truth.a.position.col(sim::kSpineMid)).norm() <
                      (*c - truth.b.position.col(sim::kSpineMid)).norm();
    const Pose& person = is_a ? truth.a : truth.b;
    const Hand hand = is_a ? take.hands.a : take.hands.b;
    ASSERT_NE(hand, Hand::Both);
    const int j = hand == Hand::Left ? sim::kHandLeft : sim::kHandRight;
    ASSERT_TRUE(body.pose.known(j)) << layout.joints[static_cast<std::size_t>(j)];
    const float off = (body.pose.position.col(j) - person.position.col(j)).norm();
    EXPECT_LT(off, 0.10f) << (is_a ? "A's " : "B's ") << layout.joints[static_cast<std::size_t>(j)];
  }
}

}  // namespace
}  // namespace pairlab::tracker
