// NTU RGB+D import speed: files written by the test generator (two persons, 40 frames each,
// the size of a short NTU sample), imported into a fresh study in one transaction.
// Run: build/bench/formats_bench [--files=N]  (default 1000); prints files per second and the
// process's peak resident memory.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>

#include "formats/ntu.h"
#include "tests/formats/ntu_generator.h"

namespace pairlab {
namespace {

int g_files = 1000;

void NtuImport(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("pairlab_formats_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "ntu");
  for (int i = 0; i < g_files; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "S%03dC001P%03dR001A058.skeleton", 1 + i / 100, i % 100);
    testing::write_ntu_file(dir / "ntu" / name, testing::NtuScene{});
  }
  int run = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const auto study_path = dir / ("s" + std::to_string(run++) + ".study");
    Study study = Study::create(study_path, StudyInfo{});
    state.ResumeTiming();
    const auto report = formats::import_ntu(study, dir / "ntu");
    benchmark::DoNotOptimize(report.takes);
  }
  state.counters["files_per_s"] = benchmark::Counter(static_cast<double>(g_files),
                                                     benchmark::Counter::kIsIterationInvariantRate);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  std::filesystem::remove_all(dir);
}
BENCHMARK(NtuImport)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace pairlab

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--files=", 8) == 0) pairlab::g_files = std::atoi(argv[i] + 8);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
