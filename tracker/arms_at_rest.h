// An arm the depth does not show, at the rest of the arm it shows. Seen from the side, a
// person's far arm hangs behind its own trunk for most of a take: in the depth-only session its
// shoulder was NotTracked in 97 % of the frames, its elbow in 82 %, its hand in 84-89 %. A
// session then has no far arm for most of a take: a model trained on it learns little of that
// arm as a target and holds it, as an input, where it was last seen. A real tracker reports such
// an arm Inferred, where a body would have it. The protocol's persons stand at rest with their
// arms hanging, and a body is nearly symmetric: the arm the depth shows, each time it hangs,
// says how this person's arms hang (in the person's own frame: ahead, up, outward), and the
// arm it does not show is placed so, Inferred at a low confidence. A forearm hidden a moment
// below an elbow the depth shows (the far fist behind the partner's at the contact) keeps the
// direction it was last seen in for half a second (docs/tracker.md, step 11).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "tracker/depth_tracker.h"

namespace pairlab::tracker {

class ArmsAtRest {
 public:
  // The arm joints of `body` (the person's own sides) that are NotTracked, placed where the
  // person's arm at rest has them from their parents, Inferred. `facing`: where the person
  // faces, level; `up`: the floor's normal; `trunk_m`: the person's trunk (SpineBase to
  // SpineShoulder) once measured, else 0 (this frame's is then used where the depth shows it).
  // Learns the rest first from an arm the depth shows hanging in this frame. Called once per
  // frame: a forearm's hold is counted in frames.
  // `partner_hands`: the other person's hands the depth shows (last frame's): one within this
  // person's reach says the two may touch, and no arm is put at rest then.
  void place_unseen(TrackedBody& body, const Eigen::Vector3f& facing, const Eigen::Vector3f& up,
                    float trunk_m, const std::vector<Eigen::Vector3f>& partner_hands = {});

  // Per arm joint (shoulder, elbow, wrist, hand, tip, thumb), the direction from its parent at
  // rest in the person's frame (x ahead, y up, z outward): measured, or a relaxed stance's.
  Eigen::Vector3f rest_direction(int arm_joint) const;

 private:
  // Per arm, whether the depth shows it hanging in this frame.
  std::array<bool, 2> learn(const TrackedBody& body, const Eigen::Matrix3f& frame_of_left,
                            const Eigen::Matrix3f& frame_of_right);

  static constexpr std::size_t kArmJoints = 6;
  // Per arm, its forearm as last seen: per arm joint from the wrist on, its direction from its
  // parent in the person's frame, and the frames since.
  struct Forearm {
    std::array<Eigen::Vector3f, kArmJoints> direction;
    std::array<bool, kArmJoints> seen = {};
    int frames_since = 1 << 20;
  };
  std::array<Forearm, 2> forearms_;
  std::array<int, 2> frames_since_raised_ = {1 << 20, 1 << 20};
  std::array<std::vector<Eigen::Vector3f>, kArmJoints> samples_;  // the last frames' directions
  std::array<Eigen::Vector3f, kArmJoints> rest_;                  // their medians
  std::array<bool, kArmJoints> measured_ = {};
};

}  // namespace pairlab::tracker
