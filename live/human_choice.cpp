#include "live/human_choice.h"

namespace pairlab::live {

HumanPicker::HumanPicker(int joints, HumanChoice choice) : joints_(joints), choice_(choice) {}

ChosenPeople HumanPicker::pick(const capture::CapturedFrame& frame) {
  if (frame.bodies.size() >= 2) seen_two_ = true;
  const capture::PairedFrame& paired = frame.paired;
  ChosenPeople out;
  out.human = Pose(joints_);
  if (choice_.body_id >= 0) {
    for (const auto& body : frame.bodies) {
      if (body.id == choice_.body_id) {
        out.human = body.pose;
        out.human_body = body.id;
      }
    }
    if (paired.body_b >= 0 && paired.body_b != choice_.body_id) {
      out.partner = paired.frame.b;
    } else if (paired.body_a >= 0 && paired.body_a != choice_.body_id) {
      out.partner = paired.frame.a;
    }
    return out;
  }
  if (paired.body_a >= 0) {
    out.human = paired.frame.a;
    out.human_body = paired.body_a;
    if (paired.body_b >= 0) out.partner = paired.frame.b;
  } else if (!seen_two_ && frame.bodies.size() == 1) {
    // Pair assignment may have put the lone body on B's side; alone, it is the human.
    out.human = frame.bodies.front().pose;
    out.human_body = frame.bodies.front().id;
  }
  return out;
}

}  // namespace pairlab::live
