// An arm the depth does not show, placed where the arm it shows hangs, mirrored: Inferred, at a
// low confidence, and only where the whole arm from the elbow on is unseen.
#include "tracker/arms_at_rest.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "dataset/layout.h"
#include "sim/body.h"
#include "tests/tracker/tracker_support.h"

namespace pairlab::tracker {
namespace {

// sim::make_body's person faces +x with its left at +z; the camera's space, where the tracker
// works, has a person's left at up x ahead: the body is mirrored into it (z to -z).
const Eigen::Vector3f kAhead = Eigen::Vector3f::UnitX();
const Eigen::Vector3f kUp = Eigen::Vector3f::UnitY();

constexpr std::array kLeftArm = {sim::kShoulderLeft, sim::kElbowLeft,   sim::kWristLeft,
                                 sim::kHandLeft,     sim::kHandTipLeft, sim::kThumbLeft};

// A person of 1.70 m standing at rest, every joint Tracked; its left arm (the far one, seen
// from its right) then NotTracked from `first_unseen` on (an index into kLeftArm).
TrackedBody standing(std::size_t first_unseen = kLeftArm.size()) {
  TrackedBody body = testing::standing_person();
  body.pose.position.row(2) *= -1.0f;  // into the camera's space
  for (std::size_t k = first_unseen; k < kLeftArm.size(); ++k) {
    body.pose.state[static_cast<std::size_t>(kLeftArm[k])] = JointState::NotTracked;
    body.confidence[static_cast<std::size_t>(kLeftArm[k])] = 0.0f;
  }
  return body;
}

float trunk_of(const TrackedBody& body) {
  return (body.pose.position.col(sim::kSpineShoulder) - body.pose.position.col(sim::kSpineBase))
      .norm();
}

// The right arm raised straight ahead at shoulder height: an arm that is not at rest.
void reach_ahead_with_the_right_arm(TrackedBody& body) {
  Pose& pose = body.pose;
  const sim::Body person = sim::make_body(1.70, Handedness::Right, 0);
  const Eigen::Vector3f shoulder = pose.position.col(sim::kShoulderRight);
  float along = 0.0f;
  for (int j : {sim::kElbowRight, sim::kWristRight, sim::kHandRight, sim::kHandTipRight}) {
    const auto parent =
        static_cast<std::size_t>(kinect_v2_layout().parent[static_cast<std::size_t>(j)]);
    along +=
        static_cast<float>((person.rest[static_cast<std::size_t>(j)] - person.rest[parent]).norm());
    pose.position.col(j) = shoulder + along * kAhead;
  }
  pose.position.col(sim::kThumbRight) = pose.position.col(sim::kHandRight);
}

TEST(ArmsAtRest, AnArmTheDepthDoesNotShowHangsAsTheArmItShowsHangs) {
  const TrackedBody truth = standing();
  TrackedBody body = standing(0);
  ArmsAtRest rest;
  rest.place_unseen(body, kAhead, kUp, trunk_of(truth));
  for (int j : kLeftArm) {
    const auto ju = static_cast<std::size_t>(j);
    EXPECT_EQ(body.pose.state[ju], JointState::Inferred) << kinect_v2_layout().joints[ju];
    // The body is symmetric and the right arm hangs: the left is where the truth has it, up to
    // the bones' lengths taken from the trunk rather than measured.
    EXPECT_LT((body.pose.position.col(j) - truth.pose.position.col(j)).norm(), 0.03f)
        << kinect_v2_layout().joints[ju];
    EXPECT_GT(body.confidence[ju], 0.0f);
    EXPECT_LT(body.confidence[ju], 0.5f) << "said with less confidence than a joint shown";
  }
}

TEST(ArmsAtRest, AFacingOffByTenDegreesMovesTheFarShoulderOnlyHalfAsFar) {
  // The facing comes from the feet or the partner and is a few degrees off; the shoulder the
  // depth shows, reflected through the spine shoulder, does not depend on it.
  const TrackedBody truth = standing();
  TrackedBody body = standing(0);
  const Eigen::Vector3f facing = Eigen::AngleAxisf(0.1745f, kUp) * kAhead;
  ArmsAtRest rest;
  rest.place_unseen(body, facing, kUp, trunk_of(truth));
  const Eigen::Vector3f shoulder = body.pose.position.col(sim::kShoulderLeft);
  // The near shoulder mirrored in the sagittal plane the wrong facing gives (6 cm off).
  const Eigen::Vector3f spine = truth.pose.position.col(sim::kSpineShoulder);
  const Eigen::Vector3f near = truth.pose.position.col(sim::kShoulderRight) - spine;
  const Eigen::Vector3f across = kUp.cross(facing).normalized();
  const Eigen::Vector3f mirrored = spine + near - 2.0f * near.dot(across) * across;
  const float mirrored_off = (mirrored - truth.pose.position.col(sim::kShoulderLeft)).norm();
  ASSERT_GT(mirrored_off, 0.05f);
  EXPECT_LT((shoulder - truth.pose.position.col(sim::kShoulderLeft)).norm(), 0.6f * mirrored_off);
  EXPECT_EQ(body.pose.state[sim::kShoulderLeft], JointState::Inferred);
}

TEST(ArmsAtRest, JointsTheDepthShowsStayWhereTheyWere) {
  TrackedBody body = standing(2);
  const TrackedBody before = body;
  ArmsAtRest rest;
  rest.place_unseen(body, kAhead, kUp, trunk_of(body));
  for (int j = 0; j < 25; ++j) {
    const auto ju = static_cast<std::size_t>(j);
    if (before.pose.state[ju] == JointState::NotTracked) continue;
    EXPECT_EQ(body.pose.state[ju], before.pose.state[ju]) << kinect_v2_layout().joints[ju];
    EXPECT_EQ(body.pose.position.col(j), before.pose.position.col(j))
        << kinect_v2_layout().joints[ju];
  }
}

TEST(ArmsAtRest, BelowAnElbowTheDepthShowsTheForearmIsNotGuessed) {
  // In a fist bump the upper arm hangs and the forearm points at the partner: a hand hidden
  // behind the partner's fist is reaching, not hanging.
  TrackedBody body = standing(2);
  ArmsAtRest rest;
  rest.place_unseen(body, kAhead, kUp, trunk_of(body));
  for (std::size_t k = 2; k < kLeftArm.size(); ++k)
    EXPECT_EQ(body.pose.state[static_cast<std::size_t>(kLeftArm[k])], JointState::NotTracked)
        << kinect_v2_layout().joints[static_cast<std::size_t>(kLeftArm[k])];
}

TEST(ArmsAtRest, AnUnseenShoulderBesideASeenElbowIsPlacedAlone) {
  TrackedBody body = standing();
  body.pose.state[sim::kShoulderLeft] = JointState::NotTracked;
  ArmsAtRest rest;
  rest.place_unseen(body, kAhead, kUp, trunk_of(body));
  EXPECT_EQ(body.pose.state[sim::kShoulderLeft], JointState::Inferred);
  EXPECT_EQ(body.pose.state[sim::kElbowLeft], JointState::Tracked);
}

TEST(ArmsAtRest, AnElbowVotedFarBeyondItsUnseenShoulderIsPutAtRestInstead) {
  // In the depth-only sessions of seeds 41-43 the far elbow under a shoulder the depth did not
  // show was Tracked 40 cm from the truth, on the far side of the trunk; no upper arm is so long.
  const TrackedBody truth = standing();
  TrackedBody body = standing();
  body.pose.state[sim::kShoulderLeft] = JointState::NotTracked;
  body.pose.position.col(sim::kElbowLeft) += Eigen::Vector3f(-0.15f, -0.15f, 0.3f);
  ArmsAtRest rest;
  rest.place_unseen(body, kAhead, kUp, trunk_of(truth));
  EXPECT_EQ(body.pose.state[sim::kElbowLeft], JointState::Inferred);
  EXPECT_LT(
      (body.pose.position.col(sim::kElbowLeft) - truth.pose.position.col(sim::kElbowLeft)).norm(),
      0.03f);
}

TEST(ArmsAtRest, AnElbowWithinItsBonesReachOfItsUnseenShoulderStaysWhereTheDepthSaw) {
  TrackedBody body = standing();
  body.pose.state[sim::kShoulderLeft] = JointState::NotTracked;
  body.pose.position.col(sim::kElbowLeft) += Eigen::Vector3f(0.05f, 0.0f, 0.0f);
  const Eigen::Vector3f seen = body.pose.position.col(sim::kElbowLeft);
  ArmsAtRest rest;
  rest.place_unseen(body, kAhead, kUp, trunk_of(body));
  EXPECT_EQ(body.pose.state[sim::kElbowLeft], JointState::Tracked);
  EXPECT_EQ(body.pose.position.col(sim::kElbowLeft), seen);
}

TEST(ArmsAtRest, WhileTheOtherArmReachesOutTheUnseenOneIsNotPutAtRest) {
  // In a both-hands bump the far arm reaches out behind the near one: with the near arm seen
  // reaching, the far one is not said to hang, and a reaching arm teaches no rest.
  ArmsAtRest rest;
  const TrackedBody truth = standing();
  for (int f = 0; f < 20; ++f) {
    TrackedBody body = standing(0);
    reach_ahead_with_the_right_arm(body);
    rest.place_unseen(body, kAhead, kUp, trunk_of(truth));
    EXPECT_EQ(body.pose.state[sim::kShoulderLeft], JointState::Inferred) << "frame " << f;
    for (std::size_t k = 1; k < kLeftArm.size(); ++k)
      EXPECT_EQ(body.pose.state[static_cast<std::size_t>(kLeftArm[k])], JointState::NotTracked)
          << kinect_v2_layout().joints[static_cast<std::size_t>(kLeftArm[k])] << ", frame " << f;
  }
  const ArmsAtRest unmeasured;
  EXPECT_EQ(rest.rest_direction(1), unmeasured.rest_direction(1));
}

TEST(ArmsAtRest, WhileAPartnersHandIsWithinReachTheUnseenArmIsNotPutAtRest) {
  // At the contact the far fist may be out behind the partner's, whose hand is then near.
  const TrackedBody truth = standing();
  const Eigen::Vector3f partner_fist =
      truth.pose.position.col(sim::kSpineShoulder) + Eigen::Vector3f(0.45f, -0.2f, 0.0f);
  const Eigen::Vector3f partner_hanging =
      truth.pose.position.col(sim::kSpineShoulder) + Eigen::Vector3f(1.0f, -0.6f, 0.0f);
  ArmsAtRest rest;
  TrackedBody near_partner = standing(0);
  rest.place_unseen(near_partner, kAhead, kUp, trunk_of(truth), {partner_fist});
  EXPECT_EQ(near_partner.pose.state[sim::kHandLeft], JointState::NotTracked);
  TrackedBody apart = standing(0);
  rest.place_unseen(apart, kAhead, kUp, trunk_of(truth), {partner_hanging});
  EXPECT_EQ(apart.pose.state[sim::kHandLeft], JointState::Inferred);
}

TEST(ArmsAtRest, ThePersonsOwnRestIsLearntFromTheArmItShows) {
  // This person holds its hanging arms 25 degrees out from the trunk, more than a relaxed
  // stance's 10: once the right arm is seen so, the hidden left follows it.
  ArmsAtRest rest;
  const float out = 25.0f * 3.14159265f / 180.0f;
  const auto abduct = [&](TrackedBody& body, int shoulder, std::initializer_list<int> below,
                          float side) {
    const Eigen::Vector3f s = body.pose.position.col(shoulder);
    // Turn the arm about the person's ahead axis, outward by `out`.
    const Eigen::Matrix3f turn = Eigen::AngleAxisf(side * out, kAhead).toRotationMatrix();
    for (int j : below) body.pose.position.col(j) = s + turn * (body.pose.position.col(j) - s);
  };
  // The person's right is +z (facing +x, up +y, left at up x ahead): a turn about +x by +out
  // takes a hanging arm toward -z, outward for the left arm.
  TrackedBody truth = standing();
  abduct(
      truth, sim::kShoulderRight,
      {sim::kElbowRight, sim::kWristRight, sim::kHandRight, sim::kHandTipRight, sim::kThumbRight},
      -1.0f);
  abduct(truth, sim::kShoulderLeft,
         {sim::kElbowLeft, sim::kWristLeft, sim::kHandLeft, sim::kHandTipLeft, sim::kThumbLeft},
         1.0f);
  TrackedBody body = truth;
  for (std::size_t k = 0; k < kLeftArm.size(); ++k)
    body.pose.state[static_cast<std::size_t>(kLeftArm[k])] = JointState::NotTracked;
  rest.place_unseen(body, kAhead, kUp, trunk_of(truth));
  EXPECT_LT(
      (body.pose.position.col(sim::kHandLeft) - truth.pose.position.col(sim::kHandLeft)).norm(),
      0.03f);
  // Not a relaxed stance's rest: the upper arm's direction learnt is 15 degrees from it.
  const ArmsAtRest unmeasured;
  EXPECT_LT(rest.rest_direction(1).dot(unmeasured.rest_direction(1)), std::cos(0.2f));
}

TEST(ArmsAtRest, AForearmHiddenAMomentKeepsTheDirectionItWasLastSeenIn) {
  // The far fist behind the partner's at the contact: its elbow is seen, its forearm was seen
  // reaching ahead a frame ago.
  ArmsAtRest rest;
  TrackedBody seen = standing();
  reach_ahead_with_the_right_arm(seen);
  const float trunk = trunk_of(seen);
  TrackedBody first = seen;
  rest.place_unseen(first, kAhead, kUp, trunk);
  constexpr std::array kForearm = {sim::kWristRight, sim::kHandRight, sim::kHandTipRight};
  for (int f = 1; f <= 15; ++f) {
    TrackedBody hidden = seen;
    for (int j : kForearm) hidden.pose.state[static_cast<std::size_t>(j)] = JointState::NotTracked;
    rest.place_unseen(hidden, kAhead, kUp, trunk);
    for (int j : kForearm) {
      const auto ju = static_cast<std::size_t>(j);
      ASSERT_EQ(hidden.pose.state[ju], JointState::Inferred) << "frame " << f;
      // Within the bones' lengths taken from the trunk rather than measured.
      EXPECT_LT((hidden.pose.position.col(j) - seen.pose.position.col(j)).norm(), 0.03f)
          << kinect_v2_layout().joints[ju] << ", frame " << f;
      EXPECT_LT(hidden.confidence[ju], 0.5f);
    }
  }
  // Hidden longer than half a second, it is not said.
  TrackedBody later = seen;
  for (int j : kForearm) later.pose.state[static_cast<std::size_t>(j)] = JointState::NotTracked;
  rest.place_unseen(later, kAhead, kUp, trunk);
  for (int j : kForearm)
    EXPECT_EQ(later.pose.state[static_cast<std::size_t>(j)], JointState::NotTracked)
        << kinect_v2_layout().joints[static_cast<std::size_t>(j)];
}

TEST(ArmsAtRest, APersonFacingNowhereKnownGetsNothingPlaced) {
  TrackedBody body = standing(0);
  ArmsAtRest rest;
  rest.place_unseen(body, Eigen::Vector3f::Zero(), kUp, trunk_of(body));
  for (int j : kLeftArm)
    EXPECT_EQ(body.pose.state[static_cast<std::size_t>(j)], JointState::NotTracked);
}

}  // namespace
}  // namespace pairlab::tracker
