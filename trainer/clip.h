// A clip: one take as the trainer sees it, the input person's poses beside the target's, with
// the hands the metrics use and the condition for the breakdown.
#pragma once

#include <string>
#include <vector>

#include "dataset/pose.h"
#include "dataset/types.h"

namespace pairlab::trainer {

struct Clip {
  Id take_id = 0;
  std::string take_key;
  std::vector<Pose> input;         // x: person A (or B with swapped roles)
  std::vector<Pose> target;        // y: the partner the model learns to generate
  Hand input_hand = Hand::Right;   // the hand x bumps with, from the annotation
  Hand target_hand = Hand::Right;  // the hand y bumps with
  HandCombination hands;           // condition as recorded (first letter: A)
  Height height = Height::Middle;
  // Who performs x and y (0 when unknown): validation holds back whole participants.
  Id input_participant = 0, target_participant = 0;
  int frames() const { return static_cast<int>(input.size()); }
};

}  // namespace pairlab::trainer
