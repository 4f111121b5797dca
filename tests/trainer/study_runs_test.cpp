#include "trainer/study_runs.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "dataset/errors.h"
#include "tests/support/simulated_study.h"
#include "trainer/method_schema.h"
#include "trainer/model_file.h"
#include "trainer/train_workspace.h"

namespace pairlab::trainer {
namespace {

namespace fs = std::filesystem;

// A real study file with simulated takes, their ground-truth annotations and a 3:1 split.
struct DemoStudy {
  fs::path path;
  Study study;
  explicit DemoStudy(const std::string& name, int takes = 16)
      // The process id keeps two checkouts' suites running at once out of each other's files.
      : path(fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".pairlab")),
        study(create(path)) {
    test_support::add_simulated_takes(study, takes, 3);
  }
  static Study create(const fs::path& p) {
    fs::remove(p);
    return Study::create(p, StudyInfo{});
  }
  ~DemoStudy() {
    fs::remove(path);
    fs::remove(path.string() + "-wal");
    fs::remove(path.string() + "-shm");
  }
};

// The simulated takes carry only the simulator's ground truth.
annotate::LabelPolicy simulator() {
  return annotate::LabelPolicy::from_code("simulator");
}

HyperParameters tiny() {
  HyperParameters h;
  h.hidden = 16;
  h.epochs = 2;
  h.batch = 4;
  trainer::hyper_field("vogt_hidden")->set(h, 8);
  return h;
}

// The Train page's bar while a large split is read: every take counted, in order, before the
// first epoch; a cancel meanwhile stores nothing.
TEST(StudyRuns, ReadingTheSplitsTakesIsReportedAndCanBeCancelled) {
  DemoStudy demo("pairlab_trainer_loading");
  const Split split = *demo.study.find_split("main");
  const int total = static_cast<int>(split.train.size() + split.test.size());
  std::vector<int> seen;
  bool epoch_before_all_read = false;
  const RunOutcome out = train_run(
      demo.study, RunRequest{"main", method_from_code("proposed"), tiny(), {}, simulator()},
      [&](const EpochReport&) { epoch_before_all_read |= seen.empty() || seen.back() != total; },
      nullptr,
      [&](int done, int of) {
        EXPECT_EQ(of, total);
        seen.push_back(done);
      });
  EXPECT_NE(out.run_id, 0);
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), total);
  EXPECT_FALSE(epoch_before_all_read);

  const auto runs_before = demo.study.runs().size();
  std::atomic<bool> cancel{false};
  const RunOutcome stopped = train_run(
      demo.study, RunRequest{"main", method_from_code("proposed"), tiny(), {}, simulator()}, {},
      &cancel, [&](int done, int) {
        if (done >= 3) cancel = true;
      });
  EXPECT_EQ(stopped.run_id, 0);
  EXPECT_TRUE(stopped.result.cancelled);
  EXPECT_EQ(demo.study.runs().size(), runs_before) << "a cancel while reading stores no run";
}

TEST(StudyRuns, TrainingRunStoresModelMetricsAndCompleteStatus) {
  DemoStudy demo("pairlab_trainer_run");
  const RunOutcome out = train_run(
      demo.study, RunRequest{"main", method_from_code("proposed"), tiny(), {}, simulator()});
  const TrainingRun run = demo.study.run(out.run_id);
  EXPECT_EQ(run.status, RunStatus::Complete);
  EXPECT_EQ(run.method, "proposed");
  const RunConfiguration stored = RunConfiguration::from_json(run.hyperparameters);
  EXPECT_EQ(stored.hyper.hidden, 16);
  EXPECT_EQ(labels_text(stored), "simulator");
  ASSERT_TRUE(demo.study.model_of_run(out.run_id));
  const Model model = load_run_model(demo.study, out.run_id);
  EXPECT_EQ(model.parameters, out.result.model.parameters);
  int aggregate = 0, per_take = 0, breakdown = 0;
  for (const Metric& m : demo.study.metrics(out.run_id)) {
    if (m.take_id)
      ++per_take;
    else if (m.variant == "y0=true" || m.variant == "y0=mean")
      ++aggregate;
    else
      ++breakdown;
  }
  EXPECT_EQ(aggregate, 2 * 6);
  EXPECT_GE(per_take, 4 * 6);
  EXPECT_GT(breakdown, 0);
  // The loss curve is kept with the run, one point per epoch trained, as training reported it.
  const auto curve = run_loss_curve(demo.study, out.run_id);
  ASSERT_EQ(curve.size(), out.result.history.size());
  for (std::size_t e = 0; e < curve.size(); ++e) {
    EXPECT_EQ(curve[e].epoch, out.result.history[e].epoch);
    EXPECT_DOUBLE_EQ(curve[e].train_loss, out.result.history[e].train_loss);
    EXPECT_DOUBLE_EQ(curve[e].validation_loss, out.result.history[e].validation_loss);
  }
  // Re-evaluating the stored model reproduces the stored numbers.
  const auto again = evaluate_run(demo.study, out.run_id);
  EXPECT_DOUBLE_EQ(again[0].mean.rmse_cm, out.evaluations[0].mean.rmse_cm);
}

