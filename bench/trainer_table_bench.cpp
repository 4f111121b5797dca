// The five methods on simulated takes, without a study file: trains each on 3/4 of the clips
// and prints its test metrics (ŷ_0 = true first frame) per seed. Sizes from the environment:
// PAIRLAB_TABLE_TAKES (default 120), PAIRLAB_TABLE_HIDDEN (64), PAIRLAB_TABLE_EPOCHS (20),
// PAIRLAB_TABLE_SEEDS (1), PAIRLAB_TABLE_BATCH, PAIRLAB_TABLE_LR. Used to choose the defaults
// (docs/decisions/2026-12-13-trainer-defaults.md).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

#include "sim/performer.h"
#include "trainer/study_runs.h"

namespace pairlab::trainer {
namespace {

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

void BM_MethodsTable(benchmark::State& state) {
  const int takes = env_int("PAIRLAB_TABLE_TAKES", 120);
  const int seeds = env_int("PAIRLAB_TABLE_SEEDS", 1);
  std::vector<Participant> people;
  for (int k = 0; k < 8; ++k) {
    Participant p;
    p.code = "P" + std::to_string(k);
    p.height_m = 1.55 + 0.04 * k;
    people.push_back(p);
  }
  std::vector<Clip> train, test;
  const auto hands = HandCombination::all();
  for (int k = 0; k < takes; ++k) {
    const auto sim = sim::simulate_cell(people[k % 8], people[(k + 3) % 8], hands[k % 5],
                                        static_cast<Height>((k / 5) % 3), 1 + k / 120, 5);
    Clip c;
    c.take_key = "T" + std::to_string(k);
    c.hands = sim.hands;
    c.height = sim.height;
    c.input_hand = sim.hands.a;
    c.target_hand = sim.hands.b;
    for (const Frame& f : sim.frames) {
      c.input.push_back(f.a);
      c.target.push_back(f.b);
    }
    (k % 4 == 3 ? test : train).push_back(std::move(c));
  }
  for (auto _ : state) {
    for (Method m : all_methods()) {
      for (int s = 1; s <= seeds; ++s) {
        HyperParameters h = default_hyperparameters(m);
        h.hidden = env_int("PAIRLAB_TABLE_HIDDEN", 64);
        h.epochs = env_int("PAIRLAB_TABLE_EPOCHS", 20);
        h.seed = static_cast<unsigned>(s);
        h.batch = env_int("PAIRLAB_TABLE_BATCH", h.batch);
        if (const char* lr = std::getenv("PAIRLAB_TABLE_LR"))
          h.learning_rate = std::strtof(lr, nullptr);
        const auto r = train_model(m, "kinect_v2", train, h);
        for (StartPose start : {StartPose::TrueFirstFrame, StartPose::MeanPose}) {
          const auto e = evaluate_model(r.model, test, start);
          std::fprintf(
              stderr,
              "%-12s seed %d %s: rmse %.2f cm  bone_std %.2f cm  frame_err %.2f  hand %.1f cm  "
              "jerk %.3f  max_jump %.2f  (%d epochs, best %d, %.1f s)\n",
              method_code(m).c_str(), s, start_pose_code(start).c_str(), e.mean.rmse_cm,
              e.mean.bone_std_cm, e.mean.contact_frame_error, e.mean.hand_error_cm, e.mean.jerk_cm,
              e.mean.max_jump_cm, static_cast<int>(r.history.size()), r.best_epoch, r.seconds);
        }
      }
    }
  }
}
BENCHMARK(BM_MethodsTable)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace pairlab::trainer

BENCHMARK_MAIN();
