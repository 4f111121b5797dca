// A hand never nearer its elbow than its forearm is long. A fist half behind the partner's
// shows only its near side and its forearm, so its votes' centre lies back toward the elbow:
// in the depth-only session it stopped 10-30 cm short of the partner's fist while Tracked. A
// real tracker keeps its skeleton's lengths: the elbow-to-hand length is learnt per person
// from the first frames the depth shows the arm and hand, and a hand nearer its elbow than
// that is put out along its forearm to it (docs/tracker.md, step 9).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "tracker/depth_tracker.h"

namespace pairlab::tracker {

class HandReach {
 public:
  // Learns the lengths from `body` while too few frames were seen, then puts its hands out.
  void put_out(TrackedBody& body);

 private:
  struct PerArm {
    std::vector<float> hand_samples, wrist_samples;       // elbow to hand, elbow to wrist
    float hand = 0, wrist = 0;                            // their medians, once enough were seen
    Eigen::Vector3f direction = Eigen::Vector3f::Zero();  // the last forearm seen long enough
  };
  std::array<PerArm, 2> arms_;
};

}  // namespace pairlab::tracker
