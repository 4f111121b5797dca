#include "trainer/contact_frame.h"

namespace pairlab::trainer {

int clip_contact_frame(const Layout& layout, const Clip& clip, const std::vector<Pose>& partner) {
  return contact_frame(layout, clip.input, partner, clip.input_hand, clip.target_hand);
}

std::vector<int> partner_hand_joints(const Layout& layout, const Clip& clip) {
  if (clip.target_hand == Hand::Both) return {layout.hand_left, layout.hand_right};
  return {clip.target_hand == Hand::Left ? layout.hand_left : layout.hand_right};
}

}  // namespace pairlab::trainer
