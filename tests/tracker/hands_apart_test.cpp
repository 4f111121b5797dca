// Two persons' hands are never reported nearer than their flesh allows (tracker/hands_apart.h).
#include "tracker/hands_apart.h"

#include <gtest/gtest.h>

#include "sim/body.h"
#include "sim/body_model.h"
#include "tests/tracker/tracker_support.h"
#include "tracker/evaluation.h"

namespace pairlab::tracker {
namespace {

// A and B at rest, B moved so that its left hand is `gap` metres from A's right hand along +x
// (its other hand then 40 cm away).
std::vector<TrackedBody> hands_met(float gap) {
  TrackedBody a = testing::standing_person();
  TrackedBody b = testing::standing_person();
  const Eigen::Vector3f to = a.pose.position.col(sim::kHandRight) + Eigen::Vector3f(gap, 0, 0) -
                             b.pose.position.col(sim::kHandLeft);
  b.pose.position.colwise() += to;
  return {a, b};
}

Eigen::Vector3f at(const std::vector<TrackedBody>& bodies, std::size_t person, int j) {
  return bodies[person].pose.position.col(j);
}

TEST(HandsApart, TwoHandsMergedInTheDepthArePartedToWhatTheirFleshAllows) {
  std::vector<TrackedBody> bodies = hands_met(0.01f);
  const std::vector<TrackedBody> before = bodies;
  keep_hands_apart(bodies);
  EXPECT_NEAR((at(bodies, 1, sim::kHandLeft) - at(bodies, 0, sim::kHandRight)).norm(), kHandsApartM,
              1e-5f);
  // Each by half, along the line between them: where they met stays where it was.
  EXPECT_TRUE((at(bodies, 1, sim::kHandLeft) + at(bodies, 0, sim::kHandRight))
                  .isApprox(at(before, 1, sim::kHandLeft) + at(before, 0, sim::kHandRight), 1e-5f));
  // The tip and thumb go with their hand.
  const Eigen::Vector3f moved = at(bodies, 0, sim::kHandRight) - at(before, 0, sim::kHandRight);
  EXPECT_GT(moved.norm(), 0.007f);
  for (int j : {sim::kHandTipRight, sim::kThumbRight})
    EXPECT_TRUE((at(bodies, 0, j) - at(before, 0, j)).isApprox(moved, 1e-5f)) << j;
  EXPECT_EQ(at(bodies, 0, sim::kWristRight), at(before, 0, sim::kWristRight));
  EXPECT_EQ(bodies[0].pose.state, before[0].pose.state);
}

TEST(HandsApart, HandsFartherApartOrNotReportedAreLeftWhereTheyWere) {
  std::vector<TrackedBody> apart = hands_met(0.04f);
  const std::vector<TrackedBody> before = apart;
  keep_hands_apart(apart);
  EXPECT_EQ(apart[0].pose.position, before[0].pose.position);
  EXPECT_EQ(apart[1].pose.position, before[1].pose.position);

  std::vector<TrackedBody> unseen = hands_met(0.01f);
  unseen[1].pose.state[sim::kHandLeft] = JointState::NotTracked;
  const std::vector<TrackedBody> unseen_before = unseen;
  keep_hands_apart(unseen);
  EXPECT_EQ(unseen[0].pose.position, unseen_before[0].pose.position);
  EXPECT_EQ(unseen[1].pose.position, unseen_before[1].pose.position);
}

TEST(HandsApart, OnePersonsOwnHandsAreNotParted) {
  // Hands clasped in front of the body are one person's: no flesh of another between them.
  std::vector<TrackedBody> one{testing::standing_person()};
  one[0].pose.position.col(sim::kHandLeft) =
      one[0].pose.position.col(sim::kHandRight) + Eigen::Vector3f(0.005f, 0, 0);
  const std::vector<TrackedBody> before = one;
  keep_hands_apart(one);
  EXPECT_EQ(one[0].pose.position, before[0].pose.position);
}

// Take 1 of the evaluation's takes of seed 43, tracked from 10 frames before its contact to 10
// after, while the fists stay together and their pixels merge: without the parting its hands came
// to 1.3 cm (those of seed 1000's first five takes to 3.9 cm at the nearest).
TEST(HandsApart, ThroughATrackedContactTheFistsAreNeverNearerThanTheirFlesh) {
  const sim::TakeScenario scenario = evaluation_scenario(43, 1);
  const sim::SimulatedTake take = sim::simulate_take(scenario);
  DepthTracker tracker = testing::built_tracker();
  const CameraModel camera = CameraModel::kinect_v2(512, 424);
  sim::DepthScene scene;
  scene.sensor_height_m = scenario.sensor_height_m;
  float nearest = 1e9f;
  for (int f = take.contact_frame - 10; f <= take.contact_frame + 10; ++f) {
    const Frame& truth = take.truth[static_cast<std::size_t>(f)];
    DepthImage depth;
    depth.width = 512;
    depth.height = 424;
    sim::render_bodies(sim::BodyModel::Clothed, sim::DepthIntrinsics{}, scene,
                       {{&truth.a, scenario.a.seed + 101}, {&truth.b, scenario.b.seed + 102}},
                       depth.mm);
    add_depth_noise(depth, static_cast<std::uint64_t>(f));
    const std::vector<TrackedBody> bodies = tracker.track(depth, camera);
    ASSERT_EQ(bodies.size(), 2u) << f;
    for (int ha : {sim::kHandLeft, sim::kHandRight})
      for (int hb : {sim::kHandLeft, sim::kHandRight})
        if (bodies[0].pose.known(ha) && bodies[1].pose.known(hb))
          nearest = std::min(nearest, (at(bodies, 0, ha) - at(bodies, 1, hb)).norm());
  }
  EXPECT_GE(nearest, kHandsApartM - 1e-4f);
}

}  // namespace
}  // namespace pairlab::tracker
