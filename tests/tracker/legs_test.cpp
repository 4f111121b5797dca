// The legs and the pelvis of a person standing, put at the lengths of its stature: a clothed
// person's hips and knees, which the forest (trained on capsules only) votes low, are found
// where the truth has them.
#include "tracker/legs.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "dataset/layout.h"
#include "sim/body_model.h"
#include "tests/tracker/tracker_support.h"

namespace pairlab::tracker {
namespace {

using testing::built_tracker;
using testing::fist_bump;

constexpr int kLegJoints[] = {sim::kSpineBase, sim::kHipLeft, sim::kKneeLeft, sim::kHipRight,
                              sim::kKneeRight};

// A person standing 3 m from a sensor 1 m above the floor: the joints as the forest would give
// them when it shows everything (support and seen well above Tracked).
std::vector<JointGuess> shown_joints(const Pose& pose) {
  std::vector<JointGuess> joints(25);
  for (int j = 0; j < 25; ++j) joints[static_cast<std::size_t>(j)] = {pose.position.col(j), 10, 10};
  return joints;
}

const Plane kFloor{Eigen::Vector3f::UnitY(), 1.0f};  // the floor 1 m below the sensor

TEST(Legs, HipsAndKneesVotedLowStandAtTheLengthsOfTheStature) {
  const sim::SimulatedTake take = fist_bump(31);
  const Pose& truth = take.truth[0].a;
  std::vector<JointGuess> joints = shown_joints(truth);
  for (int j : kLegJoints) joints[static_cast<std::size_t>(j)].position.y() -= 0.10f;
  fit_legs_to_stature(joints, kFloor);
  const Layout& layout = kinect_v2_layout();
  for (int j : kLegJoints)
    EXPECT_LT((joints[static_cast<std::size_t>(j)].position - truth.position.col(j)).norm(), 0.04)
        << layout.joints[static_cast<std::size_t>(j)];
}

TEST(Legs, AKneeVotedAboveItsHipStillHasTheThighRiseToTheHip) {
  // A knee voted above the voted hip: the thigh from the voted knee pointed down, and the hip was
  // put at the ankle and the spine base 30-50 cm low (the depth-only sessions of seeds 41-43,
  // frame after frame).
  const sim::SimulatedTake take = fist_bump(31);
  const Pose& truth = take.truth[0].a;
  std::vector<JointGuess> joints = shown_joints(truth);
  auto& knee = joints[sim::kKneeLeft].position;
  knee.y() = joints[sim::kHipLeft].position.y() + 0.05f;
  fit_legs_to_stature(joints, kFloor);
  const Layout& layout = kinect_v2_layout();
  for (int j : kLegJoints)
    EXPECT_LT((joints[static_cast<std::size_t>(j)].position - truth.position.col(j)).norm(), 0.04)
        << layout.joints[static_cast<std::size_t>(j)];
  EXPECT_GT(joints[sim::kHipLeft].position.y(), joints[sim::kKneeLeft].position.y() + 0.3f);
}

TEST(Legs, APersonBendingKeepsTheLegsTheForestGave) {
  const sim::SimulatedTake take = fist_bump(32);
  Pose bent = take.truth[0].a;
  // The trunk tipped 40 degrees forward about the spine base: no stature in its height.
  const Eigen::Vector3f base = bent.position.col(sim::kSpineBase);
  const Eigen::AngleAxisf tip(0.7f, Eigen::Vector3f::UnitZ());
  for (int j : {sim::kSpineMid, sim::kSpineShoulder, sim::kNeck, sim::kHead})
    bent.position.col(j) = base + tip * (bent.position.col(j) - base);
  std::vector<JointGuess> joints = shown_joints(bent);
  for (int j : kLegJoints) joints[static_cast<std::size_t>(j)].position.y() -= 0.10f;
  const std::vector<JointGuess> before = joints;
  fit_legs_to_stature(joints, kFloor);
  for (std::size_t j = 0; j < joints.size(); ++j)
    EXPECT_EQ(joints[j].position, before[j].position) << "joint " << j;
}

// The clothed body (sim/surface_body.h) the tracker never trained on, standing at rest: its
// hips were voted 9-11 cm low before the legs were fitted to the stature (the five joints' mean
// error 4-5 cm now, about 9 cm before).
TEST(Legs, HipsAndKneesOfAClothedPersonAreWhereTheTruthHasThem) {
  DepthTracker tracker = built_tracker();
  const sim::SimulatedTake take = fist_bump(33);
  const CameraModel camera = CameraModel::kinect_v2(512, 424);
  std::vector<TrackedBody> bodies;
  for (int f = 0; f < 5; ++f) {
    const Frame& truth = take.truth[static_cast<std::size_t>(f)];
    DepthImage depth;
    depth.width = 512;
    depth.height = 424;
    sim::render_bodies(sim::BodyModel::Clothed, sim::DepthIntrinsics{}, sim::DepthScene{},
                       {{&truth.a, 101}, {&truth.b, 102}}, depth.mm);
    add_depth_noise(depth, static_cast<std::uint64_t>(f));
    bodies = tracker.track(depth, camera);
  }
  ASSERT_EQ(bodies.size(), 2u);
  const Frame& truth = take.truth[4];
  for (const TrackedBody& body : bodies) {
    const auto c = body_centre(body.pose);
    ASSERT_TRUE(c);
    const Pose& person = (*c - truth.a.position.col(sim::kSpineMid)).norm() <
                                 (*c - truth.b.position.col(sim::kSpineMid)).norm()
                             ? truth.a
                             : truth.b;
    double sum = 0;
    int counted = 0;
    for (int j : kLegJoints) {
      if (!body.pose.known(j)) continue;
      const double e = (body.pose.position.col(j) - person.position.col(j)).norm();
      sum += e;
      ++counted;
    }
    ASSERT_GE(counted, 3) << "body " << body.id;
    EXPECT_LT(sum / counted, 0.07) << "body " << body.id;
  }
}

}  // namespace
}  // namespace pairlab::tracker
