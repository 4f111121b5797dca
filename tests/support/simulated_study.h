// A small real study of simulated fist bumps for the tests that need a study file with takes:
// the performer simulator's takes among four participants, each with the simulator's
// ground-truth annotation, and a 3:1 stratified split named "main".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dataset/split.h"
#include "dataset/study.h"
#include "sim/performer.h"

namespace pairlab::test_support {

inline void add_simulated_takes(Study& study, int takes, std::uint64_t seed) {
  std::vector<Participant> people;
  for (int k = 0; k < 4; ++k) {
    Participant p;
    p.code = "P0" + std::to_string(k + 1);
    p.height_m = 1.6 + 0.06 * k;
    p.id = study.add_participant(p);
    people.push_back(p);
  }
  const auto hands = HandCombination::all();
  for (int k = 0; k < takes; ++k) {
    const auto& a = people[k % 4];
    const auto& b = people[(k + 1) % 4];
    const auto simulated =
        sim::simulate_cell(a, b, hands[k % 5], static_cast<Height>(k % 3), 1 + k / 15, seed);
    Take t;
    t.key = "T" + std::to_string(k);
    t.participant_a = a.id;
    t.participant_b = b.id;
    t.hands = simulated.hands;
    t.height = simulated.height;
    t.source = TakeSource::Virtual;
    t.status = TakeStatus::Complete;
    const Id id = study.add_take(t, simulated.frames);
    Annotation truth = sim::truth_annotation(simulated);
    truth.take_id = id;
    study.add_annotation(truth, /*allow_reserved=*/true);
  }
  write_split(study, SplitOptions{"main", SplitKind::Stratified, 1, 0.25});
}

}  // namespace pairlab::test_support
