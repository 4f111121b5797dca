// A simulated 10-minute recording session through the real OpenNI2 runtime and the virtual
// Kinect at speed 0 (the driver renders the next frame as soon as the last one is read):
// 120 takes of 5 s (18000 frames), each through pair assignment and the crash-safe recorder
// into a fresh study file. Reports frames dropped (target 0), p99 and max time from frame
// arrival to commit, and the frames per second the whole chain sustained; with depth on that
// rate is bounded by the driver's rendering, with depth off by the recorder.
// Run: build/bench/recorder_bench  (numbers in docs/decisions/2026-12-13-recorder-threading.md)
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "capture/pair_assignment.h"
#include "capture/recorder.h"
#include "capture/virtual_tracker.h"
#include "dataset/study.h"

namespace pairlab::capture {
namespace {

constexpr int kTakes = 120;
constexpr int kFramesPerTake = 150;  // 5 s at 30 fps

void RecordTenMinuteSession(benchmark::State& state) {
  const bool depth = state.range(0) != 0;
  const auto path = std::filesystem::temp_directory_path() /
                    ("pairlab_recorder_bench_" + std::to_string(::getpid()) + ".pairlab");
  for (auto _ : state) {
    std::filesystem::remove(path);
    Id cell_id = 0;
    Id a = 0, b = 0;
    {
      Study study = Study::create(path, StudyInfo{});
      a = study.add_participant({0, "P01", 1.75, Handedness::Right, "", ""});
      b = study.add_participant({0, "P02", 1.68, Handedness::Right, "", ""});
      const Id pairing = study.add_pairing(a, b);
      PlanCell cell;
      cell.pairing_id = pairing;
      cell.condition_id = study.conditions().front().id;
      cell_id = study.add_plan_cell(cell);
    }
    VirtualTracker tracker(std::string("pairlab-virtual://kinect/0?seed=3&speed=0&depth=") +
                           (depth ? "on" : "off"));
    PairAssigner assigner(tracker.layout());
    long long frames = 0, dropped = 0;
    double worst_p99 = 0.0, worst_max = 0.0;
    const auto start = std::chrono::steady_clock::now();
    for (int t = 0; t < kTakes; ++t) {
      Take take;
      take.key = "take-" + std::to_string(t);
      take.plan_cell_id = cell_id;
      take.participant_a = a;
      take.participant_b = b;
      take.layout = tracker.layout().name;
      Recorder recorder(path, take);
      assigner.restart_take();
      for (int f = 0; f < kFramesPerTake;) {
        auto frame = tracker.next_frame(std::chrono::milliseconds(2000));
        if (!frame) continue;
        recorder.push(assigner.assign(*frame).frame);
        ++f;
      }
      recorder.finish();
      const auto stats = recorder.stats();
      frames += stats.committed;
      dropped += stats.dropped;
      worst_p99 = std::max(worst_p99, stats.p99_latency_ms);
      worst_max = std::max(worst_max, stats.max_latency_ms);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.counters["frames"] = static_cast<double>(frames);
    state.counters["dropped"] = static_cast<double>(dropped);
    state.counters["p99_ms_worst_take"] = worst_p99;
    state.counters["max_ms"] = worst_max;
    state.counters["fps"] = static_cast<double>(frames) / seconds;
    state.SetIterationTime(seconds);
  }
  std::filesystem::remove(path);
  std::filesystem::remove(path.string() + "-wal");
  std::filesystem::remove(path.string() + "-shm");
}

BENCHMARK(RecordTenMinuteSession)
    ->ArgName("depth")
    ->Arg(1)
    ->Arg(0)
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace pairlab::capture

BENCHMARK_MAIN();
