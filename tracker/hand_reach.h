// A hand never nearer its elbow than its forearm is long. A fist half behind the partner's
// shows only its near side and its forearm, so its votes' centre lies back toward the elbow:
// in the depth-only session it stopped 10-30 cm short of the partner's fist while Tracked. A
// real tracker keeps its skeleton's lengths: the person's trunk is measured over the first
// frames the depth shows it, the forearm and hand follow from it at the stature's ratios, and
// a hand nearer its elbow than that is put out along its forearm to it (docs/tracker.md,
// step 9).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "tracker/depth_tracker.h"

namespace pairlab::tracker {

class HandReach {
 public:
  // Measures the trunk from `body` while too few frames were seen, then puts out the hands of
  // its arms in view (shoulder and elbow Tracked).
  void put_out(TrackedBody& body);
  // The same for an arm whose shoulder the depth does not show and whose elbow it does (the far
  // arm reaching out from behind the trunk), along the hand's own forearm only: after the
  // elbows voted on the trunk were reported NotTracked (tracker/misplaced_hands.h), as one of
  // them gave its hand a wrong direction.
  void put_out_under_hidden_shoulders(TrackedBody& body);
  // The person's trunk (SpineBase to SpineShoulder) once measured, else 0.
  float trunk_m() const { return trunk_; }

 private:
  void put_out_arm(TrackedBody& body, std::size_t arm, bool in_view);

  std::vector<float> trunk_samples_;
  float trunk_ = 0;  // their median, once enough were seen
  std::array<Eigen::Vector3f, 2> direction_ = {Eigen::Vector3f::Zero(),
                                               Eigen::Vector3f::Zero()};  // per arm, last forearm
};

}  // namespace pairlab::tracker
