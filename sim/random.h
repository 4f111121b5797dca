// The simulator's random numbers. std:: distributions are implementation-defined (libstdc++ and
// libc++ give different normals for the same engine), so the draws are made here from the raw
// bits of std::mt19937_64, whose output sequence the standard fixes. Same seed, same take, on
// any standard library.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace pairlab::sim {

// SplitMix64's finaliser: spreads the bits of a seed so near seeds give unrelated streams.
std::uint64_t mix_seed(std::uint64_t value);
// A sub-seed for a named part of a simulation ("body:P07", "sensor", ...): the same (seed, label)
// always gives the same sub-seed, different labels give unrelated ones.
std::uint64_t derive_seed(std::uint64_t seed, std::string_view label);

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(mix_seed(seed)) {}

  std::uint64_t bits() { return engine_(); }
  double uniform();  // [0, 1)
  double uniform(double low, double high);
  double normal();  // mean 0, std 1 (Box-Muller)
  double normal(double mean, double sd) { return mean + sd * normal(); }
  // A normal draw clamped to mean +- limit_sd * sd: anthropometric and timing variation that
  // stays plausible.
  double bounded_normal(double mean, double sd, double limit_sd = 2.5);
  bool chance(double probability) { return uniform() < probability; }
  int integer(int low, int high);  // inclusive

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace pairlab::sim
