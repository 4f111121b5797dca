// The contact frame: the frame where the two persons' named hands are closest. One definition
// for the simulator's ground truth (sim/performer.cpp), the annotation suggestion
// (annotate/suggest.cpp, on its cleaned distances) and the metrics (trainer/contact_frame.cpp),
// so a take's truth, its suggestion and a model's score speak of the same frame
// (docs/decisions/2026-12-24-one-contact-frame.md).
//
// The named hands' distance in a frame is the mean distance of the hand pairs that meet:
//   one hand each:            that pair;
//   both hands each:          the facing pairs, A's left with B's right and A's right with B's
//                             left (fists meet as in a mirror);
//   both hands against one:   that hand with each of the other person's hands.
// It is known only where every pair it uses is known: a mean over fewer pairs would be a
// different distance, and its minimum a false contact.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "dataset/layout.h"
#include "dataset/pose.h"
#include "dataset/types.h"

namespace pairlab {

// A hand of the first person and a hand of the second (Left or Right, never Both).
struct MeetingHands {
  Hand a = Hand::Right;
  Hand b = Hand::Right;
};

// The pairs whose mean distance is the named hands' distance (above); symmetric: swapping the
// persons swaps each pair.
std::vector<MeetingHands> meeting_hands(Hand a, Hand b);

// The named hands' distance from `pair_distance(Hand of a, Hand of b)` (NaN where unknown).
template <class PairDistance>
double named_hands_distance(Hand a, Hand b, PairDistance&& pair_distance) {
  const std::vector<MeetingHands> pairs = meeting_hands(a, b);
  double sum = 0.0;
  for (const MeetingHands& m : pairs) {
    const double d = pair_distance(m.a, m.b);
    if (!std::isfinite(d)) return std::numeric_limits<double>::quiet_NaN();
    sum += d;
  }
  return sum / static_cast<double>(pairs.size());
}

// The same between two poses of `layout` (its hand_left and hand_right joints).
double named_hands_distance(const Layout& layout, const Pose& a, const Pose& b, Hand hand_a,
                            Hand hand_b);

// The contact frame of a distance series: the index of its minimum (the first of equal ones),
// NaN skipped, searched within [from, to]; -1 when no value there is known.
int contact_frame(const std::vector<double>& named_distance, int from = 0,
                  int to = std::numeric_limits<int>::max());

// The contact frame of two persons' poses, frame by frame (the shorter length counts).
int contact_frame(const Layout& layout, const std::vector<Pose>& a, const std::vector<Pose>& b,
                  Hand hand_a, Hand hand_b);

}  // namespace pairlab
