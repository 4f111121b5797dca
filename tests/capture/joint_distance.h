// How far two versions of a take's frames are apart: what "within 1 cm of the live tracking"
// means in the retrack tests (`pairlab record` and `pairlab session` takes alike).
#pragma once

#include <utility>
#include <vector>

#include "dataset/pose.h"

namespace pairlab::capture::testing {

// Mean distance over the joints both versions track, in metres; `count` is how many.
inline double mean_joint_distance(const std::vector<Frame>& x, const std::vector<Frame>& y,
                                  int& count) {
  double sum = 0.0;
  count = 0;
  for (std::size_t f = 0; f < x.size() && f < y.size(); ++f) {
    for (const auto& [p, q] : {std::pair{&x[f].a, &y[f].a}, std::pair{&x[f].b, &y[f].b}}) {
      for (int j = 0; j < p->joint_count(); ++j) {
        if (p->state[j] == JointState::NotTracked || q->state[j] == JointState::NotTracked)
          continue;
        sum += (p->position.col(j) - q->position.col(j)).norm();
        ++count;
      }
    }
  }
  return count ? sum / count : 0.0;
}

}  // namespace pairlab::capture::testing
