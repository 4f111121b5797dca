// A joint lies inside its limb: the clothed body's joints, voted nearer the sensor than they are
// (the forest learnt the capsules' surface), are put back at the surface's depth plus the
// radius measured across the person's own silhouette.
#include "tracker/limb_depth.h"

#include <gtest/gtest.h>

#include "dataset/layout.h"
#include "sim/body_model.h"
#include "tests/tracker/tracker_support.h"

namespace pairlab::tracker {
namespace {

using testing::fist_bump;

struct Scene {
  DepthImage depth;
  std::vector<std::uint8_t> owner;
  Pose truth;
};

// Person A of a fist bump, clothed, alone in the frame (the floor off): every pixel it shows is
// its own, as find_persons would give them.
Scene clothed_person(std::uint64_t seed) {
  const sim::SimulatedTake take = fist_bump(seed);
  Scene s;
  s.truth = take.truth[0].a;
  s.depth.width = 512;
  s.depth.height = 424;
  sim::DepthScene scene;
  scene.floor = false;
  sim::render_bodies(sim::BodyModel::Clothed, sim::DepthIntrinsics{}, scene,
                     {{&s.truth, seed + 101}}, s.depth.mm);
  add_depth_noise(s.depth, seed);
  s.owner.resize(s.depth.mm.size());
  for (std::size_t i = 0; i < s.owner.size(); ++i) s.owner[i] = s.depth.mm[i] > 0 ? 1 : 0;
  return s;
}

// The joints where the forest votes them on a clothed body: the truth, moved 5 cm toward the
// sensor along each joint's ray, shown.
std::vector<JointGuess> voted_near(const Pose& truth) {
  std::vector<JointGuess> joints(25);
  for (int j = 0; j < 25; ++j) {
    const Eigen::Vector3f p = truth.position.col(j).cast<float>();
    joints[static_cast<std::size_t>(j)] = {p * ((p.z() - 0.05f) / p.z()), 10, 10};
  }
  return joints;
}

TEST(LimbDepth, ClothedJointsVotedTowardTheSensorAreMovedBackInsideTheirLimbs) {
  for (std::uint64_t seed : {41u, 42u, 43u}) {
    Scene s = clothed_person(seed);
    const CameraModel camera = CameraModel::kinect_v2(512, 424);
    const PersonView view{s.depth.mm.data(), s.owner.data(), 512, 424, camera.fx, camera.fy, 1};
    std::vector<JointGuess> joints = voted_near(s.truth);
    place_joints_inside_limbs(joints, view, camera);
    // The limbs the sensor sees across (the near arm and leg, standing at rest): from 5 cm too
    // near to within 2.5 cm of the truth's depth (about 1 cm measured).
    int moved = 0;
    for (int j : {sim::kElbowLeft, sim::kElbowRight, sim::kWristLeft, sim::kWristRight,
                  sim::kKneeLeft, sim::kKneeRight}) {
      const double error =
          joints[static_cast<std::size_t>(j)].position.z() - s.truth.position(2, j);
      if (error < -0.045) continue;  // not measured: the forest's depth kept
      ++moved;
      EXPECT_LT(std::abs(error), 0.025)
          << kinect_v2_layout().joints[static_cast<std::size_t>(j)] << ", seed " << seed;
    }
    EXPECT_GE(moved, 2) << "seed " << seed;
    // Only the depth along each joint's ray changes: the joint stays on its pixel.
    const std::vector<JointGuess> before = voted_near(s.truth);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const Eigen::Vector3f a = joints[j].position.normalized();
      const Eigen::Vector3f b = before[j].position.normalized();
      EXPECT_LT((a - b).norm(), 1e-5) << kinect_v2_layout().joints[j];
    }
  }
}

TEST(LimbDepth, AJointTheDepthDoesNotShowKeepsTheForestsDepth) {
  Scene s = clothed_person(44);
  const CameraModel camera = CameraModel::kinect_v2(512, 424);
  const PersonView view{s.depth.mm.data(), s.owner.data(), 512, 424, camera.fx, camera.fy, 1};
  std::vector<JointGuess> joints = voted_near(s.truth);
  for (JointGuess& joint : joints) joint.seen = 0;
  const std::vector<JointGuess> before = joints;
  place_joints_inside_limbs(joints, view, camera);
  for (std::size_t j = 0; j < joints.size(); ++j)
    EXPECT_EQ(joints[j].position, before[j].position) << kinect_v2_layout().joints[j];
}

}  // namespace
}  // namespace pairlab::tracker
