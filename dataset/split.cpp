#include "dataset/split.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>

#include "dataset/errors.h"

namespace pairlab {
namespace {

// SplitMix64: tiny, and the same numbers on every platform and standard library (std::shuffle
// and the std distributions are not specified bit for bit).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, n), without modulo bias.
  std::size_t below(std::size_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t v = next();
    while (v >= limit) v = next();
    return static_cast<std::size_t>(v % n);
  }
  template <typename T>
  void shuffle(std::vector<T>& items) {
    for (std::size_t i = items.size(); i > 1; --i) std::swap(items[i - 1], items[below(i)]);
  }

 private:
  std::uint64_t state_;
};

int target_test_count(std::size_t n, double fraction) {
  return static_cast<int>(std::floor(static_cast<double>(n) * fraction + 0.5));
}

// `takes` in key order: each stratum's takes are drawn in the order of their keys.
void stratified(const std::vector<Take>& takes, double fraction, Rng& rng, Split& split) {
  std::map<std::string, std::vector<Id>> groups;
  for (const Take& t : takes) groups[split_stratum(t)].push_back(t.id);
  struct Quota {
    std::string stratum;
    int test = 0;
    double remainder = 0;
    std::uint64_t tie = 0;
  };
  std::vector<Quota> quotas;
  int assigned = 0;
  for (auto& [stratum, ids] : groups) {
    rng.shuffle(ids);
    const double exact = static_cast<double>(ids.size()) * fraction;
    const int whole = static_cast<int>(std::floor(exact));
    quotas.push_back({stratum, whole, exact - whole, rng.next()});
    assigned += whole;
  }
  const int missing = target_test_count(takes.size(), fraction) - assigned;
  std::vector<Quota*> order;
  for (auto& q : quotas) order.push_back(&q);
  std::sort(order.begin(), order.end(), [](const Quota* x, const Quota* y) {
    // Remainders compared with a tolerance: 43 * 0.25 and 42 * 0.25 must not tie by rounding.
    if (std::abs(x->remainder - y->remainder) > 1e-9) return x->remainder > y->remainder;
    return x->tie < y->tie;
  });
  for (int i = 0; i < missing && i < static_cast<int>(order.size()); ++i) ++order[i]->test;
  for (const Quota& q : quotas) {
    const auto& ids = groups[q.stratum];
    for (std::size_t i = 0; i < ids.size(); ++i) {
      (static_cast<int>(i) < q.test ? split.test : split.train).push_back(ids[i]);
    }
  }
}

void participant_disjoint(const std::vector<Take>& takes, double fraction, Rng& rng, Split& split) {
  std::vector<Id> people;
  {
    std::set<Id> unique;
    for (const Take& t : takes) {
      unique.insert(t.participant_a);
      unique.insert(t.participant_b);
    }
    people.assign(unique.begin(), unique.end());
  }
  rng.shuffle(people);  // the seed decides among equally good choices
  const int target = target_test_count(takes.size(), fraction);
  std::set<Id> chosen;
  std::vector<bool> in_test(takes.size(), false);
  int count = 0;
  // Greedy: add the participant whose takes bring the test count closest to the target,
  // preferring the one adding fewest takes, then the seeded order; stop when no addition
  // gets closer.
  while (true) {
    int best_gain = -1;
    Id best = 0;
    for (Id person : people) {
      if (chosen.count(person)) continue;
      int gain = 0;
      for (std::size_t i = 0; i < takes.size(); ++i) {
        if (!in_test[i] && (takes[i].participant_a == person || takes[i].participant_b == person)) {
          ++gain;
        }
      }
      if (gain == 0) continue;
      const int distance = std::abs(count + gain - target);
      const int best_distance = best_gain < 0 ? INT32_MAX : std::abs(count + best_gain - target);
      if (distance < best_distance || (distance == best_distance && gain < best_gain)) {
        best_gain = gain;
        best = person;
      }
    }
    if (best_gain < 0 || std::abs(count + best_gain - target) >= std::abs(count - target)) break;
    chosen.insert(best);
    for (std::size_t i = 0; i < takes.size(); ++i) {
      if (!in_test[i] && (takes[i].participant_a == best || takes[i].participant_b == best)) {
        in_test[i] = true;
        ++count;
      }
    }
  }
  for (std::size_t i = 0; i < takes.size(); ++i) {
    (in_test[i] ? split.test : split.train).push_back(takes[i].id);
  }
}

}  // namespace

std::vector<Take> splittable_takes(const std::vector<Take>& takes) {
  std::vector<Take> out;
  for (const Take& t : takes) {
    if (t.status == TakeStatus::Complete && !t.has_generated_partner()) out.push_back(t);
  }
  return out;
}

std::string split_stratum(const Take& take) {
  if (!take.hands || !take.height) return "unknown";
  return take.hands->code() + "-" + height_code(*take.height);
}

Split make_split(const std::vector<Take>& all_takes, const SplitOptions& options) {
  if (!(options.test_fraction > 0.0 && options.test_fraction < 1.0)) {
    throw RefusedInput("test fraction " + std::to_string(options.test_fraction) +
                       " is not between 0 and 1");
  }
  std::vector<Take> takes = splittable_takes(all_takes);
  // Neither the input order nor the ids may matter: the same takes, recorded in another order
  // (takes simulated at once get their ids as they finish) or copied into another study, give
  // the same split. Keys name a take within its study; the id only breaks a tie.
  std::sort(takes.begin(), takes.end(), [](const Take& x, const Take& y) {
    return x.key != y.key ? x.key < y.key : x.id < y.id;
  });
  Split split;
  split.kind = options.kind;
  split.seed = options.seed;
  split.test_fraction = options.test_fraction;
  split.name = options.name.empty()
                   ? split_kind_code(options.kind) + "-" + std::to_string(options.seed)
                   : options.name;
  Rng rng(options.seed);
  if (options.kind == SplitKind::Stratified) {
    stratified(takes, options.test_fraction, rng, split);
  } else {
    participant_disjoint(takes, options.test_fraction, rng, split);
  }
  std::sort(split.train.begin(), split.train.end());
  std::sort(split.test.begin(), split.test.end());
  return split;
}

Split write_split(Study& study, const SplitOptions& options) {
  TakeFilter filter;
  filter.status = TakeStatus::Complete;
  Split split;
  try {
    split = make_split(study.takes(filter), options);
  } catch (const RefusedInput& e) {
    throw StudyError("split '" + options.name + "': " + e.what());
  }
  split.id = study.add_split(split);
  return split;
}

}  // namespace pairlab
