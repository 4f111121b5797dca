// Which tracked body is the human the live partner answers. The normal scene has one body in
// view (the robot or the screen playing B is not tracked); then that body is the human. With
// two, the human is pair assignment's person A (the side the pairing options give), or the
// body with a chosen tracker id. Once a second body has been seen the scene counts as a pair,
// so the partner left alone in view is never taken for the human.
#pragma once

#include <optional>

#include "capture/frame_sink.h"
#include "dataset/pose.h"

namespace pairlab::live {

struct HumanChoice {
  int body_id = -1;  // the tracker's body id of the human; -1: by side (person A)
};

struct ChosenPeople {
  Pose human;  // [3 x joints] metres, camera space; all NotTracked when the human is not in view
  int human_body = -1;          // the tracker's id, -1 when not in view
  std::optional<Pose> partner;  // the other person of the pair, when tracked
};

class HumanPicker {
 public:
  HumanPicker(int joints, HumanChoice choice);
  ChosenPeople pick(const capture::CapturedFrame& frame);

 private:
  int joints_;
  HumanChoice choice_;
  bool seen_two_ = false;
};

}  // namespace pairlab::live