// Augmentation is a small-study remedy: at the 477 training takes of the demo it cost the
// proposed method 27% RMSE. A study with as many training takes as small_data_takes trains, and
// stores, without it; a smaller one keeps it; asked for explicitly (0) it holds at any size.
TEST(StudyRuns, AugmentationIsSwitchedOffAndStoredOffOnAStudyThatIsNotSmall) {
  DemoStudy demo("pairlab_trainer_small_data");
  HyperParameters h = tiny();
  h.augment = true;
  h.epoch_clips = 96;
  h.small_data_takes = 4;  // the 12 training takes of this study count as many
  const RunOutcome large =
      train_run(demo.study, RunRequest{"main", method_from_code("proposed"), h, {}, simulator()});
  const auto used = RunConfiguration::from_json(demo.study.run(large.run_id).hyperparameters);
  EXPECT_FALSE(used.hyper.augment);
  EXPECT_EQ(used.hyper.epoch_clips, 0);

  h.small_data_takes = 100;  // now they are few
  const RunOutcome small =
      train_run(demo.study, RunRequest{"main", method_from_code("proposed"), h, {}, simulator()});
  const auto kept = RunConfiguration::from_json(demo.study.run(small.run_id).hyperparameters);
  EXPECT_TRUE(kept.hyper.augment);
  EXPECT_EQ(kept.hyper.epoch_clips, 96);

  const Method proposed = method_from_code("proposed");
  EXPECT_TRUE(for_training_set(proposed, h, 99).augment);
  EXPECT_FALSE(for_training_set(proposed, h, 100).augment);
  h.small_data_takes = 0;
  EXPECT_TRUE(for_training_set(proposed, h, 100000).augment);
  EXPECT_FALSE(default_hyperparameters(method_from_code("vogt")).augment);
  EXPECT_FALSE(default_hyperparameters(method_from_code("vogt")).validate_by_participant);
  EXPECT_TRUE(default_hyperparameters(method_from_code("proposed")).validate_by_participant);
  EXPECT_TRUE(default_hyperparameters(method_from_code("proposed")).augment);
}

// What a user gave (a flag, the form, a sweep's grid) holds at any size of study; the fields
// they left are decided by the size. One rule for every way in: it lives in for_training_set,
// which every run and the default base go through.
TEST(StudyRuns, AFieldTheUserGaveKeepsItsValueOnAStudyThatIsNotSmall) {
  const Method proposed = method_from_code("proposed");
  HyperParameters h = default_hyperparameters(proposed);
  h.small_data_takes = 100;
  h.w_contact = 0.7;
  h.w_contact_near = 0.2;
  h.given = {"augment", "w_contact"};
  const HyperParameters large = for_training_set(proposed, h, 100);
  EXPECT_TRUE(large.augment);                   // given
  EXPECT_DOUBLE_EQ(large.w_contact, 0.7);       // given
  EXPECT_EQ(large.epoch_clips, 0);              // left: a large study's one pass
  EXPECT_DOUBLE_EQ(large.w_contact_near, 0.0);  // left: a large study has no contact terms
  EXPECT_EQ(large.given, h.given);  // stored with the run: a worker training it later keeps them
  const HyperParameters small = for_training_set(proposed, h, 99);
  EXPECT_DOUBLE_EQ(small.w_contact_near, 0.2);
  EXPECT_EQ(small.epoch_clips, h.epoch_clips);
  // Every field the size decides is in the schema, so a flag and the form can give it.
  for (const std::string& name : fields_decided_by_study_size())
    EXPECT_NE(hyper_field(name), nullptr) << name;
  // The absolute methods never get a contact term, whatever the size.
  for (const Method m : all_methods()) {
    if (representation_of(m) == Representation::Relative) continue;
    for (int takes : {1, 100000}) {
      const HyperParameters used = for_training_set(m, default_hyperparameters(m), takes);
      EXPECT_EQ(used.w_contact, 0.0) << method_code(m);
      EXPECT_EQ(used.w_contact_near, 0.0) << method_code(m);
    }
  }
}

