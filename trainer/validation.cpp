#include "trainer/validation.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace pairlab::trainer {

ValidationSplit validation_split(const std::vector<Clip>& clips, double fraction,
                                 bool by_participant, std::mt19937& rng) {
  const int n = static_cast<int>(clips.size());
  int wanted = static_cast<int>(std::lround(fraction * static_cast<double>(n)));
  if (fraction > 0.0 && n >= 2) wanted = std::max(1, wanted);
  wanted = std::min(wanted, n - 1);
  ValidationSplit out;
  const bool named = std::all_of(clips.begin(), clips.end(), [](const Clip& c) {
    return c.input_participant != 0 && c.target_participant != 0;
  });
  if (by_participant && named && wanted > 0) {
    std::set<Id> people;
    for (const Clip& c : clips) people.insert({c.input_participant, c.target_participant});
    std::vector<Id> order(people.begin(), people.end());
    std::shuffle(order.begin(), order.end(), rng);
    std::set<Id> held;
    auto involved = [&](const std::set<Id>& who) {
      int k = 0;
      for (const Clip& c : clips)
        k += who.count(c.input_participant) || who.count(c.target_participant);
      return k;
    };
    for (Id p : order) {
      if (involved(held) >= wanted) break;
      std::set<Id> more = held;
      more.insert(p);
      if (involved(more) < n) held = std::move(more);
    }
    for (int k = 0; k < n; ++k) {
      const bool back =
          held.count(clips[k].input_participant) || held.count(clips[k].target_participant);
      (back ? out.validation : out.train).push_back(k);
    }
    out.held_back.assign(held.begin(), held.end());
    if (!out.validation.empty()) return out;
    out = {};
  }
  std::vector<int> order(clips.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  // In the shuffled order, as runs stored before participant validation were split.
  for (int k = 0; k < n; ++k) (k < wanted ? out.validation : out.train).push_back(order[k]);
  return out;
}

}  // namespace pairlab::trainer
