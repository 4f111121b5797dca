// The tracker on rendered depth of two simulated persons: both found, each keeping its id through
// the fist bump where they touch, their joints where the truth has them, and what the depth does
// not show not reported as Tracked.
#include <gtest/gtest.h>

#include <map>

#include "dataset/errors.h"
#include "dataset/layout.h"
#include "sim/kinect_v1.h"
#include "tests/tracker/tracker_support.h"

namespace pairlab::tracker {
namespace {

using testing::built_tracker;
using testing::depth_of;
using testing::fist_bump;

const CameraModel kCamera = CameraModel::kinect_v2(512, 424);

int nearest_person(const TrackedBody& body, const Frame& truth) {
  const auto c = body_centre(body.pose);
  const Eigen::Vector3f a = truth.a.position.col(sim::kSpineMid);
  const Eigen::Vector3f b = truth.b.position.col(sim::kSpineMid);
  return (*c - a).norm() <= (*c - b).norm() ? 0 : 1;
}

TEST(DepthTracker, TwoPersonsKeepTheirIdsThroughTheFistBump) {
  DepthTracker tracker = built_tracker();
  const sim::SimulatedTake take = fist_bump(21);
  std::map<int, int> person_of_id;
  int contact_frames_checked = 0;
  for (std::size_t f = 0; f < take.truth.size(); ++f) {
    const Frame& truth = take.truth[f];
    const auto bodies = tracker.track(depth_of(truth, f), kCamera);
    ASSERT_EQ(bodies.size(), 2u) << "frame " << f;
    for (const TrackedBody& body : bodies) {
      ASSERT_EQ(body.pose.joint_count(), 25);
      ASSERT_EQ(body.confidence.size(), 25u);
      const int p = nearest_person(body, truth);
      const auto [it, inserted] = person_of_id.emplace(body.id, p);
      EXPECT_EQ(it->second, p) << "frame " << f << ": id " << body.id << " changed person";
      (void)inserted;
    }
    EXPECT_NE(nearest_person(bodies[0], truth), nearest_person(bodies[1], truth)) << "frame " << f;
    // Where the hands meet the two are one piece of depth: the split must still hold.
    if (std::abs(static_cast<int>(f) - take.contact_frame) <= 3) ++contact_frames_checked;
  }
  EXPECT_EQ(person_of_id.size(), 2u) << "an id was lost and a new one given";
  EXPECT_EQ(contact_frames_checked, 7);
}

TEST(DepthTracker, ResetStartsNewIds) {
  DepthTracker tracker = built_tracker();
  const sim::SimulatedTake take = fist_bump(22);
  const auto first = tracker.track(depth_of(take.truth[0], 1), kCamera);
  tracker.reset();
  const auto again = tracker.track(depth_of(take.truth[0], 1), kCamera);
  ASSERT_EQ(first.size(), 2u);
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(first[0].id, again[0].id) << "a fresh tracker numbers from the start again";
}

// The first frames of a fist bump, where both persons stand with their arms hanging before
// anyone moves, through `camera`: every joint reported Tracked within 12 cm of the truth, the
// mean within 6 cm.
void expect_rest_pose_found(const CameraModel& camera, const sim::DepthIntrinsics& intrinsics,
                            const sim::DepthScene& scene) {
  DepthTracker tracker = built_tracker();
  const sim::SimulatedTake take = fist_bump(23);
  std::vector<TrackedBody> bodies;
  for (int f = 0; f < 5; ++f) {
    DepthImage depth;
    depth.width = intrinsics.width;
    depth.height = intrinsics.height;
    sim::render_depth(intrinsics, scene, {&take.truth[f].a, &take.truth[f].b}, depth.mm);
    add_depth_noise(depth, static_cast<std::uint64_t>(f));
    bodies = tracker.track(depth, camera);
  }
  const Frame& truth = take.truth[4];
  ASSERT_EQ(bodies.size(), 2u);
  const Layout& layout = kinect_v2_layout();
  for (const TrackedBody& body : bodies) {
    const Pose& person = nearest_person(body, truth) == 0 ? truth.a : truth.b;
    double sum = 0;
    int tracked = 0;
    for (int j = 0; j < 25; ++j) {
      if (body.pose.state[j] != JointState::Tracked) continue;
      const double e = (body.pose.position.col(j) - person.position.col(j)).norm();
      EXPECT_LT(e, 0.12) << layout.joints[j] << " of body " << body.id;
      sum += e;
      ++tracked;
    }
    ASSERT_GE(tracked, 15) << "most of a person standing in full view is Tracked";
    EXPECT_LT(sum / tracked, 0.06);
    for (int j : {sim::kHead, sim::kSpineMid, sim::kSpineBase, sim::kNeck})
      EXPECT_EQ(body.pose.state[j], JointState::Tracked) << layout.joints[j];
  }
}

TEST(DepthTracker, JointsOfTheRestPoseAreWhereTheTruthHasThem) {
  expect_rest_pose_found(kCamera, sim::DepthIntrinsics{}, sim::DepthScene{});
}

// A Kinect v1's 640x480 at 580 px is not a Kinect v2's image scaled: the tracker works in the
// camera the image says it came from (DepthImage::fx, camera_of).
TEST(DepthTracker, JointsSeenThroughAKinectV1sCameraAreWhereTheTruthHasThem) {
  const sim::DepthIntrinsics v1 = sim::kinect_v1_intrinsics();
  DepthImage said;
  said.width = v1.width;
  said.height = v1.height;
  said.fx = v1.fx;
  said.fy = v1.fy;
  const CameraModel camera = camera_of(said);
  EXPECT_DOUBLE_EQ(camera.fx, 580.0);
  expect_rest_pose_found(camera, v1, sim::kinect_v1_scene());
}

// The third frame of `take` tracked, both persons standing with their arms hanging.
std::vector<TrackedBody> standing_at_rest(const sim::SimulatedTake& take) {
  DepthTracker tracker = built_tracker();
  std::vector<TrackedBody> bodies;
  for (int f = 0; f < 3; ++f) bodies = tracker.track(depth_of(take.truth[f], f), kCamera);
  return bodies;
}

TEST(DepthTracker, JointsTheDepthDoesNotShowAreNotReportedAsTracked) {
  // Seen from the side, each person's far arm hangs behind its own trunk: the sensor sees the
  // trunk 30 cm or more in front of the far elbow and wrist. Those joints may be Inferred (or
  // NotTracked), never Tracked.
  const sim::SimulatedTake take = fist_bump(24);
  const std::vector<TrackedBody> bodies = standing_at_rest(take);
  const Frame& truth = take.truth[2];
  std::vector<std::uint16_t> clean;
  sim::render_depth(sim::DepthIntrinsics{}, sim::DepthScene{}, {&truth.a, &truth.b}, clean);
  const sim::DepthIntrinsics k;
  ASSERT_EQ(bodies.size(), 2u);
  int hidden = 0;
  for (const TrackedBody& body : bodies) {
    const Pose& person = nearest_person(body, truth) == 0 ? truth.a : truth.b;
    for (int j = 0; j < 25; ++j) {
      const Eigen::Vector3d p = person.position.col(j).cast<double>();
      const Eigen::Vector2d px = k.project(p);
      const int u = static_cast<int>(std::lround(px.x())),
                v = static_cast<int>(std::lround(px.y()));
      if (u < 0 || v < 0 || u >= k.width || v >= k.height) continue;
      const std::uint16_t mm = clean[static_cast<std::size_t>(v) * k.width + u];
      if (mm == 0 || mm * 0.001 > p.z() - 0.3) continue;  // shown, or only behind its own flesh
      ++hidden;
      EXPECT_NE(body.pose.state[j], JointState::Tracked)
          << kinect_v2_layout().joints[j] << " of body " << body.id << " is hidden "
          << p.z() - mm * 0.001 << " m behind what the sensor sees";
      if (body.pose.state[j] == JointState::NotTracked) {
        EXPECT_EQ(body.confidence[j], 0.0f);
      }
    }
  }
  EXPECT_GE(hidden, 2) << "the scene must hide some joints for this test to mean anything";
}

TEST(DepthTracker, AnArmTheDepthDoesNotShowIsInferredWhereItHangs) {
  // The far arm hangs behind its own trunk: its votes come from the trunk and the near arm, and
  // a joint placed by them was 20-32 cm off in the depth-only session. It is placed instead
  // where the near arm hangs, mirrored, and said to be Inferred with little confidence: every
  // arm joint reported is near the truth.
  const sim::SimulatedTake take = fist_bump(24);
  const std::vector<TrackedBody> bodies = standing_at_rest(take);
  const Frame& truth = take.truth[2];
  ASSERT_EQ(bodies.size(), 2u);
  const Layout& layout = kinect_v2_layout();
  int at_rest = 0;
  for (const TrackedBody& body : bodies) {
    const Pose& person = nearest_person(body, truth) == 0 ? truth.a : truth.b;
    for (int j : {sim::kShoulderLeft, sim::kElbowLeft, sim::kWristLeft, sim::kHandLeft,
                  sim::kShoulderRight, sim::kElbowRight, sim::kWristRight, sim::kHandRight}) {
      ASSERT_TRUE(body.pose.known(j)) << layout.joints[j] << " of body " << body.id;
      EXPECT_LT((body.pose.position.col(j) - person.position.col(j)).norm(), 0.12)
          << layout.joints[j] << " of body " << body.id;
      if (body.pose.state[j] != JointState::Inferred) continue;
      ++at_rest;
      EXPECT_GT(body.confidence[j], 0.0f);
      EXPECT_LT(body.confidence[j], 0.5f) << layout.joints[j] << " of body " << body.id;
    }
  }
  EXPECT_GE(at_rest, 1) << "the far arms must hide a joint for this test to mean anything";
}

TEST(DepthTracker, AnImageOfAnotherSizeThanTheCameraIsRefused) {
  DepthTracker tracker = built_tracker();
  DepthImage depth;
  depth.width = 640;
  depth.height = 480;
  depth.mm.assign(640 * 480, 0);
  EXPECT_THROW(tracker.track(depth, kCamera), InternalError);
}

TEST(DepthTracker, AnEmptyRoomHasNobody) {
  DepthTracker tracker = built_tracker();
  DepthImage depth;
  depth.width = 512;
  depth.height = 424;
  sim::render_depth(sim::DepthIntrinsics{}, sim::DepthScene{}, {}, depth.mm);
  add_depth_noise(depth, 5);
  EXPECT_TRUE(tracker.track(depth, kCamera).empty());
}

}  // namespace
}  // namespace pairlab::tracker
