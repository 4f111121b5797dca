// How well a tracker file does against the simulator's truth (`pairlab tracker evaluate`): takes
// of simulated pairs the tracker never saw (their own seed), rendered with a body model, through
// the depth noise, tracked frame by frame as a session would.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/performer.h"
#include "tracker/depth_tracker.h"

namespace pairlab::tracker {

struct EvaluationOptions {
  // body_models(): the clothed body the tracker never trained on (sim/surface_body.h), or the
  // capsules it trained on.
  std::string body_model = "clothed";
  int takes = 4;
  std::uint64_t seed = 1000;
  int frame_step = 1;  // every frame; 2 tracks every second one (faster, less precise fps)
};

struct Evaluation {
  double mean_joint_error_m = 0;  // over joints reported Tracked, of correctly assigned bodies
  double hands_at_contact_m = 0;  // the contact hands at each take's contact frame
  double persons_assigned = 0;    // share of frames with both persons found under their ids
  double fps = 0;                 // frames tracked per second of track() time (one thread)
  double tracked_share = 0;       // share of joints reported Tracked
  int frames = 0;
  // Per kinect_v2 joint: the mean error while reported Tracked (NaN if never) and the share of
  // frames it was reported Tracked, of correctly assigned bodies.
  std::vector<double> joint_error_m;
  std::vector<double> joint_tracked;
  // Per joint, the mean signed error of its depth while Tracked (negative: nearer the sensor
  // than the truth), NaN if never: a bias the mean error hides.
  std::vector<double> joint_depth_bias_m;
  std::string line() const;  // "mean joint error X cm, hands at contact Y cm, ..."
};

// Take `take` (0, 1, ...) of an evaluation with `seed`: its performers, hands, placement and
// sensor, as `evaluate` simulates it (the tests track single frames of the same takes).
sim::TakeScenario evaluation_scenario(std::uint64_t seed, int take);

// The body models a take can be rendered with: "clothed" (the default), "capsules".
std::vector<std::string> body_models();

// Throws RefusedInput naming an unknown body model or a count out of range.
Evaluation evaluate(DepthTracker& tracker, const EvaluationOptions& options,
                    const std::function<void(const std::string&)>& progress = {});

}  // namespace pairlab::tracker