// On a study that is not small the proposed method times the contact with the timing term at 0.1
// (with its symmetric kept bones the contact frame stays behind the conventional method's
// without it);
// a small study, a run without kept bones and a given weight have none or their own.
TEST(StudyRuns, ALargeStudysRunOfSymmetricKeptBonesTimesTheContactByDefault) {
  const Method proposed = method_from_code("proposed");
  const HyperParameters h = default_hyperparameters(proposed);
  EXPECT_DOUBLE_EQ(for_training_set(proposed, h, 477).w_contact, 0.1);
  EXPECT_DOUBLE_EQ(for_training_set(proposed, h, h.small_data_takes).w_contact, 0.1);
  EXPECT_DOUBLE_EQ(for_training_set(proposed, h, h.small_data_takes - 1).w_contact, 0.3);
  EXPECT_DOUBLE_EQ(for_training_set(proposed, h, 477).w_contact_near, 0.0);
  HyperParameters free = h;
  free.keep_bones = false;
  EXPECT_DOUBLE_EQ(for_training_set(proposed, free, 477).w_contact, 0.0);
  HyperParameters own = h;
  own.symmetric_bones = false;
  EXPECT_DOUBLE_EQ(for_training_set(proposed, own, 477).w_contact, 0.0);
  HyperParameters given = h;
  given.w_contact = 0.0;
  given.given = {"w_contact"};
  EXPECT_DOUBLE_EQ(for_training_set(proposed, given, 477).w_contact, 0.0);
  // The other methods' defaults have none at any size (lstm-rel lost 6 cm RMSE with it).
  for (const Method m : all_methods()) {
    if (m.type().proposed()) continue;
    EXPECT_DOUBLE_EQ(for_training_set(m, default_hyperparameters(m), 477).w_contact, 0.0)
        << method_code(m);
  }
}

// The timing term is the proposed method's on a large study, not the bones': lstm-rel or
// no-residual with symmetric bones switched on gets none (lstm-rel lost 6 cm RMSE with it).
TEST(StudyRuns, SymmetricBonesOnAnotherRelativeMethodBringNoTimingTermOnALargeStudy) {
  for (const char* code : {"lstm-rel", "no-residual"}) {
    const Method m = method_from_code(code);
    HyperParameters h = default_hyperparameters(m);
    ASSERT_TRUE(h.keep_bones) << code;
    h.symmetric_bones = true;
    h.given = {"symmetric_bones"};
    const HyperParameters used = for_training_set(m, h, 477);
    EXPECT_TRUE(used.symmetric_bones) << code;
    EXPECT_DOUBLE_EQ(used.w_contact, 0.0) << code;
    h.w_contact = 0.1;  // asked for, it holds
    h.given.insert("w_contact");
    EXPECT_DOUBLE_EQ(for_training_set(m, h, 477).w_contact, 0.1) << code;
  }
}

// A base model is pretrained without contact terms at any size unless they are given: the cached
// default base and `pairlab pretrain --like` go through one rule, so a base of 160 simulated
// takes does not get the large study's timing term.
TEST(StudyRuns, ABasePretrainedOnManyTakesHasNoContactTermUnlessGiven) {
  const Method proposed = method_from_code("proposed");
  HyperParameters h = default_hyperparameters(proposed);
  ASSERT_DOUBLE_EQ(for_training_set(proposed, h, 160).w_contact, 0.1);  // a study of 160 has it
  const HyperParameters base = for_pretraining(proposed, h, 160);
  EXPECT_DOUBLE_EQ(base.w_contact, 0.0);
  EXPECT_DOUBLE_EQ(base.w_contact_near, 0.0);
  EXPECT_FALSE(base.augment);  // the other fields the size decides: as a study's of 160
  EXPECT_EQ(base.epoch_clips, 0);
  EXPECT_DOUBLE_EQ(for_pretraining(proposed, h, 8).w_contact, 0.0);
  EXPECT_EQ(for_pretraining(proposed, h, 8).contact_temperature_m,
            HyperParameters{}.contact_temperature_m);
  h.w_contact = 0.2;
  h.w_contact_near = 0.05;
  h.given = {"w_contact", "w_contact_near"};
  const HyperParameters asked = for_pretraining(proposed, h, 160);
  EXPECT_DOUBLE_EQ(asked.w_contact, 0.2);
  EXPECT_DOUBLE_EQ(asked.w_contact_near, 0.05);
}

