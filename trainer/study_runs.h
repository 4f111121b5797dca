// The trainer and the study file: clips from a split, a training run recorded with its model
// and metrics, evaluation of a stored model, generated takes. This is the API the CLI and the
// studio's Train page call; see train.h for the threading contract of the callbacks.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "dataset/study.h"
#include "trainer/metrics.h"
#include "trainer/train.h"

namespace pairlab::trainer {

struct ClipOptions {
  // Also use every take with the roles swapped (B as input, A as target).
  bool both_directions = false;
};

// The usable clips of the given takes: complete, not generated, not rejected, with an
// annotation (the adjudicated one if any, else the simulator's ground truth) that names the
// hands. Trim marks of the annotation are applied. `skipped` (if given) receives one line per
// take left out and why.
std::vector<Clip> clips_from_study(const Study& study, const std::vector<Id>& takes,
                                   const ClipOptions& options = {},
                                   std::vector<std::string>* skipped = nullptr);

struct Evaluation {
  StartPose start = StartPose::TrueFirstFrame;
  std::vector<ClipMetrics> per_clip;  // in clip order
  ClipMetrics mean;
};
Evaluation evaluate_model(const Model& model, const std::vector<Clip>& clips, StartPose start);
// Per-clip, aggregate and per-condition (variant "<y0>/hands=RR", "<y0>/height=high") rows.
std::vector<Metric> metric_rows(Id run_id, const std::vector<Clip>& clips,
                                const Evaluation& evaluation);

struct RunRequest {
  std::string split;  // by name
  Method method = Method::Proposed;
  HyperParameters hyper;
  ClipOptions clips;
};

struct RunOutcome {
  Id run_id = 0;
  Id model_id = 0;
  TrainResult result;
  std::vector<Evaluation> evaluations;  // y0=true, y0=mean on the test takes
  std::vector<std::string> skipped;
};

// Checks everything first (split exists and has training clips, hyper-parameters, data) and
// throws std::invalid_argument without writing; then records a running TrainingRun, trains,
// stores the best model and the test metrics, and marks the run complete (or cancelled, with
// the best model so far). A failure during training marks the run failed and rethrows.
RunOutcome train_run(Study& study, const RunRequest& request, const ProgressCallback& progress = {},
                     const std::atomic<bool>* cancel = nullptr);

// The model stored with a run (ModelFileError if none or unreadable).
Model load_run_model(const Study& study, Id run_id);

// Replaces the run's metrics with a fresh evaluation on its split's test takes.
std::vector<Evaluation> evaluate_run(Study& study, Id run_id);

// Generates the partner for a take with a model and stores it as a generated take (person A
// copied from the take, person B generated); returns its id. Refuses a model of another layout.
Id generate_take(Study& study, Id model_id, const Model& model, Id take_id,
                 StartPose start = StartPose::TrueFirstFrame);

}  // namespace pairlab::trainer
