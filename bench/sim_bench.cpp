// Performer simulator throughput: whole takes (truth + sensor model) per second, and the parts.
#include <benchmark/benchmark.h>

#include "capture/sim/performer.h"
#include "capture/sim/sensor_model.h"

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

}  // namespace

BENCHMARK_MAIN();
