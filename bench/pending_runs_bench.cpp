// What a worker of a queued cross-validation pays per run beyond training it (docs/cluster.md):
// claiming the run and storing it as done (a model blob of the size a default LSTM's file has,
// the metric rows a run stores, the run marked complete). The reference, in the same run, is
// storing the same run the way `pairlab train` does, without a claim; the difference is the
// claim. Run: build/bench/pending_runs_bench (numbers in docs/cluster.md); on a server,
// PAIRLAB_BENCH_SERVER=postgresql://user@host:port/db (each benchmark a schema of its own,
// dropped by hand: pairlab_bench_<pid>_claim<N> / _train<N>).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "dataset/study.h"

namespace pairlab {
namespace {

constexpr int kRuns = 200;                   // runs stored per benchmark
constexpr std::size_t kModelBytes = 300000;  // about a default LSTM's model file
constexpr int kMetricRows = 120;             // per-take, aggregate and per-condition rows

std::string bench_location(const std::string& name) {
  static int made = 0;  // a study per repetition: a server schema cannot be created twice
  const std::string schema =
      "pairlab_bench_" + std::to_string(::getpid()) + "_" + name + std::to_string(++made);
  if (const char* server = std::getenv("PAIRLAB_BENCH_SERVER"); server && *server)
    return std::string(server) + "?options=-csearch_path%3D" + schema;
  return (std::filesystem::temp_directory_path() / schema).string();
}

struct BenchStudy {
  std::string path;
  Id split_id = 0;
  explicit BenchStudy(const std::string& name) : path(bench_location(name)) {
    std::filesystem::remove(path);
    Study study = Study::create(path, {});
    Participant a, b;
    a.code = "P01";
    b.code = "P02";
    const Id pa = study.add_participant(a), pb = study.add_participant(b);
    std::vector<Id> takes;
    for (int i = 0; i < 2; ++i) {
      Take t;
      t.key = "t" + std::to_string(i);
      t.participant_a = pa;
      t.participant_b = pb;
      std::vector<Frame> frames(3);
      for (int f = 0; f < 3; ++f) {
        frames[f].index = f;
        frames[f].time_s = f / 30.0;
        frames[f].a = Pose(25);
        frames[f].b = Pose(25);
      }
      takes.push_back(study.add_take(t, frames));
    }
    Split s;
    s.name = "fold";
    s.train = {takes[0]};
    s.test = {takes[1]};
    split_id = study.add_split(s);
  }
  ~BenchStudy() {
    for (const char* end : {"", "-wal", "-shm"}) std::filesystem::remove(path + end);
  }
};

void store_done(Study& study, TrainingRun run, const std::vector<unsigned char>& model) {
  study.transaction([&] {
    study.add_model(run.id, "bench", model);
    std::vector<Metric> rows;
    for (int i = 0; i < kMetricRows; ++i)
      rows.push_back(Metric{run.id, std::nullopt, "m" + std::to_string(i), "y0=true", 1.0 * i});
    study.add_metrics(rows);
    run.status = RunStatus::Complete;
    study.update_run(run);
  });
}

void BM_ClaimAndStoreARun(benchmark::State& state) {
  BenchStudy bench("claim");
  Study study = Study::open(bench.path);
  std::vector<PendingRun> pending(kRuns);
  for (int i = 0; i < kRuns; ++i) {
    pending[i].split_id = bench.split_id;
    pending[i].method = "vogt";
    pending[i].seed = static_cast<unsigned>(i);
  }
  study.add_pending_runs(pending);
  const std::vector<unsigned char> model(kModelBytes, 7);
  for (auto _ : state) {
    auto claim = study.claim_pending_run();
    if (!claim) {
      state.SkipWithError("no run left to claim");
      break;
    }
    store_done(study, *claim, model);
  }
}
BENCHMARK(BM_ClaimAndStoreARun)->Iterations(kRuns)->Repetitions(3)->Unit(benchmark::kMillisecond);

void BM_StoreARunWithoutAClaim(benchmark::State& state) {
  BenchStudy bench("train");
  Study study = Study::open(bench.path);
  const std::vector<unsigned char> model(kModelBytes, 7);
  unsigned seed = 0;
  for (auto _ : state) {
    TrainingRun run;
    run.split_id = bench.split_id;
    run.method = "vogt";
    run.seed = seed++;
    run.status = RunStatus::Running;
    run.id = study.add_run(run);
    store_done(study, run, model);
  }
}
BENCHMARK(BM_StoreARunWithoutAClaim)
    ->Iterations(kRuns)
    ->Repetitions(3)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pairlab

BENCHMARK_MAIN();
