#include "tracker/hands_apart.h"

#include <array>

#include "sim/body.h"

namespace pairlab::tracker {
namespace {

struct HandJoints {
  int hand, tip, thumb;
};
constexpr std::array<HandJoints, 2> kHands = {
    HandJoints{sim::kHandLeft, sim::kHandTipLeft, sim::kThumbLeft},
    HandJoints{sim::kHandRight, sim::kHandTipRight, sim::kThumbRight}};

void move_hand(Pose& pose, const HandJoints& h, const Eigen::Vector3f& by) {
  for (int j : {h.hand, h.tip, h.thumb})
    if (pose.known(j)) pose.position.col(j) += by;
}

}  // namespace

void keep_hands_apart(std::vector<TrackedBody>& bodies, float apart_m) {
  for (std::size_t p = 0; p < bodies.size(); ++p) {
    for (std::size_t q = p + 1; q < bodies.size(); ++q) {
      Pose& a = bodies[p].pose;
      Pose& b = bodies[q].pose;
      if (a.joint_count() < sim::kJoints || b.joint_count() < sim::kJoints) continue;
      for (const HandJoints& ha : kHands) {
        for (const HandJoints& hb : kHands) {
          if (!a.known(ha.hand) || !b.known(hb.hand)) continue;
          const Eigen::Vector3f between = b.position.col(hb.hand) - a.position.col(ha.hand);
          const float distance = between.norm();
          // Two hands at one point give no direction to part them in.
          if (distance >= apart_m || distance < 1e-4f) continue;
          const Eigen::Vector3f half = 0.5f * (apart_m - distance) / distance * between;
          move_hand(a, ha, -half);
          move_hand(b, hb, half);
        }
      }
    }
  }
}

}  // namespace pairlab::tracker
