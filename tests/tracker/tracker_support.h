// What the tracker's tests share: the tracker file the build trained (scripts/build-tracker.sh)
// and depth frames of a simulated take, rendered as the evaluation renders them.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "sim/body.h"
#include "sim/body_model.h"
#include "sim/depth_render.h"
#include "sim/performer.h"
#include "tracker/depth_tracker.h"
#include "tracker/evaluation.h"
#include "tracker/training_scene.h"

namespace pairlab::tracker::testing {

inline std::filesystem::path built_tracker_file() {
  const char* build = std::getenv("PAIRLAB_BUILD_DIR");
  return std::filesystem::path(build ? build : ".") / "tracker" / "pairlab.tracker";
}

// The tracker the build trained; the test fails (not skips) when it is missing.
inline DepthTracker built_tracker() {
  const auto path = built_tracker_file();
  if (!std::filesystem::exists(path))
    ADD_FAILURE() << path
                  << " is missing: build the tracker_file target (scripts/build-tracker.sh)";
  return DepthTracker::load(path);
}

inline sim::SimulatedTake fist_bump(std::uint64_t seed, HandCombination hands = {}) {
  sim::TakeScenario scenario;
  scenario.seed = seed;
  scenario.a = sim::make_body(1.78, Handedness::Right, seed + 1);
  scenario.b = sim::make_body(1.64, Handedness::Right, seed + 2);
  scenario.hands = hands;
  sim::Placement placement;
  placement.distance_m = 3.0;
  scenario.placement = placement;
  return sim::simulate_take(scenario);
}

// Frame `index` of the take's truth as a Kinect v2 sees it, with the depth noise.
inline DepthImage depth_of(const Frame& truth, std::uint64_t noise_seed) {
  DepthImage depth;
  depth.width = 512;
  depth.height = 424;
  sim::render_depth(sim::DepthIntrinsics{}, sim::DepthScene{}, {&truth.a, &truth.b}, depth.mm);
  add_depth_noise(depth, noise_seed);
  return depth;
}

// A person of 1.70 m standing at rest as the tracker reports it, every joint Tracked at full
// confidence, in sim::make_body's frame (facing +x, up +y).
inline TrackedBody standing_person() {
  const sim::Body person = sim::make_body(1.70, Handedness::Right, 0);
  TrackedBody body;
  body.pose = Pose(25);
  body.confidence.assign(25, 1.0f);
  for (int j = 0; j < 25; ++j) {
    body.pose.position.col(j) = person.rest[static_cast<std::size_t>(j)].cast<float>();
    body.pose.state[static_cast<std::size_t>(j)] = JointState::Tracked;
  }
  return body;
}

// Take `take` of the default evaluation (`scenario`, the clothed body through the depth noise)
// tracked from `frames_before` frames before its contact up to the contact, as a session would:
// the bodies the tracker reports at the contact frame.
inline std::vector<TrackedBody> tracked_up_to_the_contact(const sim::TakeScenario& scenario,
                                                          const sim::SimulatedTake& take,
                                                          int frames_before) {
  DepthTracker tracker = built_tracker();
  const CameraModel camera = CameraModel::kinect_v2(512, 424);
  sim::DepthScene scene;
  scene.sensor_height_m = scenario.sensor_height_m;
  std::vector<TrackedBody> bodies;
  for (int f = take.contact_frame - frames_before; f <= take.contact_frame; ++f) {
    const Frame& at = take.truth[static_cast<std::size_t>(f)];
    DepthImage depth;
    depth.width = 512;
    depth.height = 424;
    sim::render_bodies(sim::BodyModel::Clothed, sim::DepthIntrinsics{}, scene,
                       {{&at.a, scenario.a.seed + 101}, {&at.b, scenario.b.seed + 102}}, depth.mm);
    add_depth_noise(depth, static_cast<std::uint64_t>(f));
    bodies = tracker.track(depth, camera);
  }
  return bodies;
}

}  // namespace pairlab::tracker::testing
