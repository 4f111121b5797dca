#include <gtest/gtest.h>

#include "backend.h"
#include "dataset/study.h"
#include "fixtures.h"

namespace pairlab {
namespace {

using testing::TempDir;

TEST(StudyStore, NewStudyHasItsInfoAndTheFifteenConditions) {
  TempDir dir;
  StudyInfo info;
  info.name = "fist bumps";
  info.sensor_height_m = 1.0;
  info.sensor_distance_m = 3.0;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), info);
  EXPECT_EQ(study.info().name, "fist bumps");
  EXPECT_EQ(study.info().schema_version, Study::schema_version());
  EXPECT_FALSE(study.info().created_at.empty());
  const auto conditions = study.conditions();
  ASSERT_EQ(conditions.size(), 15u);
  EXPECT_EQ(conditions.front().code(), "RR-high");
  EXPECT_EQ(conditions.back().code(), "BB-low");
  EXPECT_EQ(study.condition(HandCombination{Hand::Left, Hand::Right}, Height::Low).code(),
            "LR-low");
}

TEST(StudyStore, ReopenedStudyKeepsParticipantsTakesAndFrames) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  const auto frames = testing::sample_frames(40);
  Id take_id = 0;
  {
    Study study = Study::create(testing::study_at(path), {});
    auto [a, b] = testing::add_two_participants(study);
    take_id = study.add_take(testing::sample_take("t1", a, b), frames);
  }
  Study study = Study::open(testing::study_at(path));
  const auto participants = study.participants();
  ASSERT_EQ(participants.size(), 2u);
  EXPECT_EQ(participants[1].code, "P02");
  EXPECT_EQ(participants[1].handedness, Handedness::Left);
  EXPECT_DOUBLE_EQ(participants[1].height_m, 1.85);
  const Take take = study.take(take_id);
  EXPECT_EQ(take.key, "t1");
  EXPECT_EQ(take.status, TakeStatus::Complete);
  EXPECT_EQ(take.frame_count, 40);
  EXPECT_EQ(take.hands->code(), "RL");
  EXPECT_EQ(take.source_detail, "seed 7");
  EXPECT_EQ(study.frames(take_id), frames);
}

TEST(StudyStore, FramesCanBeAppendedInPiecesWhileRecording) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  auto [a, b] = testing::add_two_participants(study);
  const Id take_id = study.begin_take(testing::sample_take("t1", a, b));
  const auto all = testing::sample_frames(30);
  study.append_frames(take_id, {all.begin(), all.begin() + 10});
  study.append_frames(take_id, {all.begin() + 10, all.end()});
  EXPECT_EQ(study.frame_count(take_id), 30);
  EXPECT_EQ(study.frames(take_id), all);
}

TEST(StudyStore, AbsentPersonComesBackAbsent) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  auto [a, b] = testing::add_two_participants(study);
  auto frames = testing::sample_frames(3);
  frames[1].b = Pose(25);  // B stepped out of view
  frames[2].a = Pose();    // a pose without joints also means absent
  const Id take_id = study.add_take(testing::sample_take("t1", a, b), frames);
  const auto back = study.frames(take_id);
  EXPECT_TRUE(back[1].b.absent());
  EXPECT_FALSE(back[1].a.absent());
  EXPECT_TRUE(back[2].a.absent());
  EXPECT_EQ(back[2].a.joint_count(), 25);
}

TEST(StudyConstraints, DuplicateParticipantCodeIsRefusedByName) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  Participant p;
  p.code = "P07";
  study.add_participant(p);
  try {
    study.add_participant(p);
    FAIL() << "duplicate accepted";
  } catch (const StudyError& e) {
    EXPECT_STREQ(e.what(), "participant code 'P07' already exists");
  }
  EXPECT_EQ(study.participants().size(), 1u);
}

TEST(StudyConstraints, TakeOfUnknownParticipantIsRefused) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  auto [a, b] = testing::add_two_participants(study);
  (void)b;
  try {
    study.add_take(testing::sample_take("t1", a, 99), testing::sample_frames(2));
    FAIL() << "unknown participant accepted";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("participant 99 does not exist"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(study.takes().empty());
}

TEST(StudyConstraints, FrameOfMissingTakeIsRefused) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  EXPECT_THROW(
      {
        try {
          study.append_frames(12, testing::sample_frames(1));
        } catch (const StudyError& e) {
          EXPECT_STREQ(e.what(), "take 12 does not exist");
          throw;
        }
      },
      StudyError);
}

TEST(StudyConstraints, FrameThatSkipsAnIndexIsRefusedAndNothingOfTheBatchIsKept) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  auto [a, b] = testing::add_two_participants(study);
  const Id take_id = study.begin_take(testing::sample_take("t1", a, b));
  study.append_frames(take_id, testing::sample_frames(4));
  auto batch = testing::sample_frames(3, 25, 4);
  batch[1].index = 6;
  try {
    study.append_frames(take_id, batch);
    FAIL();
  } catch (const StudyError& e) {
    EXPECT_STREQ(e.what(), ("frame 6 of take " + std::to_string(take_id) +
                            " does not continue its frames (expected 5)")
                               .c_str());
  }
  EXPECT_EQ(study.frame_count(take_id), 4);
}

