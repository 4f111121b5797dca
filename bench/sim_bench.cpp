// Performer simulator throughput: whole takes (truth + sensor model) per second, and the parts.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/performer.h"
#include "sim/sensor_model.h"

namespace {

using namespace pairlab;
using namespace pairlab::sim;

const std::vector<Participant>& people() {
  static const auto p = simulated_participants(22, 1);
  return p;
}

// One plan cell after another, as `pairlab simulate` records them.
void BM_SimulateCell(benchmark::State& state) {
  const auto conditions = HandCombination::all();
  int k = 0;
  for (auto _ : state) {
    const int a = k % 22, b = (k * 7 + 3) % 22 == a ? (a + 1) % 22 : (k * 7 + 3) % 22;
    SimulatedTake take = simulate_cell(people()[a], people()[b], conditions[k % 5],
                                       static_cast<Height>(k % 3), 1 + k / 15, 1);
    benchmark::DoNotOptimize(take.frames.data());
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("items = takes");
}
BENCHMARK(BM_SimulateCell)->Unit(benchmark::kMillisecond);

void BM_SimulateTruthOnly(benchmark::State& state) {
  NoiseModel off;
  off.enabled = false;
  int k = 0;
  for (auto _ : state) {
    SimulatedTake take = simulate_cell(people()[0], people()[1], HandCombination::all()[k % 5],
                                       static_cast<Height>(k % 3), 1 + k, 1, off);
    benchmark::DoNotOptimize(take.truth.data());
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SimulateTruthOnly)->Unit(benchmark::kMillisecond);

void BM_SensorModel(benchmark::State& state) {
  NoiseModel off;
  off.enabled = false;
  const SimulatedTake take = simulate_cell(
      people()[2], people()[3], HandCombination::from_code("BB"), Height::High, 1, 1, off);
  const Body a = body_of(people()[2], 1), b = body_of(people()[3], 1);
  std::uint64_t seed = 0;
  for (auto _ : state) {
    auto frames = observe(take.truth, a, b, NoiseModel{}, ++seed);
    benchmark::DoNotOptimize(frames.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(take.truth.size()));
  state.SetLabel("items = frames");
}
BENCHMARK(BM_SensorModel)->Unit(benchmark::kMillisecond);

// Not a speed figure: the statistics docs/simulator.md quotes, over 330 takes (each of the 22
// participants with the one three places on, 15 conditions). Run with
// --benchmark_filter=Statistics; the counters are the figures.
void BM_Statistics(benchmark::State& state) {
  for (auto _ : state) {
    const auto p = simulated_participants(22, 20261213);
    std::vector<double> tracked_error;
    double peak_hand = 0, worst_step = 0;
    long inferred = 0, far_inferred = 0, lost = 0, reports = 0, contact_within_3 = 0, takes = 0;
    for (int i = 0; i < 22; ++i) {
      for (const HandCombination& hands : HandCombination::all()) {
        for (Height height : {Height::High, Height::Middle, Height::Low}) {
          const SimulatedTake t = simulate_cell(p[i], p[(i + 3) % 22], hands, height, 1, 20261213);
          ++takes;
          int best = -1;
          double best_distance = 1e9;
          for (std::size_t f = 0; f < t.frames.size(); ++f) {
            const double d = hand_distance(t.frames[f], hands);
            if (d == d && d < best_distance) {
              best_distance = d;
              best = static_cast<int>(f);
            }
            for (int who = 0; who < 2; ++who) {
              const Pose& seen = who == 0 ? t.frames[f].a : t.frames[f].b;
              const Pose& truth = who == 0 ? t.truth[f].a : t.truth[f].b;
              for (int j = 0; j < kJoints; ++j) {
                ++reports;
                if (f > 0) {
                  const Pose& before = who == 0 ? t.truth[f - 1].a : t.truth[f - 1].b;
                  const double step = (truth.position.col(j) - before.position.col(j)).norm();
                  worst_step = std::max(worst_step, step);
                  if (j == kHandLeft || j == kHandRight) peak_hand = std::max(peak_hand, step * 30);
                }
                if (seen.state[j] == JointState::NotTracked) {
                  ++lost;
                } else if (seen.state[j] == JointState::Inferred) {
                  ++inferred;
                  const bool far_arm = who == 0 ? (j >= kShoulderLeft && j <= kHandLeft) ||
                                                      j == kHandTipLeft || j == kThumbLeft
                                                : (j >= kShoulderRight && j <= kHandRight) ||
                                                      j == kHandTipRight || j == kThumbRight;
                  far_inferred += far_arm;
                } else {
                  tracked_error.push_back((seen.position.col(j) - truth.position.col(j)).norm());
                }
              }
            }
          }
          contact_within_3 += std::abs(best - t.contact_frame) <= 3;
        }
      }
    }
    std::sort(tracked_error.begin(), tracked_error.end());
    state.counters["takes"] = static_cast<double>(takes);
    state.counters["tracked_err_median_cm"] = 100 * tracked_error[tracked_error.size() / 2];
    state.counters["tracked_err_p95_cm"] = 100 * tracked_error[tracked_error.size() * 95 / 100];
    state.counters["inferred_share"] = static_cast<double>(inferred) / reports;
    state.counters["inferred_far_arm_share"] = static_cast<double>(far_inferred) / inferred;
    state.counters["not_tracked_share"] = static_cast<double>(lost) / reports;
    state.counters["sensor_contact_within_3_frames"] =
        static_cast<double>(contact_within_3) / takes;
    state.counters["peak_hand_speed_m_s"] = peak_hand;
    state.counters["largest_truth_step_cm"] = 100 * worst_step;
  }
}
BENCHMARK(BM_Statistics)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
