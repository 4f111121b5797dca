// A never-ending performance for the virtual Kinect: the pair fist-bumps again and again,
// cycling through the 15 conditions (RR..BB x high, middle, low; repetition 1, 2, ... per
// cycle), each take's idle periods joining it to the next. Frames are numbered and timed from
// the stream's start. The pair keeps one placement and one sway for the whole stream, so the
// motion is continuous from take to take (the takes are therefore not identical to
// simulate_cell's, which draws a placement per take).
#pragma once

#include <cstdint>

#include "sim/performer.h"

namespace pairlab::sim {

struct StreamCondition {
  HandCombination hands;
  Height height = Height::Middle;
  int repetition = 1;
};

class PerformerStream {
 public:
  PerformerStream(Participant a, Participant b, std::uint64_t study_seed, NoiseModel noise = {},
                  double fps = 30.0);

  // The sensor's next frame (index and time_s count from the stream's start).
  Frame next();
  // The noise-free frame matching the last `next()`.
  const Frame& truth() const { return truth_; }
  // The take the last frame belongs to, the frame's index in it, and the take's condition.
  const SimulatedTake& current_take() const { return take_; }
  int frame_in_take() const { return in_take_ - 1; }
  const StreamCondition& condition() const { return condition_; }
  long long frames_emitted() const { return emitted_; }
  int takes_started() const { return takes_; }
  // The two persons' bodies (0 = A, 1 = B), constant for the stream.
  const Body& body(int who) const { return who == 0 ? body_a_ : body_b_; }

 private:
  void start_take();

  Participant a_, b_;
  Body body_a_, body_b_;
  std::uint64_t study_seed_;
  NoiseModel noise_;
  double fps_;
  Placement placement_;
  SimulatedTake take_;
  StreamCondition condition_;
  Frame truth_;
  int in_take_ = 0;
  int takes_ = 0;
  long long emitted_ = 0;
};

}  // namespace pairlab::sim
