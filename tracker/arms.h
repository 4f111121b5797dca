// The two arms of the kinect_v2 layout as the tracker's clean-up walks them, and whether the
// depth shows an arm (its shoulder and elbow Tracked), which the rules on hands depend on.
#pragma once

#include <array>

#include "dataset/body_frame.h"
#include "sim/body.h"

namespace pairlab::tracker {

struct Arm {
  int shoulder, elbow;
  std::array<int, 4> end;  // wrist, hand, tip, thumb
};
inline constexpr std::array<Arm, 2> kArms = {
    Arm{sim::kShoulderLeft,
        sim::kElbowLeft,
        {sim::kWristLeft, sim::kHandLeft, sim::kHandTipLeft, sim::kThumbLeft}},
    Arm{sim::kShoulderRight,
        sim::kElbowRight,
        {sim::kWristRight, sim::kHandRight, sim::kHandTipRight, sim::kThumbRight}}};

inline bool arm_in_view(const Pose& pose, const Arm& arm) {
  return pose.state[static_cast<std::size_t>(arm.shoulder)] == JointState::Tracked &&
         pose.state[static_cast<std::size_t>(arm.elbow)] == JointState::Tracked;
}

}  // namespace pairlab::tracker
