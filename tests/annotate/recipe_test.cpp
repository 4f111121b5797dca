#include "annotate/recipe.h"

#include <gtest/gtest.h>

#include "tests/annotate/study_fixture.h"

namespace pairlab::annotate {
namespace {

using RecipeTest = testing::StudyTest;

TEST_F(RecipeTest, CleanedFramesReplayTheRecipeAndTheOriginalStays) {
  const Id take = add_take("T1");
  const auto original = study().frames(take);
  add_cleaning(study(), take, swap_persons_step(), "alice");
  add_cleaning(study(), take, trim_step(10, 59), "alice");
  const auto cleaned = cleaned_frames(study(), take);
  ASSERT_EQ(cleaned.size(), 50u);
  EXPECT_EQ(cleaned.front().index, 10);
  EXPECT_EQ(cleaned.front().a, original[10].b);
  EXPECT_EQ(study().frames(take), original);
}

TEST_F(RecipeTest, UndoingAStepKeepsItInTheHistory) {
  const Id take = add_take("T1");
  add_cleaning(study(), take, trim_step(10, 59), "alice");
  add_cleaning(study(), take, mirror_step(), "alice");
  const int trim_position = study().cleaning_steps(take).front().position;
  undo_cleaning(study(), take, trim_position, "bob");
  EXPECT_EQ(cleaned_frames(study(), take).size(), 90u);
  EXPECT_EQ(study().cleaning_history(take).size(), 3u);
  ASSERT_EQ(study().cleaning_steps(take).size(), 1u);
  EXPECT_EQ(study().cleaning_steps(take).front().operation, kMirror);
  EXPECT_THROW(undo_cleaning(study(), take, trim_position, "bob"), CleaningError);
}

TEST_F(RecipeTest, AStepThatCannotApplyIsRefusedAndNothingIsWritten) {
  testing::FistBump alone;
  alone.with_b = false;
  const Id solo = add_take("SOLO", alone);
  try {
    add_cleaning(study(), solo, swap_persons_step(), "alice");
    FAIL();
  } catch (const CleaningError& e) {
    EXPECT_NE(std::string(e.what()).find("take SOLO"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("only one person"), std::string::npos) << e.what();
  }
  const Id take = add_take("T1");
  add_cleaning(study(), take, trim_step(10, 59), "alice");
  // A second trim must stay inside what the first one kept.
  EXPECT_THROW(add_cleaning(study(), take, trim_step(0, 30), "alice"), CleaningError);
  EXPECT_THROW(add_cleaning(study(), take, fill_gaps_step(0), "alice"), CleaningError);
  EXPECT_EQ(rows(solo), 0u);
  EXPECT_EQ(rows(take), 1u);
}

TEST_F(RecipeTest, SmoothingParametersAreStoredWithTheStep) {
  const Id take = add_take("T1");
  SmoothingParameters euro;
  euro.filter = "one-euro";
  euro.min_cutoff_hz = 2.0;
  add_cleaning(study(), take, smooth_step(euro), "alice");
  const auto stored = study().cleaning_steps(take).front();
  EXPECT_EQ(stored.operation, kSmooth);
  EXPECT_DOUBLE_EQ(SmoothingParameters::from_json(stored.parameters).min_cutoff_hz, 2.0);
  EXPECT_EQ(stored.annotator, "alice");
}

TEST_F(RecipeTest, MirroredTakeReadsTheAnnotationWithHandsSwapped) {
  const Id take = add_take("T1");
  add_cleaning(study(), take, mirror_step(), "alice");
  Annotation a;
  a.take_id = take;
  a.annotator = "alice";
  a.hand_a = Hand::Right;
  a.hand_b = Hand::Left;
  const auto view = cleaned_annotation(study(), a);
  EXPECT_EQ(view.hand_a, Hand::Left);
  EXPECT_EQ(view.hand_b, Hand::Right);
}

}  // namespace
}  // namespace pairlab::annotate
