// The trunk put back behind its clothes: a clothed person's spine, shoulders and hips, which
// the forest (trained on the capsules' bare trunk) votes nearer the sensor, are moved along
// their rays onto the sagittal plane of the neck, which clothes leave bare
// (tracker/trunk_depth.h).
#include "tracker/trunk_depth.h"

#include <gtest/gtest.h>

#include "dataset/layout.h"
#include "sim/body.h"
#include "tests/tracker/tracker_support.h"
#include "tracker/evaluation.h"

namespace pairlab::tracker {
namespace {

using testing::built_tracker;
using testing::fist_bump;

constexpr int kTrunkJoints[] = {sim::kSpineBase,    sim::kSpineMid, sim::kSpineShoulder,
                                sim::kShoulderLeft, sim::kHipLeft,  sim::kShoulderRight,
                                sim::kHipRight};
const Eigen::Vector3f kUp = Eigen::Vector3f::UnitY();

// Person A of a fist bump 3 m from the sensor, seen from the side as the protocol sees it, and
// where A faces: toward B.
struct SideOn {
  Pose truth;
  Eigen::Vector3f facing;
};
SideOn side_on() {
  const sim::SimulatedTake take = fist_bump(41);
  const Frame& frame = take.truth[0];
  Eigen::Vector3f facing =
      frame.b.position.col(sim::kSpineMid) - frame.a.position.col(sim::kSpineMid);
  facing.y() = 0;
  return {frame.a, facing};
}

// The joints as the forest would give them when the depth shows everything.
std::vector<JointGuess> shown_joints(const Pose& pose) {
  std::vector<JointGuess> joints(25);
  for (int j = 0; j < 25; ++j) joints[static_cast<std::size_t>(j)] = {pose.position.col(j), 10, 10};
  return joints;
}

void move_trunk_in_depth(std::vector<JointGuess>& joints, float metres) {
  for (int j : kTrunkJoints) joints[static_cast<std::size_t>(j)].position.z() += metres;
}

TEST(TrunkDepth, AClothedTrunkVotedNearerTheSensorIsPutBackOnItsSpine) {
  const SideOn person = side_on();
  std::vector<JointGuess> joints = shown_joints(person.truth);
  move_trunk_in_depth(joints, -0.05f);
  TrunkDepth trunk;
  trunk.place(joints, person.facing, kUp);
  // Within 1.5 cm, not exactly: the rays are not the depth axis, and a standing person's spine
  // leans a little to the side of its neck.
  const Layout& layout = kinect_v2_layout();
  for (int j : kTrunkJoints)
    EXPECT_LT((joints[static_cast<std::size_t>(j)].position - person.truth.position.col(j)).norm(),
              0.015f)
        << layout.joints[static_cast<std::size_t>(j)];
  EXPECT_EQ(joints[sim::kNeck].position, person.truth.position.col(sim::kNeck))
      << "the neck is where the trunk is measured from";
}

TEST(TrunkDepth, APersonFacingTheSensorKeepsTheTrunkTheForestGave) {
  const SideOn person = side_on();
  std::vector<JointGuess> joints = shown_joints(person.truth);
  move_trunk_in_depth(joints, -0.05f);
  const std::vector<JointGuess> before = joints;
  TrunkDepth trunk;
  // Facing the sensor, the sagittal plane holds the rays: it says nothing of the trunk's depth.
  trunk.place(joints, -Eigen::Vector3f::UnitZ(), kUp);
  for (std::size_t j = 0; j < joints.size(); ++j)
    EXPECT_EQ(joints[j].position, before[j].position) << "joint " << j;
}

TEST(TrunkDepth, ATrunkBehindItsNecksPlaneIsNotPulledNearer) {
  const SideOn person = side_on();
  std::vector<JointGuess> joints = shown_joints(person.truth);
  move_trunk_in_depth(joints, +0.05f);  // clothes cannot put a surface farther away
  const std::vector<JointGuess> before = joints;
  TrunkDepth trunk;
  trunk.place(joints, person.facing, kUp);
  for (std::size_t j = 0; j < joints.size(); ++j)
    EXPECT_EQ(joints[j].position, before[j].position) << "joint " << j;
}

TEST(TrunkDepth, ANeckOffInOneFrameDoesNotMoveTheTrunkOfThatFrame) {
  const SideOn person = side_on();
  TrunkDepth trunk;
  for (int f = 0; f < 10; ++f) {
    std::vector<JointGuess> joints = shown_joints(person.truth);
    move_trunk_in_depth(joints, -0.05f);
    trunk.place(joints, person.facing, kUp);
  }
  std::vector<JointGuess> joints = shown_joints(person.truth);
  move_trunk_in_depth(joints, -0.05f);
  joints[sim::kNeck].position.z() -= 0.08f;  // the neck's votes off toward the sensor, once
  trunk.place(joints, person.facing, kUp);
  EXPECT_LT((joints[sim::kSpineMid].position - person.truth.position.col(sim::kSpineMid)).norm(),
            0.015f)
      << "the clothes do not change within a take: the move is the median of the frames";
}

// The shoulder farther from the sensor, as the truth has it.
int far_shoulder(const Pose& pose) {
  return pose.position.col(sim::kShoulderLeft).norm() >
                 pose.position.col(sim::kShoulderRight).norm()
             ? sim::kShoulderLeft
             : sim::kShoulderRight;
}

TEST(TrunkDepth, AFarShoulderVotedInFrontOfTheNeckIsNotReportedTracked) {
  const SideOn person = side_on();
  std::vector<JointGuess> joints = shown_joints(person.truth);
  const int far = far_shoulder(person.truth);
  const int near = far == sim::kShoulderLeft ? sim::kShoulderRight : sim::kShoulderLeft;
  // Its votes from the near shoulder's pixels: a few centimetres behind it.
  joints[static_cast<std::size_t>(far)].position =
      person.truth.position.col(near) + Eigen::Vector3f(0, 0, 0.03f);
  report_far_shoulder_in_front_unseen(joints, person.facing, kUp);
  EXPECT_EQ(state_of(joints[static_cast<std::size_t>(far)]), JointState::Inferred)
      << "the arm it starts is then not in view, and its unseen joints are not reported";
  EXPECT_EQ(state_of(joints[static_cast<std::size_t>(near)]), JointState::Tracked);
}

TEST(TrunkDepth, AFarShoulderBehindTheNecksPlaneStaysTracked) {
  const SideOn person = side_on();
  std::vector<JointGuess> joints = shown_joints(person.truth);
  report_far_shoulder_in_front_unseen(joints, person.facing, kUp);
  for (int j : {sim::kShoulderLeft, sim::kShoulderRight})
    EXPECT_EQ(state_of(joints[static_cast<std::size_t>(j)]), JointState::Tracked) << j;
}

// The clothed body (sim/surface_body.h) the tracker never trained on, tracked through the depth
// noise as `pairlab tracker evaluate` tracks it: before this step its spine was voted 4-6 cm
// nearer the sensor than it is (SpineBase -5.6 cm, SpineMid -5.0, SpineShoulder -3.7, four
// takes of seed 1000).
TEST(TrunkDepth, AClothedPersonsSpineIsAtTheDepthTheTruthHasIt) {
  DepthTracker tracker = built_tracker();
  EvaluationOptions options;
  options.takes = 1;
  const Evaluation e = evaluate(tracker, options);
  const Layout& layout = kinect_v2_layout();
  for (int j : {sim::kSpineBase, sim::kSpineMid, sim::kSpineShoulder}) {
    const double bias = e.joint_depth_bias_m[static_cast<std::size_t>(j)];
    EXPECT_LT(std::abs(bias), 0.025) << layout.joints[static_cast<std::size_t>(j)];
  }
}

}  // namespace
}  // namespace pairlab::tracker
