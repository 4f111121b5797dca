// What half-precision Generator weights cost in accuracy: a stored run's model generates every
// test take of its split twice, with fp32 and with fp16 weights (same start pose, same input),
// and the generated joint positions are compared, over the first test take alone and over all
// of them, with the RMSE metric of each (docs/decisions/2026-12-21-generator-half-weights.md).
// Run: build/bench/generator_precision_bench STUDY RUN_ID
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "bench/cpu_name.h"
#include "dataset/study.h"
#include "trainer/generator.h"
#include "trainer/half_weights.h"
#include "trainer/kernels.h"
#include "trainer/metrics.h"
#include "trainer/study_runs.h"

namespace pairlab::trainer {
namespace {

using bench::cpu_name;

struct Difference {
  double max_cm = 0.0, sum_cm = 0.0;
  long long joints = 0;
  void add(const Pose& a, const Pose& b) {
    for (int j = 0; j < a.joint_count(); ++j) {
      if (!a.known(j) || !b.known(j)) continue;
      const double d = 100.0 * (a.position.col(j) - b.position.col(j)).cast<double>().norm();
      max_cm = std::max(max_cm, d);
      sum_cm += d;
      ++joints;
    }
  }
  double mean_cm() const { return joints ? sum_cm / static_cast<double>(joints) : 0.0; }
};

int run(const std::string& path, Id run_id) {
  const Study study = Study::open(path, StudyAccess::ReadOnly);
  const TrainingRun stored = study.run(run_id);
  const Model model = load_run_model(study, run_id);
  const RunClips clips = run_clips(study, study.split(stored.split_id), run_label_policy(stored));
  if (clips.test.empty()) {
    std::fprintf(stderr, "generator_precision_bench: run %lld has no test takes\n",
                 static_cast<long long>(run_id));
    return 1;
  }
  if (!half_weights_supported()) {
    std::fprintf(stderr, "generator_precision_bench: half weights are not supported here\n");
    return 1;
  }
  const Layout& layout = layout_by_name(model.layout);
  Difference first, all;
  double rmse32 = 0.0, rmse16 = 0.0, first_rmse32 = 0.0, first_rmse16 = 0.0;
  long long frames = 0;
  for (std::size_t c = 0; c < clips.test.size(); ++c) {
    const Clip& clip = clips.test[c];
    set_generator_weights(WeightPrecision::Fp32);
    const auto g32 = generate_clip(model, clip, StartPose::TrueFirstFrame);
    set_generator_weights(WeightPrecision::Fp16);
    const auto g16 = generate_clip(model, clip, StartPose::TrueFirstFrame);
    for (std::size_t f = 0; f < g32.size(); ++f) {
      all.add(g32[f], g16[f]);
      if (c == 0) first.add(g32[f], g16[f]);
    }
    frames += static_cast<long long>(g32.size());
    const double r32 = clip_metrics(layout, clip, g32, model.norm.excluded).rmse_cm;
    const double r16 = clip_metrics(layout, clip, g16, model.norm.excluded).rmse_cm;
    if (c == 0) first_rmse32 = r32, first_rmse16 = r16;
    rmse32 += r32;
    rmse16 += r16;
  }
  const double n = static_cast<double>(clips.test.size());
  std::printf("CPU: %s; kernels: %s\n", cpu_name().c_str(), kernels<float>().name);
  std::printf("run %lld (%s, hidden %d), y0 = true first frame\n", static_cast<long long>(run_id),
              stored.method.c_str(), model.hyper.hidden);
  std::printf(
      "first test take %s (%zu frames): |fp16 - fp32| per joint max %.4f cm, mean %.5f cm;"
      " RMSE fp32 %.4f cm, fp16 %.4f cm\n",
      clips.test[0].take_key.c_str(), clips.test[0].input.size(), first.max_cm, first.mean_cm(),
      first_rmse32, first_rmse16);
  std::printf(
      "all %zu test takes (%lld frames): |fp16 - fp32| per joint max %.4f cm, mean %.5f "
      "cm; mean RMSE fp32 %.4f cm, fp16 %.4f cm\n",
      clips.test.size(), frames, all.max_cm, all.mean_cm(), rmse32 / n, rmse16 / n);
  return 0;
}

}  // namespace
}  // namespace pairlab::trainer

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: generator_precision_bench STUDY RUN_ID\n");
    return 2;
  }
  try {
    return pairlab::trainer::run(argv[1], std::atoll(argv[2]));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "generator_precision_bench: %s\n", e.what());
    return 1;
  }
}