TEST(StudyConstraints, DuplicateTakeKeyAndWrongJointCountAreRefused) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  auto [a, b] = testing::add_two_participants(study);
  study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(2));
  EXPECT_THROW(study.add_take(testing::sample_take("t1", a, b), {}), StudyError);
  EXPECT_THROW(study.add_take(testing::sample_take("t2", a, b), testing::sample_frames(2, 15)),
               StudyError);
  EXPECT_EQ(study.takes().size(), 1u);
}

TEST(StudyConstraints, OnlyGeneratedTakesCanBeDeleted) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  auto [a, b] = testing::add_two_participants(study);
  const Id real = study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(5));
  Take generated = testing::sample_take("t1-gen", a, b);
  generated.source = TakeSource::Generated;
  generated.generated_from_take = real;
  const Id gen = study.add_take(generated, testing::sample_frames(5));
  Annotation note;
  note.take_id = gen;
  note.annotator = "suggested";
  note.contact_frame = 2;
  study.add_annotation(note);
  EXPECT_THROW(study.delete_take(real), StudyError);
  EXPECT_EQ(study.takes().size(), 1u);  // generated takes are hidden by default
  study.delete_take(gen);
  TakeFilter all;
  all.include_generated = true;
  EXPECT_EQ(study.takes(all).size(), 1u);
  EXPECT_EQ(study.frame_count(real), 5);
}

TEST(StudyStore, NestedTransactionFailureUndoesEverything) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  EXPECT_THROW(study.transaction([&] {
    Participant p;
    p.code = "P01";
    study.add_participant(p);
    study.transaction([&] {
      p.code = "P02";
      study.add_participant(p);
      p.code = "P01";
      study.add_participant(p);  // duplicate: throws
    });
  }),
               StudyError);
  EXPECT_TRUE(study.participants().empty());
}

TEST(StudyStore, CaughtInnerFailureKeepsTheOuterWork) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  study.transaction([&] {
    Participant p;
    p.code = "P01";
    study.add_participant(p);
    try {
      study.transaction([&] {
        p.code = "P02";
        study.add_participant(p);
        throw std::runtime_error("changed my mind");
      });
    } catch (const std::runtime_error&) {
    }
  });
  const auto participants = study.participants();
  ASSERT_EQ(participants.size(), 1u);
  EXPECT_EQ(participants[0].code, "P01");
}

TEST(StudyStore, SettingsRunsModelsAndMetricsRoundTrip) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  auto [a, b] = testing::add_two_participants(study);
  const Id take_id = study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(2));
  study.set_setting("seed", "7");
  study.set_setting("seed", "8");
  EXPECT_EQ(study.setting("seed"), "8");
  EXPECT_FALSE(study.setting("missing"));
  Split split;
  split.name = "s";
  split.test = {take_id};
  const Id split_id = study.add_split(split);
  TrainingRun run;
  run.split_id = split_id;
  run.method = "proposed";
  run.hyperparameters = R"({"hidden":64})";
  run.seed = 3;
  const Id run_id = study.add_run(run);
  run = study.run(run_id);
  run.status = RunStatus::Complete;
  run.seconds = 12.5;
  study.update_run(run);
  EXPECT_EQ(study.run(run_id).status, RunStatus::Complete);
  const std::vector<unsigned char> weights{1, 2, 3, 0, 255};
  const Id model = study.add_model(run_id, "final", weights);
  EXPECT_EQ(study.model_of_run(run_id), model);
  EXPECT_EQ(study.model_blob(model), weights);
  study.add_metrics(
      {{run_id, std::nullopt, "rmse_cm", "", 3.6}, {run_id, take_id, "rmse_cm", "", 4.1}});
  study.add_metrics({{run_id, std::nullopt, "rmse_cm", "", 3.5}});  // replaces the aggregate
  const auto metrics = study.metrics(run_id);
  ASSERT_EQ(metrics.size(), 2u);
  EXPECT_DOUBLE_EQ(metrics[0].value, 3.5);
  run.hyperparameters = "{not json";
  EXPECT_THROW(study.update_run(run), StudyError);
}

TEST(StudyStore, CleaningRecipeKeepsHistoryAndUndo) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  auto [a, b] = testing::add_two_participants(study);
  const Id take_id = study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(2));
  CleaningStep step;
  step.take_id = take_id;
  step.operation = "smooth";
  step.parameters = R"({"window":5})";
  step.annotator = "ana";
  study.add_cleaning_step(step);
  step.operation = "trim";
  study.add_cleaning_step(step);
  CleaningStep undo = study.cleaning_steps(take_id)[0];
  undo.active = false;
  study.add_cleaning_step(undo);
  EXPECT_EQ(study.cleaning_history(take_id).size(), 3u);
  const auto steps = study.cleaning_steps(take_id);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].operation, "trim");
  EXPECT_EQ(steps[0].position, 2);
}

}  // namespace
}  // namespace pairlab
