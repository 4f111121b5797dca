#include "trainer/study_runs.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <stdexcept>

#include "trainer/generator.h"
#include "trainer/model_file.h"

namespace pairlab::trainer {
namespace {

Hand hand_or(const std::optional<Hand>& h, Hand fallback) {
  return h ? *h : fallback;
}

ClipMetrics mean_of(const std::vector<ClipMetrics>& all, const std::vector<int>& which) {
  std::vector<double> sum(metric_names().size(), 0.0), n(metric_names().size(), 0.0);
  for (int k : which) {
    const auto v = metric_values(all[k]);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (std::isfinite(v[i])) {
        sum[i] += v[i];
        n[i] += 1.0;
      }
    }
  }
  auto at = [&](std::size_t i) {
    return n[i] > 0 ? sum[i] / n[i] : std::numeric_limits<double>::quiet_NaN();
  };
  return ClipMetrics{at(0), at(1), at(2), at(3), at(4), at(5)};
}

void push_rows(std::vector<Metric>& rows, Id run, std::optional<Id> take,
               const std::string& variant, const ClipMetrics& m) {
  const auto values = metric_values(m);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isfinite(values[i]))
      rows.push_back(Metric{run, take, metric_names()[i], variant, values[i]});
  }
}

}  // namespace

std::vector<Clip> clips_from_study(const Study& study, const std::vector<Id>& takes,
                                   const ClipOptions& options, std::vector<std::string>* skipped) {
  std::vector<Clip> clips;
  auto skip = [&](const Take& t, const std::string& why) {
    if (skipped) skipped->push_back("take " + t.key + ": " + why);
  };
  for (Id id : takes) {
    const Take take = study.take(id);
    if (take.status != TakeStatus::Complete) {
      skip(take, "not complete");
      continue;
    }
    if (take.has_generated_partner()) {
      skip(take, "generated");
      continue;
    }
    std::optional<Annotation> a = study.adjudicated_annotation(id);
    if (!a) a = study.current_annotation(id, kSimulatorAnnotator);
    if (!a) {
      skip(take, "no adjudicated or simulator annotation");
      continue;
    }
    if (a->accepted && !*a->accepted) {
      skip(take, "rejected");
      continue;
    }
    if (!take.hands && (!a->hand_a || !a->hand_b)) {
      skip(take, "hands unknown");
      continue;
    }
    const HandCombination hands = take.hands.value_or(HandCombination{});
    std::vector<Frame> frames = study.frames(id);
    const int first = std::max(0, a->trim_start.value_or(0));
    const int last = std::min(static_cast<int>(frames.size()) - 1,
                              a->trim_end.value_or(static_cast<int>(frames.size()) - 1));
    if (last - first + 1 < 2) {
      skip(take, "fewer than 2 frames");
      continue;
    }
    Clip c;
    c.take_id = id;
    c.take_key = take.key;
    c.hands = hands;
    c.height = take.height.value_or(Height::Middle);
    c.input_hand = hand_or(a->hand_a, hands.a);
    c.target_hand = hand_or(a->hand_b, hands.b);
    for (int f = first; f <= last; ++f) {
      c.input.push_back(frames[f].a);
      c.target.push_back(frames[f].b);
    }
    if (options.both_directions) {
      Clip swapped = c;
      std::swap(swapped.input, swapped.target);
      std::swap(swapped.input_hand, swapped.target_hand);
      swapped.take_key += " (B->A)";
      clips.push_back(std::move(c));
      clips.push_back(std::move(swapped));
    } else {
      clips.push_back(std::move(c));
    }
  }
  return clips;
}

Evaluation evaluate_model(const Model& model, const std::vector<Clip>& clips, StartPose start) {
  const Layout& layout = layout_by_name(model.layout);
  Evaluation e;
  e.start = start;
  std::vector<int> all;
  for (const Clip& c : clips) {
    all.push_back(static_cast<int>(e.per_clip.size()));
    e.per_clip.push_back(
        clip_metrics(layout, c, generate_clip(model, c, start), model.norm.excluded));
  }
  e.mean = mean_of(e.per_clip, all);
  return e;
}

std::vector<Metric> metric_rows(Id run_id, const std::vector<Clip>& clips, const Evaluation& e) {
  std::vector<Metric> rows;
  const std::string v = start_pose_code(e.start);
  std::map<std::string, std::vector<int>> groups;
  for (std::size_t k = 0; k < clips.size(); ++k) {
    // Role-swapped clips share the take id; the take's row holds the A->B direction.
    if (k == 0 || clips[k].take_id != clips[k - 1].take_id) {
      push_rows(rows, run_id, clips[k].take_id, v, e.per_clip[k]);
    }
    groups[v + "/hands=" + clips[k].hands.code()].push_back(static_cast<int>(k));
    groups[v + "/height=" + height_code(clips[k].height)].push_back(static_cast<int>(k));
  }
  push_rows(rows, run_id, std::nullopt, v, e.mean);
  for (const auto& [variant, which] : groups) {
    push_rows(rows, run_id, std::nullopt, variant, mean_of(e.per_clip, which));
  }
  return rows;
}

