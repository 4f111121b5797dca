// Suggestion accuracy and speed on the simulator's takes of the demo plan (22 participants,
// ring pairing, 636 cells, study seed 1, the simulator's default noise). Accuracy is printed
// as counters: contact_within_2 (share of takes whose suggested contact frame is within +-2
// frames of the simulator's truth), hands_correct (share of takes with both hands right),
// hand_correct (share of persons' hands right), contact_mae (frames).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "annotate/suggest.h"
#include "dataset/plan.h"
#include "sim/body.h"
#include "sim/performer.h"

namespace {

using namespace pairlab;

struct Accuracy {
  int takes = 0;
  int contact_within_2 = 0;
  int hands_correct = 0;
  int hand_correct = 0;
  double abs_error_sum = 0;
  double confidence_right = 0;  // sums, for the mean contact confidence of right and wrong
  double confidence_wrong = 0;
};

std::vector<sim::SimulatedTake> demo_takes(int limit, const sim::NoiseModel& noise = {}) {
  const auto people = sim::simulated_participants(22, 1);
  const Plan plan = make_plan(PlanRule{});
  const auto grid = condition_grid();
  std::vector<sim::SimulatedTake> takes;
  for (const auto& cell : plan.cells) {
    if (static_cast<int>(takes.size()) >= limit) break;
    const auto& pairing = plan.pairings[cell.pairing];
    const Condition& c = grid[cell.condition];
    takes.push_back(sim::simulate_cell(people[pairing.a], people[pairing.b], c.hands, c.height,
                                       cell.repetition, 1, noise));
  }
  return takes;
}

int take_limit() {
  return std::getenv("PAIRLAB_BENCH_TAKES") ? std::atoi(std::getenv("PAIRLAB_BENCH_TAKES")) : 636;
}

const std::vector<sim::SimulatedTake>& takes() {
  static const auto t = demo_takes(take_limit());
  return t;
}

// The same plan with ten times the simulator's rate of tracking losses.
const std::vector<sim::SimulatedTake>& lossy_takes() {
  static const auto t = [] {
    sim::NoiseModel lossy;
    lossy.tracking_loss_per_s *= 10;
    return demo_takes(take_limit(), lossy);
  }();
  return t;
}

void measure(benchmark::State& state, const std::vector<sim::SimulatedTake>& sample) {
  Accuracy acc;
  for (auto _ : state) {
    acc = {};
    for (const auto& take : sample) {
      const auto s = annotate::suggest(kinect_v2_layout(), take.frames);
      ++acc.takes;
      const int error = s.contact ? std::abs(s.contact->frame - take.contact_frame) : 1000;
      acc.abs_error_sum += error;
      if (error <= 2) ++acc.contact_within_2;
      const double confidence = s.contact ? s.contact->confidence : 0.0;
      (error <= 2 ? acc.confidence_right : acc.confidence_wrong) += confidence;
      const bool a = s.hand_a && s.hand_a->hand == take.hands.a;
      const bool b = s.hand_b && s.hand_b->hand == take.hands.b;
      acc.hand_correct += a + b;
      if (a && b) ++acc.hands_correct;
      if (std::getenv("PAIRLAB_BENCH_VERBOSE") && (error > 2 || !a || !b)) {
        std::fprintf(stderr, "seed %llu %s truth %d got %d hands %c%c conf %.2f\n",
                     static_cast<unsigned long long>(take.seed), take.hands.code().c_str(),
                     take.contact_frame, s.contact ? s.contact->frame : -1,
                     s.hand_a ? hand_code(s.hand_a->hand) : '-',
                     s.hand_b ? hand_code(s.hand_b->hand) : '-',
                     s.contact ? s.contact->confidence : 0.0);
      }
    }
  }
  state.counters["takes"] = acc.takes;
  state.counters["contact_within_2"] = static_cast<double>(acc.contact_within_2) / acc.takes;
  state.counters["hands_correct"] = static_cast<double>(acc.hands_correct) / acc.takes;
  state.counters["hand_correct"] = acc.hand_correct / (2.0 * acc.takes);
  state.counters["contact_mae"] = acc.abs_error_sum / acc.takes;
  const int wrong = acc.takes - acc.contact_within_2;
  state.counters["confidence_right"] = acc.confidence_right / std::max(1, acc.contact_within_2);
  state.counters["confidence_wrong"] = wrong ? acc.confidence_wrong / wrong : 0.0;
  state.SetItemsProcessed(state.iterations() * acc.takes);
}
void BM_SuggestionAccuracyOnDemoPlan(benchmark::State& state) {
  measure(state, takes());
}
BENCHMARK(BM_SuggestionAccuracyOnDemoPlan)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_SuggestionAccuracyWithTenfoldTrackingLoss(benchmark::State& state) {
  measure(state, lossy_takes());
}
BENCHMARK(BM_SuggestionAccuracyWithTenfoldTrackingLoss)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_SuggestOneTake(benchmark::State& state) {
  std::size_t k = 0;
  for (auto _ : state) {
    auto s = annotate::suggest(kinect_v2_layout(), takes()[k++ % takes().size()].frames);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SuggestOneTake)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
