// Helpers shared by the simulator's tests: a fixed small study and geometry on frames.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/body.h"
#include "sim/performer.h"

namespace pairlab::sim::testing {

inline constexpr std::uint64_t kStudySeed = 20261213;

inline const std::vector<Participant>& study_people() {
  static const std::vector<Participant> people = simulated_participants(22, kStudySeed);
  return people;
}

inline Eigen::Vector3d joint(const Pose& pose, int j) {
  return pose.position.col(j).cast<double>();
}

inline const Pose& person(const Frame& frame, int who) {
  return who == 0 ? frame.a : frame.b;
}

inline int hand_joint(Side side) {
  return side == Side::Left ? kHandLeft : kHandRight;
}

// The (A side, B side) hand pairs a combination brings together.
inline std::vector<std::pair<Side, Side>> contact_pairs(const HandCombination& hands) {
  if (hands.a == Hand::Both) return {{Side::Right, Side::Left}, {Side::Left, Side::Right}};
  auto side = [](Hand h) { return h == Hand::Left ? Side::Left : Side::Right; };
  return {{side(hands.a), side(hands.b)}};
}

inline std::vector<Height> all_heights() {
  return {Height::High, Height::Middle, Height::Low};
}

// Every (pairing, condition) of a small but varied sample of plan cells.
struct Cell {
  int a, b;
  HandCombination hands;
  Height height;
  int repetition;
};
inline std::vector<Cell> sample_cells() {
  std::vector<Cell> cells;
  const int pairs[][2] = {{0, 1}, {2, 5}, {8, 11}, {6, 17}};  // mixed statures and handedness
  for (const auto& pair : pairs) {
    for (const HandCombination& hands : HandCombination::all()) {
      for (Height height : all_heights()) cells.push_back({pair[0], pair[1], hands, height, 1});
    }
  }
  return cells;
}

inline SimulatedTake take_of(const Cell& cell, const NoiseModel& noise = {}) {
  return simulate_cell(study_people()[cell.a], study_people()[cell.b], cell.hands, cell.height,
                       cell.repetition, kStudySeed, noise);
}

inline NoiseModel no_noise() {
  NoiseModel off;
  off.enabled = false;
  return off;
}

// The sample cells' takes, truth only (the motion tests need nothing else and the sensor model
// is nine tenths of the cost), made once per test program.
inline const std::vector<std::pair<Cell, SimulatedTake>>& sample_takes() {
  static const auto takes = [] {
    std::vector<std::pair<Cell, SimulatedTake>> out;
    for (const Cell& cell : sample_cells()) out.emplace_back(cell, take_of(cell, no_noise()));
    return out;
  }();
  return takes;
}

}  // namespace pairlab::sim::testing
