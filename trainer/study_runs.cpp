#include "trainer/study_runs.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <set>
#include <stdexcept>

#include "dataset/errors.h"
#include "trainer/generator.h"
#include "trainer/model_file.h"

namespace pairlab::trainer {
namespace {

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

std::vector<Clip> clips_of(const annotate::TrainingSet& set, const ClipOptions& options) {
  std::vector<Clip> clips;
  for (const annotate::LabelledTake& t : set.takes) {
    Clip c;
    c.take_id = t.take.id;
    c.take_key = t.take.key;
    // training_set() fills both hands (from the take's condition when the labels leave them).
    c.input_hand = t.annotation.hand_a.value_or(Hand::Right);
    c.target_hand = t.annotation.hand_b.value_or(Hand::Right);
    c.hands = t.take.hands.value_or(HandCombination{c.input_hand, c.target_hand});
    c.height = t.take.height.value_or(Height::Middle);
    c.input_participant = t.take.participant_a;
    c.target_participant = t.take.participant_b;
    c.input.reserve(t.frames.size());
    c.target.reserve(t.frames.size());
    for (const Frame& f : t.frames) {
      c.input.push_back(f.a);
      c.target.push_back(f.b);
    }
    if (options.both_directions) {
      Clip swapped = c;
      std::swap(swapped.input, swapped.target);
      std::swap(swapped.input_hand, swapped.target_hand);
      std::swap(swapped.input_participant, swapped.target_participant);
      swapped.take_key += " (B->A)";
      clips.push_back(std::move(c));
      clips.push_back(std::move(swapped));
    } else {
      clips.push_back(std::move(c));
    }
  }
  return clips;
}

RunClips run_clips(const Study& study, const Split& split, const annotate::LabelPolicy& labels,
                   const ClipOptions& options, const annotate::TakeProgress& each) {
  RunClips out;
  const int total = static_cast<int>(split.train.size() + split.test.size());
  const int trained = static_cast<int>(split.train.size());
  bool go_on = true;
  annotate::TakeProgress train_each, test_each;
  if (each) {
    train_each = [&](int done, int) { return go_on = each(done, total); };
    test_each = [&](int done, int) { return go_on = each(trained + done, total); };
  }
  out.train_set = annotate::training_set(study, split.train, labels, train_each);
  if (go_on) out.test_set = annotate::training_set(study, split.test, labels, test_each);
  out.train = clips_of(out.train_set, options);
  out.test = clips_of(out.test_set);  // tested A->B only, as the paper reports
  return out;
}

annotate::LabelPolicy run_label_policy(const TrainingRun& run) {
  annotate::LabelPolicy legacy;
  legacy.source = annotate::LabelSource::Simulator;
  return RunConfiguration::from_json(run.hyperparameters).labels.value_or(legacy);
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

void check_base_for_split(const Study& study, const Split& split, Method method,
                          const BaseModel& base) {
  if (split.train.empty()) return;
  check_base_model(base, method, study.take(split.train.front()).layout,
                   "split '" + split.name + "' of " + study.path().filename().string());
}

RunOutcome train_run(Study& study, const RunRequest& request, const ProgressCallback& progress,
                     const std::atomic<bool>* cancel, const LoadingCallback& loading) {
  const auto split = study.find_split(request.split);
  if (!split)
    throw RefusedInput("no split named '" + request.split + "' in " + study.path().string());
  RunOutcome outcome;
  bool stopped = false;
  RunClips clips =
      run_clips(study, *split, request.labels, request.clips, [&](int done, int total) {
        if (loading) loading(done, total);
        stopped = cancel && cancel->load();
        return !stopped;
      });
  if (stopped) {
    outcome.result.cancelled = true;  // before anything was written
    return outcome;
  }
  outcome.train_left_out = clips.train_set.skipped;
  outcome.test_left_out = clips.test_set.skipped;
  const std::vector<Clip>& train = clips.train;
  const std::vector<Clip>& test = clips.test;
  if (train.empty()) {
    const auto& left_out = clips.train_set.skipped;
    std::string why = "split '" + request.split + "' has no usable training clips with labels " +
                      request.labels.code() + " (" + request.labels.description() +
                      "): " + std::to_string(left_out.size()) + " training takes left out";
    if (!left_out.empty()) why += ": " + annotate::left_out_summary(left_out, request.labels);
    const std::string fix =
        annotate::left_out_remedy(left_out, request.labels, study.path().string());
    if (!fix.empty()) why += ". To fix: " + fix;
    throw RefusedInput(why);
  }
  const std::string layout = study.take(train.front().take_id).layout;
  for (const auto* set : {&split->train, &split->test}) {
    for (Id id : *set) {
      const Take t = study.take(id);
      if (t.layout != layout) {
        throw RefusedInput("split '" + request.split + "' mixes layouts: take " + t.key + " is " +
                           t.layout + ", others " + layout);
      }
    }
  }
  // Everything that can be refused is checked before the first write.
  if (request.base) {
    check_base_for_split(study, *split, request.method, *request.base);
    (void)with_base_shape(request.hyper, *request.base, true);  // the caller took it
  }
  check_hyperparameters(request.hyper);
  (void)compute_normalisation(layout_by_name(layout), representation_of(request.method), train);
  if (!test.empty())
    (void)compute_normalisation(layout_by_name(layout), representation_of(request.method), test);
  std::set<Id> training_takes;
  for (const Clip& clip : train) training_takes.insert(clip.take_id);
  // Stored as used: a large study's run says augmentation off unless its user asked for it.
  const HyperParameters hyper =
      for_training_set(request.method, request.hyper, static_cast<int>(training_takes.size()));
  TrainingRun run;
  run.split_id = split->id;
  run.method = method_code(request.method);
  run.hyperparameters =
      RunConfiguration{hyper, request.labels, request.clips,
                       request.base ? std::optional(request.base->provenance) : std::nullopt}
          .to_json();
  run.seed = hyper.seed;
  run.status = RunStatus::Running;
  run.started_at = utc_now_iso();
  run.code_version = trainer_code_version();
  if (request.claimed_run != 0) {
    run.id = request.claimed_run;
    study.update_run(run);  // the claim, now with the configuration as trained
  } else {
    run.id = study.add_run(run);
  }
  outcome.run_id = run.id;
  try {
    outcome.result = train_model(request.method, layout, train, hyper, progress, cancel,
                                 request.base ? &request.base->model : nullptr);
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
      const auto curve = loss_curve_rows(run.id, outcome.result.history);
      rows.insert(rows.end(), curve.begin(), curve.end());
      study.add_metrics(rows);
      run.status = outcome.result.cancelled ? RunStatus::Cancelled : RunStatus::Complete;
      run.finished_at = utc_now_iso();
      run.seconds = outcome.result.seconds;
      run.log = std::to_string(outcome.result.history.size()) + " epochs, best " +
                std::to_string(outcome.result.best_epoch) + ", " +
                std::to_string(outcome.result.training_clips) + " training / " +
                std::to_string(outcome.result.validation_clips) + " validation" +
                (outcome.result.validation_participants.empty()
                     ? std::string()
                     : " (" + std::to_string(outcome.result.validation_participants.size()) +
                           " participants held back)") +
                " / " + std::to_string(test.size()) + " test clips" +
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

std::vector<Metric> loss_curve_rows(Id run_id, const std::vector<EpochReport>& history) {
  std::vector<Metric> rows;
  for (const EpochReport& e : history) {
    const std::string variant = "epoch=" + std::to_string(e.epoch);
    rows.push_back(Metric{run_id, std::nullopt, "train_loss", variant, e.train_loss});
    rows.push_back(Metric{run_id, std::nullopt, "validation_loss", variant, e.validation_loss});
  }
  return rows;
}

std::vector<EpochLoss> run_loss_curve(const Study& study, Id run_id) {
  std::map<int, EpochLoss> by_epoch;
  for (const Metric& m : study.metrics(run_id)) {
    if (m.take_id || m.variant.rfind("epoch=", 0) != 0) continue;
    const bool train = m.name == "train_loss";
    if (!train && m.name != "validation_loss") continue;
    int epoch = 0;
    try {
      epoch = std::stoi(m.variant.substr(6));
    } catch (const std::exception&) {
      continue;  // not a curve point this version wrote
    }
    EpochLoss& point = by_epoch[epoch];
    point.epoch = epoch;
    (train ? point.train_loss : point.validation_loss) = m.value;
  }
  std::vector<EpochLoss> curve;
  for (const auto& [epoch, point] : by_epoch) curve.push_back(point);
  return curve;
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
  const std::vector<Clip> test =
      clips_of(annotate::training_set(study, split.test, run_label_policy(run)));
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
  if (frames.size() < 2) throw RefusedInput("take " + real.key + " has fewer than 2 frames");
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
  t.plan_cell_id.reset();
  t.source = TakeSource::Generated;
  t.source_detail = method_code(model.method) + " model " + std::to_string(model_id) + ", " +
                    start_pose_code(start);
  t.status = TakeStatus::Complete;
  t.started_at = utc_now_iso();
  t.oni_path.clear();
  t.generated_from_take = take_id;
  t.generated_by_model = model_id;
  t.live_partner_model.reset();  // a live take's model played its B, not this one's
  // The first free "-gN": two generations in the same second, or by two processes at once, get
  // two keys (the loser of a race sees its key taken and moves on).
  const std::string base = real.key + "-gen-m" + std::to_string(model_id) + "-g";
  for (int n = 1;; ++n) {
    t.key = base + std::to_string(n);
    if (study.find_take(t.key)) continue;
    try {
      return study.add_take(t, out);
    } catch (const StudyError&) {
      if (!study.find_take(t.key)) throw;
    }
  }
}

}  // namespace pairlab::trainer
