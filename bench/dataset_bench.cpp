// The study store's speed on the demo's scale: 636 takes of 120 frames (two persons, 25
// joints), one transaction per take, then reading every frame back, and a CSV export.
// Run: build/bench/dataset_bench  (numbers in docs/decisions/2026-12-13-study-store.md)
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "dataset/csv.h"
#include "dataset/plan.h"
#include "dataset/study.h"

namespace pairlab {
namespace {

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("pairlab_bench_" + std::to_string(::getpid()) + "_" + name);
}

std::vector<Frame> frames_of(int take, int count) {
  std::vector<Frame> frames(static_cast<std::size_t>(count));
  for (int f = 0; f < count; ++f) {
    Frame& frame = frames[static_cast<std::size_t>(f)];
    frame.index = f;
    frame.time_s = f / 30.0;
    frame.host_time_us = f * 33333;
    frame.a = Pose(25);
    frame.b = Pose(25);
    for (int j = 0; j < 25; ++j) {
      frame.a.position.col(j) = Eigen::Vector3f(0.01f * j, 1.0f + 0.001f * f, 3.0f + take * 1e-4f);
      frame.b.position.col(j) = Eigen::Vector3f(-0.01f * j, 1.0f - 0.001f * f, 3.0f);
      frame.a.state[static_cast<std::size_t>(j)] = JointState::Tracked;
      frame.b.state[static_cast<std::size_t>(j)] =
          j % 9 ? JointState::Tracked : JointState::Inferred;
    }
  }
  return frames;
}

// Writes the default plan's 636 takes; returns the study path.
std::filesystem::path write_demo_scale_study(const std::string& name, int frames_per_take) {
  const auto path = scratch(name);
  std::filesystem::remove(path);
  Study study = Study::create(path, {});
  std::vector<Id> people;
  for (int i = 0; i < 22; ++i) {
    Participant p;
    p.code = "P" + std::to_string(100 + i).substr(1);
    people.push_back(study.add_participant(p));
  }
  const WrittenPlan plan = write_plan(study, people, {});
  const auto frames = frames_of(0, frames_per_take);
  for (std::size_t i = 0; i < plan.cells.size(); ++i) {
    Take take;
    take.key = "take-" + std::to_string(i);
    take.plan_cell_id = plan.cells[i];
    study.add_take(take, frames);
  }
  return path;
}

void remove_study(const std::filesystem::path& path) {
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
}

void BM_Write636Takes(benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto path = write_demo_scale_study("write", frames);
    state.PauseTiming();
    remove_study(path);
    state.ResumeTiming();
  }
  state.counters["frames"] =
      benchmark::Counter(636.0 * frames, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Write636Takes)->Arg(120)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_Read636Takes(benchmark::State& state) {
  const auto path = write_demo_scale_study("read", 120);
  Study study = Study::open(path);
  const auto takes = study.takes();
  for (auto _ : state) {
    std::size_t frames = 0;
    for (const Take& t : takes) frames += study.frames(t.id).size();
    benchmark::DoNotOptimize(frames);
  }
  state.counters["frames"] =
      benchmark::Counter(636.0 * 120, benchmark::Counter::kIsIterationInvariantRate);
  remove_study(path);
}
BENCHMARK(BM_Read636Takes)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ExportCsv636Takes(benchmark::State& state) {
  const auto path = write_demo_scale_study("export", 120);
  const auto folder = scratch("export_csv");
  Study study = Study::open(path);
  for (auto _ : state) export_csv(study, folder);
  std::filesystem::remove_all(folder);
  remove_study(path);
}
BENCHMARK(BM_ExportCsv636Takes)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_ImportCsv636Takes(benchmark::State& state) {
  const auto source = write_demo_scale_study("import_source", 120);
  const auto folder = scratch("import_csv");
  {
    Study study = Study::open(source);
    export_csv(study, folder);
  }
  for (auto _ : state) {
    const auto path = scratch("import_target");
    remove_study(path);
    Study study = Study::create(path, {});
    import_csv(study, folder);
    state.PauseTiming();
    remove_study(path);
    state.ResumeTiming();
  }
  std::filesystem::remove_all(folder);
  remove_study(source);
}
BENCHMARK(BM_ImportCsv636Takes)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace pairlab

BENCHMARK_MAIN();
