// Simulated fist-bump clips for the trainer's tests (the performer simulator, not a mock).
#pragma once

#include <vector>

#include "sim/performer.h"
#include "trainer/clip.h"
#include "trainer/pretrain.h"

namespace pairlab::trainer::testing {

inline Clip clip_of(const sim::SimulatedTake& take, const std::string& key) {
  return simulated_clip(take, key);
}

// `count` clips over the 15 conditions and a few participants, deterministic.
inline std::vector<Clip> simulated_clips(int count, std::uint64_t seed = 7) {
  std::vector<Clip> clips;
  std::vector<Participant> people;
  for (int k = 0; k < 4; ++k) {
    Participant p;
    p.code = "P0" + std::to_string(k);
    p.height_m = 1.6 + 0.07 * k;
    people.push_back(p);
  }
  const auto hands = HandCombination::all();
  for (int k = 0; k < count; ++k) {
    const auto& a = people[k % 4];
    const auto& b = people[(k + 1) % 4];
    const auto take =
        sim::simulate_cell(a, b, hands[k % 5], static_cast<Height>((k / 5) % 3), 1 + k / 15, seed);
    clips.push_back(clip_of(take, "T" + std::to_string(k)));
  }
  return clips;
}

}  // namespace pairlab::trainer::testing