RunOutcome train_run(Study& study, const RunRequest& request, const ProgressCallback& progress,
                     const std::atomic<bool>* cancel) {
  const auto split = study.find_split(request.split);
  if (!split)
    throw std::invalid_argument("no split named '" + request.split + "' in " +
                                study.path().string());
  RunOutcome outcome;
  std::vector<Clip> train = clips_from_study(study, split->train, request.clips, &outcome.skipped);
  if (train.empty()) {
    throw std::invalid_argument("split '" + request.split + "' has no usable training clips (" +
                                std::to_string(split->train.size()) + " training takes, " +
                                std::to_string(outcome.skipped.size()) + " skipped)");
  }
  std::vector<Clip> test = clips_from_study(study, split->test, {}, &outcome.skipped);
  const std::string layout = study.take(train.front().take_id).layout;
  for (const auto* set : {&split->train, &split->test}) {
    for (Id id : *set) {
      const Take t = study.take(id);
      if (t.layout != layout) {
        throw std::invalid_argument("split '" + request.split + "' mixes layouts: take " + t.key +
                                    " is " + t.layout + ", others " + layout);
      }
    }
  }
  // Everything that can be refused is checked before the first write.
  (void)compute_normalisation(layout_by_name(layout), representation_of(request.method), train);
  if (!test.empty())
    (void)compute_normalisation(layout_by_name(layout), representation_of(request.method), test);
  HyperParameters hyper = request.hyper;
  TrainingRun run;
  run.split_id = split->id;
  run.method = method_code(request.method);
  run.hyperparameters = hyper.to_json();
  run.seed = hyper.seed;
  run.status = RunStatus::Running;
  run.started_at = utc_now_iso();
  run.code_version = trainer_code_version();
  run.id = study.add_run(run);
  outcome.run_id = run.id;
  try {
    outcome.result = train_model(request.method, layout, train, hyper, progress, cancel);
    const Model& model = outcome.result.model;
    study.transaction([&] {
      outcome.model_id = study.add_model(run.id, run.method + "-seed" + std::to_string(hyper.seed),
                                         serialize_model(model));
      std::vector<Metric> rows;
      for (StartPose start : {StartPose::TrueFirstFrame, StartPose::MeanPose}) {
        outcome.evaluations.push_back(evaluate_model(model, test, start));
        auto part = metric_rows(run.id, test, outcome.evaluations.back());
        rows.insert(rows.end(), part.begin(), part.end());
      }
      study.add_metrics(rows);
      run.status = outcome.result.cancelled ? RunStatus::Cancelled : RunStatus::Complete;
      run.finished_at = utc_now_iso();
      run.seconds = outcome.result.seconds;
      run.log = std::to_string(outcome.result.history.size()) + " epochs, best " +
                std::to_string(outcome.result.best_epoch) + ", " +
                std::to_string(outcome.result.training_clips) + " training / " +
                std::to_string(outcome.result.validation_clips) + " validation / " +
                std::to_string(test.size()) + " test clips" +
                (outcome.result.stopped_early ? ", stopped early" : "") +
                (outcome.result.cancelled ? ", cancelled" : "");
      study.update_run(run);
    });
  } catch (const std::exception& e) {
    run.status = RunStatus::Failed;
    run.finished_at = utc_now_iso();
    run.log = e.what();
    study.update_run(run);
    throw;
  }
  return outcome;
}

Model load_run_model(const Study& study, Id run_id) {
  const auto id = study.model_of_run(run_id);
  if (!id) throw ModelFileError("run " + std::to_string(run_id) + " has no stored model");
  return deserialize_model(study.model_blob(*id),
                           "model " + std::to_string(*id) + " of " + study.path().string());
}

std::vector<Evaluation> evaluate_run(Study& study, Id run_id) {
  const TrainingRun run = study.run(run_id);
  const Model model = load_run_model(study, run_id);
  const Split split = study.split(run.split_id);
  const std::vector<Clip> test = clips_from_study(study, split.test);
  std::vector<Evaluation> out;
  std::vector<Metric> rows;
  for (StartPose start : {StartPose::TrueFirstFrame, StartPose::MeanPose}) {
    out.push_back(evaluate_model(model, test, start));
    auto part = metric_rows(run_id, test, out.back());
    rows.insert(rows.end(), part.begin(), part.end());
  }
  study.add_metrics(rows);
  return out;
}

Id generate_take(Study& study, Id model_id, const Model& model, Id take_id, StartPose start) {
  const Take real = study.take(take_id);
  require_layout(model, real.layout, "take " + real.key);
  const std::vector<Frame> frames = study.frames(take_id);
  if (frames.size() < 2)
    throw std::invalid_argument("take " + real.key + " has fewer than 2 frames");
  Clip clip;
  clip.take_key = real.key;
  for (const Frame& f : frames) {
    clip.input.push_back(f.a);
    clip.target.push_back(f.b);
  }
  (void)encode_clip(layout_by_name(model.layout), model.norm, clip);  // refuses NaNs first
  const std::vector<Pose> generated = generate_clip(model, clip, start);
  std::vector<Frame> out = frames;
  for (std::size_t f = 0; f < out.size(); ++f) out[f].b = generated[f];
  Take t = real;
  t.id = 0;
  t.key = real.key + "-gen-m" + std::to_string(model_id) + "-" + std::to_string(std::time(nullptr));
  t.plan_cell_id.reset();
  t.source = TakeSource::Generated;
  t.source_detail = method_code(model.method) + " model " + std::to_string(model_id) + ", " +
                    start_pose_code(start);
  t.status = TakeStatus::Complete;
  t.started_at = utc_now_iso();
  t.oni_path.clear();
  t.generated_from_take = take_id;
  t.generated_by_model = model_id;
  return study.add_take(t, out);
}

}  // namespace pairlab::trainer
