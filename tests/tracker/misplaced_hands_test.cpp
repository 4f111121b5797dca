// Hands the votes put where no hand can be (tracker/misplaced_hands.h): the far hand hanging
// unseen behind the trunk is NotTracked, a fist voted back past its wrist goes out beyond it on
// the forearm's line, and the tip and thumb stay with their hand.
#include "tracker/misplaced_hands.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "sim/body.h"
#include "sim/body_model.h"
#include "tests/tracker/tracker_support.h"
#include "tracker/kinematics.h"

namespace pairlab::tracker {
namespace {

using testing::fist_bump;

// One frame of a simulated take as the tracker sees it: the clothed bodies' depth, each pixel
// owned by the person whose surface it is, and A's or B's truth as a body every joint of which
// is Tracked (the tests then take away what the depth does not show).
struct Seen {
  DepthImage depth;
  std::vector<std::uint8_t> owner;
  CameraModel camera = CameraModel::kinect_v2(512, 424);
  TrackedBody body;
  PersonView view() const {
    return {depth.mm.data(), owner.data(), depth.width, depth.height, camera.fx, camera.fy, person};
  }
  std::uint8_t person = 1;
};

Seen seen_in(const sim::SimulatedTake& take, int frame, int person) {
  const Frame& truth = take.truth[static_cast<std::size_t>(frame)];
  Seen seen;
  seen.depth.width = 512;
  seen.depth.height = 424;
  std::vector<std::uint8_t> labels;
  sim::render_bodies(sim::BodyModel::Clothed, sim::DepthIntrinsics{}, sim::DepthScene{},
                     {{&truth.a, 101}, {&truth.b, 102}}, seen.depth.mm, &labels);
  for (std::uint8_t label : labels)
    seen.owner.push_back(label == 0 ? 0 : 1 + (label - 1) / sim::kLabelsPerPerson);
  seen.person = static_cast<std::uint8_t>(1 + person);
  const Pose& pose = person == 0 ? truth.a : truth.b;
  seen.body.pose = pose;
  seen.body.confidence.assign(25, 1.0f);
  for (auto& state : seen.body.pose.state) state = JointState::Tracked;
  return seen;
}

// The arm farther from the sensor (its shoulder deeper).
bool left_is_far(const Pose& pose) {
  return pose.position(2, sim::kShoulderLeft) > pose.position(2, sim::kShoulderRight);
}

struct ArmJoints {
  int shoulder, elbow, wrist, hand, tip, thumb;
};
ArmJoints arm(bool left) {
  if (left)
    return {sim::kShoulderLeft, sim::kElbowLeft,   sim::kWristLeft,
            sim::kHandLeft,     sim::kHandTipLeft, sim::kThumbLeft};
  return {sim::kShoulderRight, sim::kElbowRight,   sim::kWristRight,
          sim::kHandRight,     sim::kHandTipRight, sim::kThumbRight};
}

// What step 8 leaves of an arm the depth does not show: its shoulder and elbow NotTracked.
void arm_unseen(TrackedBody& body, const ArmJoints& a) {
  for (int j : {a.shoulder, a.elbow}) {
    body.pose.state[static_cast<std::size_t>(j)] = JointState::NotTracked;
    body.confidence[static_cast<std::size_t>(j)] = 0.0f;
  }
}

JointState state(const TrackedBody& body, int j) {
  return body.pose.state[static_cast<std::size_t>(j)];
}

float off(const TrackedBody& body, const Pose& truth, int j) {
  return (body.pose.position.col(j) - truth.position.col(j)).norm();
}

TEST(MisplacedHands, TheFarHandHangingBehindTheTrunkIsNotTrackedWithItsTipAndThumb) {
  const sim::SimulatedTake take = fist_bump(5);
  Seen seen = seen_in(take, 0, 0);  // A at rest, both arms hanging
  const ArmJoints far = arm(left_is_far(seen.body.pose));
  const ArmJoints near = arm(!left_is_far(seen.body.pose));
  arm_unseen(seen.body, far);
  // Its votes came from the trunk: the hand a little behind the trunk's centre, inside it.
  seen.body.pose.position.col(far.hand) =
      seen.body.pose.position.col(sim::kSpineBase) + Eigen::Vector3f(0.02f, -0.05f, 0.04f);
  put_misplaced_hands_right(seen.body, seen.view(), seen.camera, 0);
  for (int j : {far.hand, far.tip, far.thumb}) {
    EXPECT_EQ(state(seen.body, j), JointState::NotTracked) << j;
    EXPECT_EQ(seen.body.confidence[static_cast<std::size_t>(j)], 0.0f) << j;
  }
  EXPECT_EQ(state(seen.body, near.hand), JointState::Tracked) << "the near hand is in view";
}

// A at rest with a joint of the far arm voted onto the trunk near SpineMid, the arm above it
// seen as `unseen` leaves it; the far joint's and the near one's states after the rules.
struct Verdict {
  JointState far, near;
  float far_confidence;
};
Verdict voted_on_the_trunk(int ArmJoints::*joint, void (*unseen)(TrackedBody&, const ArmJoints&),
                           const Eigen::Vector3f& from_spine_mid) {
  const sim::SimulatedTake take = fist_bump(5);
  Seen seen = seen_in(take, 0, 0);
  const ArmJoints far = arm(left_is_far(seen.body.pose));
  const ArmJoints near = arm(!left_is_far(seen.body.pose));
  unseen(seen.body, far);
  seen.body.pose.position.col(far.*joint) =
      seen.body.pose.position.col(sim::kSpineMid) + from_spine_mid;
  put_misplaced_hands_right(seen.body, seen.view(), seen.camera, 0);
  return {state(seen.body, far.*joint), state(seen.body, near.*joint),
          seen.body.confidence[static_cast<std::size_t>(far.*joint)]};
}

// The far joint is NotTracked, with no confidence; the near one, in view, stays Tracked.
void expect_far_unseen_near_kept(const Verdict& v) {
  EXPECT_EQ(v.far, JointState::NotTracked);
  EXPECT_EQ(v.far_confidence, 0.0f);
  EXPECT_EQ(v.near, JointState::Tracked) << "the near arm is in view";
}

TEST(MisplacedHands, TheFarWristVotedOnTheTrunkIsNotTrackedSoItCanBePutAtRest) {
  // In the depth-only session of seed 41 the far wrist was Tracked in a third of the frames it
  // hung, 19-20 cm off on the trunk's surface.
  expect_far_unseen_near_kept(
      voted_on_the_trunk(&ArmJoints::wrist, arm_unseen, Eigen::Vector3f(0.03f, -0.04f, 0.02f)));
}

// What step 6 leaves of a far shoulder the depth does not show: Inferred, the elbow as voted.
void shoulder_unseen(TrackedBody& body, const ArmJoints& a) {
  body.pose.state[static_cast<std::size_t>(a.shoulder)] = JointState::Inferred;
}

TEST(MisplacedHands, TheFarElbowVotedOnTheTrunkUnderAnUnseenShoulderIsNotTracked) {
  // In the depth-only session of seed 41 the far elbow was Tracked, its shoulder Inferred, in 406
  // frames 20-44 cm off: at the trunk's own depth, in front of its spine, where the trunk hides
  // any elbow.
  expect_far_unseen_near_kept(
      voted_on_the_trunk(&ArmJoints::elbow, shoulder_unseen, Eigen::Vector3f(0.0f, -0.05f, 0.01f)));
}

TEST(MisplacedHands, AFarElbowUnderATrackedShoulderIsLeftToTheDepth) {
  const sim::SimulatedTake take = fist_bump(5);
  Seen seen = seen_in(take, 0, 0);
  const ArmJoints far = arm(left_is_far(seen.body.pose));
  const Eigen::Vector3f voted =
      seen.body.pose.position.col(sim::kSpineMid) + Eigen::Vector3f(0.0f, -0.05f, 0.01f);
  seen.body.pose.position.col(far.elbow) = voted;
  put_misplaced_hands_right(seen.body, seen.view(), seen.camera, 0);
  EXPECT_EQ(state(seen.body, far.elbow), JointState::Tracked)
      << "a shoulder the depth shows says the arm is in view";
  EXPECT_EQ(seen.body.pose.position.col(far.elbow), voted);
}

TEST(MisplacedHands, TheFarHandWhereItTrulyHangsUnseenIsNotTracked) {
  const sim::SimulatedTake take = fist_bump(5);
  Seen seen = seen_in(take, 0, 0);
  const ArmJoints far = arm(left_is_far(seen.body.pose));
  arm_unseen(seen.body, far);
  put_misplaced_hands_right(seen.body, seen.view(), seen.camera, 0);
  EXPECT_EQ(state(seen.body, far.hand), JointState::NotTracked)
      << "behind the near hip and arm the depth shows none of it";
}

TEST(MisplacedHands, AFarFistReachingOutInFrontOfTheTrunkStaysTracked) {
  // RR: B faces the sensor's left with its right arm away from the sensor, reaching to A's fist.
  const sim::SimulatedTake take = fist_bump(5, HandCombination{Hand::Right, Hand::Right});
  Seen seen = seen_in(take, take.contact_frame, 1);
  ASSERT_FALSE(left_is_far(seen.body.pose));
  const ArmJoints far = arm(false);
  arm_unseen(seen.body, far);
  const Eigen::Vector3f fist = seen.body.pose.position.col(far.hand);
  put_misplaced_hands_right(seen.body, seen.view(), seen.camera, 0);
  EXPECT_EQ(state(seen.body, far.hand), JointState::Tracked);
  EXPECT_EQ(seen.body.pose.position.col(far.hand), fist);
  EXPECT_EQ(state(seen.body, far.wrist), JointState::Tracked);
}

TEST(MisplacedHands, AHiddenArmsWristVotedOnTheNearHipIsNotTrackedSoItCanBePutAtRest) {
  // A reaching with its near arm at the contact, the far arm hanging behind the trunk: the far
  // wrist's votes from the near hip, past the trunk's middle.
  const sim::SimulatedTake take = fist_bump(5);
  Seen seen = seen_in(take, take.contact_frame, 0);
  const ArmJoints far = arm(left_is_far(seen.body.pose));
  const ArmJoints near = arm(!left_is_far(seen.body.pose));
  const int near_hip = left_is_far(seen.body.pose) ? sim::kHipRight : sim::kHipLeft;
  arm_unseen(seen.body, far);
  seen.body.pose.position.col(far.wrist) =
      seen.body.pose.position.col(near_hip) + Eigen::Vector3f(0.0f, 0.05f, 0.0f);
  put_misplaced_hands_right(seen.body, seen.view(), seen.camera, 0);
  EXPECT_EQ(state(seen.body, far.wrist), JointState::NotTracked);
  EXPECT_EQ(seen.body.confidence[static_cast<std::size_t>(far.wrist)], 0.0f);
  EXPECT_EQ(state(seen.body, near.wrist), JointState::Tracked) << "the near arm is in view";

  // The same place for the wrist of an arm the depth shows: its own, reaching across.
  seen = seen_in(take, take.contact_frame, 0);
  seen.body.pose.position.col(far.wrist) =
      seen.body.pose.position.col(near_hip) + Eigen::Vector3f(0.0f, 0.05f, 0.0f);
  put_misplaced_hands_right(seen.body, seen.view(), seen.camera, 0);
  EXPECT_EQ(state(seen.body, far.wrist), JointState::Tracked);
}

TEST(MisplacedHands, AHandAtTheEndOfAnArmInViewIsLeftToTheDepth) {
  const sim::SimulatedTake take = fist_bump(5);
  Seen seen = seen_in(take, 0, 0);
  const ArmJoints far = arm(left_is_far(seen.body.pose));
  // The far arm's shoulder and elbow Tracked: the depth showed the arm, its hand is its own.
  put_misplaced_hands_right(seen.body, seen.view(), seen.camera, 0);
  EXPECT_EQ(state(seen.body, far.hand), JointState::Tracked);
}

// A's near arm reaching to B's fist at the contact; the trunk A's own.
struct Reaching {
  Seen seen;
  Pose truth;
  ArmJoints near;
  float trunk = 0;
};
Reaching reaching() {
  const sim::SimulatedTake take = fist_bump(7, HandCombination{Hand::Right, Hand::Right});
  Reaching r{seen_in(take, take.contact_frame, 0), {}, {}, 0};
  r.truth = r.seen.body.pose;
  EXPECT_TRUE(left_is_far(r.truth)) << "A faces the sensor's right: its right arm is the near one";
  r.near = arm(false);
  r.trunk =
      (r.truth.position.col(sim::kSpineShoulder) - r.truth.position.col(sim::kSpineBase)).norm();
  return r;
}

TEST(MisplacedHands, AFistVotedNearerItsElbowThanItsWristGoesOutBeyondTheWrist) {
  Reaching r = reaching();
  TrackedBody& body = r.seen.body;
  const Eigen::Vector3f elbow = r.truth.position.col(r.near.elbow);
  const Eigen::Vector3f wrist = r.truth.position.col(r.near.wrist);
  // Its votes from the forearm: half way back to the elbow, the tip and thumb around it.
  const Eigen::Vector3f back = 0.5f * (elbow + wrist) + Eigen::Vector3f(0, 0.01f, 0);
  const Eigen::Vector3f shift = back - body.pose.position.col(r.near.hand);
  for (int j : {r.near.hand, r.near.tip, r.near.thumb}) body.pose.position.col(j) += shift;
  put_misplaced_hands_right(body, r.seen.view(), r.seen.camera, r.trunk);
  EXPECT_LT(off(body, r.truth, r.near.hand), 0.03f);
  EXPECT_LT(off(body, r.truth, r.near.tip), 0.04f) << "the tip goes with its hand";
  EXPECT_EQ(state(body, r.near.hand), JointState::Tracked) << "on a Tracked forearm";
  EXPECT_LT(body.confidence[static_cast<std::size_t>(r.near.hand)], 1.0f)
      << "the depth did not show it there";
}

TEST(MisplacedHands, AFistOnTheElbowsSideOfItsWristGoesOnTheForearmsLine) {
  Reaching r = reaching();
  TrackedBody& body = r.seen.body;
  const Eigen::Vector3f elbow = r.truth.position.col(r.near.elbow);
  const Eigen::Vector3f wrist = r.truth.position.col(r.near.wrist);
  const Eigen::Vector3f along = (wrist - elbow).normalized();
  // Beside the wrist, a little back toward the elbow: as far from the elbow as the wrist is.
  const Eigen::Vector3f side = along.cross(Eigen::Vector3f::UnitY()).normalized();
  body.pose.position.col(r.near.hand) = wrist - 0.01f * along + 0.06f * side;
  put_misplaced_hands_right(body, r.seen.view(), r.seen.camera, r.trunk);
  EXPECT_LT(off(body, r.truth, r.near.hand), 0.03f);
}

TEST(MisplacedHands, AHandBentAtTheWristBeyondItIsLeftWhereTheDepthShowedIt) {
  Reaching r = reaching();
  TrackedBody& body = r.seen.body;
  const Eigen::Vector3f wrist = r.truth.position.col(r.near.wrist);
  const Eigen::Vector3f bent =
      wrist + (r.truth.position.col(r.near.hand) - wrist) + Eigen::Vector3f(0, 0.03f, 0);
  body.pose.position.col(r.near.hand) = bent;
  put_misplaced_hands_right(body, r.seen.view(), r.seen.camera, r.trunk);
  EXPECT_EQ(body.pose.position.col(r.near.hand), bent);
  EXPECT_EQ(body.confidence[static_cast<std::size_t>(r.near.hand)], 1.0f);
}

TEST(MisplacedHands, TheTipAndThumbOfAHandNotTrackedAreNotTrackedEither) {
  Reaching r = reaching();
  TrackedBody& body = r.seen.body;
  body.pose.state[static_cast<std::size_t>(r.near.hand)] = JointState::NotTracked;
  body.confidence[static_cast<std::size_t>(r.near.hand)] = 0.0f;
  put_misplaced_hands_right(body, r.seen.view(), r.seen.camera, r.trunk);
  for (int j : {r.near.tip, r.near.thumb}) {
    EXPECT_EQ(state(body, j), JointState::NotTracked) << j;
    EXPECT_EQ(body.confidence[static_cast<std::size_t>(j)], 0.0f) << j;
  }
  EXPECT_EQ(state(body, r.near.wrist), JointState::Tracked) << "the wrist is its own";
}

TEST(MisplacedHands, TheTipAndThumbFollowTheNearFistGivenBackToItsArm) {
  Reaching r = reaching();
  TrackedBody& body = r.seen.body;
  const ArmJoints far = arm(true);
  // The far arm unseen (Inferred, as voted), its hand Tracked on the near fist; the near hand
  // only Inferred at its wrist, its tip and thumb with it.
  for (int j : {far.shoulder, far.elbow})
    body.pose.state[static_cast<std::size_t>(j)] = JointState::Inferred;
  body.pose.position.col(far.hand) = r.truth.position.col(r.near.hand);
  const Eigen::Vector3f shift =
      r.truth.position.col(r.near.wrist) - r.truth.position.col(r.near.hand);
  for (int j : {r.near.hand, r.near.tip, r.near.thumb}) body.pose.position.col(j) += shift;
  body.pose.state[static_cast<std::size_t>(r.near.hand)] = JointState::Inferred;
  report_unseen_arm_joints_not_tracked(body);
  ASSERT_LT(off(body, r.truth, r.near.hand), 0.01f) << "step 8 gives the near fist back";
  put_misplaced_hands_right(body, r.seen.view(), r.seen.camera, r.trunk);
  EXPECT_LT(off(body, r.truth, r.near.tip), 0.04f);
  EXPECT_LT(off(body, r.truth, r.near.thumb), 0.04f);
}

}  // namespace
}  // namespace pairlab::tracker