// On a small study the proposed method times the contact by default: the timing term at 0.3
// with a soft closest frame of 5 mm (the pilots' contact frame 7.22 -> 4.95, RMSE level); from
// small_data_takes on, the large study's 0.1 at 2 cm (the demo's). The other methods have none.
TEST(StudyRuns, ASmallStudysProposedRunTimesTheContactWithACoolTemperature) {
  const Method proposed = method_from_code("proposed");
  const HyperParameters h = default_hyperparameters(proposed);
  const HyperParameters small = for_training_set(proposed, h, 12);
  EXPECT_DOUBLE_EQ(small.w_contact, 0.3);
  EXPECT_DOUBLE_EQ(small.contact_temperature_m, 0.005);
  EXPECT_DOUBLE_EQ(small.w_contact_near, 0.0);
  const HyperParameters large = for_training_set(proposed, h, h.small_data_takes);
  EXPECT_DOUBLE_EQ(large.w_contact, 0.1);
  EXPECT_DOUBLE_EQ(large.contact_temperature_m, 0.02);
  HyperParameters given = h;  // a temperature asked for holds on a large study too
  given.given = {"contact_temperature_m"};
  EXPECT_DOUBLE_EQ(for_training_set(proposed, given, 477).contact_temperature_m, 0.005);
  for (const Method m : all_methods()) {
    if (m.type().proposed()) continue;
    EXPECT_DOUBLE_EQ(for_training_set(m, default_hyperparameters(m), 12).w_contact, 0.0)
        << method_code(m);
  }
}

// The Train page's form gives what a user sets there, as a flag does; choosing another method
// starts again from its defaults with nothing given.
TEST(StudyRuns, TheTrainPagesFormGivesTheFieldsAUserSets) {
  TrainWorkspace workspace;
  EXPECT_TRUE(workspace.hyper().given.empty());
  ASSERT_EQ(workspace.set("augment", 1.0), "");
  ASSERT_EQ(workspace.set("w_contact", 0.0), "");
  EXPECT_EQ(workspace.hyper().given, (std::set<std::string>{"augment", "w_contact"}));
  EXPECT_NE(workspace.set("epochs", -1.0), "");  // refused: not given
  EXPECT_EQ(workspace.hyper().given.count("epochs"), 0u);
  workspace.choose_method("vogt");
  EXPECT_TRUE(workspace.hyper().given.empty());
}

TEST(StudyRuns, SplitWithoutTrainingClipsIsRefusedAndWritesNothing) {
  DemoStudy demo("pairlab_trainer_empty", 4);
  Split empty;
  empty.name = "empty";
  empty.test = {demo.study.takes().front().id};
  demo.study.add_split(empty);
  try {
    train_run(demo.study,
              RunRequest{"empty", method_from_code("proposed"), tiny(), {}, simulator()});
    FAIL();
  } catch (const pairlab::RefusedInput& e) {
    EXPECT_NE(std::string(e.what()).find("no usable training clips"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(train_run(demo.study,
                         RunRequest{"nope", method_from_code("proposed"), tiny(), {}, simulator()}),
               pairlab::RefusedInput);
  EXPECT_TRUE(demo.study.runs().empty());
}

TEST(StudyRuns, GeneratedTakeIsStoredBesideTheRealOneAndOtherLayoutsAreRefused) {
  DemoStudy demo("pairlab_trainer_generate", 8);
  const RunOutcome out = train_run(
      demo.study, RunRequest{"main", method_from_code("lstm-rel"), tiny(), {}, simulator()});
  const Take real = demo.study.takes().front();
  const Model model = load_run_model(demo.study, out.run_id);
  const Id gen = generate_take(demo.study, out.model_id, model, real.id);
  const Take g = demo.study.take(gen);
  EXPECT_EQ(g.source, TakeSource::Generated);
  EXPECT_EQ(g.generated_from_take, real.id);
  EXPECT_EQ(demo.study.frame_count(gen), demo.study.frame_count(real.id));
  Model other = model;
  other.layout = "nite2";
  TakeFilter all;
  all.include_generated = true;
  const auto before = demo.study.takes(all).size();
  EXPECT_THROW(generate_take(demo.study, out.model_id, other, real.id), ModelFileError);
  EXPECT_EQ(demo.study.takes(all).size(), before);
}

}  // namespace
}  // namespace pairlab::trainer
