#include "annotate/training_set.h"

#include <gtest/gtest.h>

#include "annotate/recipe.h"
#include "annotate/records.h"
#include "tests/annotate/study_fixture.h"

namespace pairlab::annotate {
namespace {

using TrainingSetTest = testing::StudyTest;

Annotation decided(Id take, const std::string& who, bool accepted) {
  Annotation a;
  a.take_id = take;
  a.annotator = who;
  a.contact_frame = 45;
  a.hand_a = Hand::Right;
  a.hand_b = Hand::Left;
  a.trim_start = 20;
  a.trim_end = 79;
  a.accepted = accepted;
  return a;
}

TEST_F(TrainingSetTest, AcceptedAdjudicatedTakesComeCleanedTrimmedAndRenumbered) {
  const Id good = add_take("GOOD");
  const Id rejected = add_take("REJECTED");
  const Id undecided = add_take("UNDECIDED");
  const Id unannotated = add_take("NONE");
  adjudicate(study(), decided(good, "alice", true), "carol");
  adjudicate(study(), decided(rejected, "alice", false), "carol");
  save_annotation(study(), decided(undecided, "alice", true));  // not adjudicated
  add_cleaning(study(), good, swap_persons_step(), "alice");
  const auto original = study().frames(good);

  const TrainingSet set = training_set(study(), {good, rejected, undecided, unannotated});
  ASSERT_EQ(set.takes.size(), 1u);
  const LabelledTake& t = set.takes[0];
  EXPECT_EQ(t.take.key, "GOOD");
  ASSERT_EQ(t.frames.size(), 60u);
  EXPECT_EQ(t.frames.front().index, 0);
  EXPECT_DOUBLE_EQ(t.frames.front().time_s, 0.0);
  EXPECT_EQ(t.frames.front().a, original[20].b);  // swapped and trimmed
  EXPECT_EQ(t.annotation.contact_frame, 25);      // 45 in the take's numbering
  EXPECT_EQ(t.annotation.hand_a, Hand::Left);     // the swap exchanged the hands
  EXPECT_EQ(t.annotation.hand_b, Hand::Right);
  ASSERT_EQ(set.skipped.size(), 3u);
  EXPECT_EQ(set.skipped[0].reason, "rejected");
  EXPECT_EQ(set.skipped[1].reason, "no adjudicated annotation");
}

TEST_F(TrainingSetTest, AnAnnotatorsLatestVersionCanStandInForAdjudication) {
  const Id take = add_take("T1");
  save_annotation(study(), decided(take, "alice", false));
  save_annotation(study(), decided(take, "alice", true));
  TrainingSetOptions options;
  options.annotator = "alice";
  EXPECT_EQ(training_takes(study(), {take}, options).size(), 1u);
  EXPECT_TRUE(training_takes(study(), {take}).empty());
}

TEST_F(TrainingSetTest, SuggestionsAreUsedOnlyWhenAsked) {
  testing::FistBump spec;
  spec.contact = 50;
  const Id take = add_take("T1", spec);
  EXPECT_TRUE(training_takes(study(), {take}).empty());
  TrainingSetOptions options;
  options.fall_back_to_suggestion = true;
  const auto takes = training_takes(study(), {take}, options);
  ASSERT_EQ(takes.size(), 1u);
  EXPECT_EQ(takes[0].annotation.annotator, kSuggestionAnnotator);
  EXPECT_NEAR(*takes[0].annotation.contact_frame, 50, 2);
  EXPECT_EQ(takes[0].frames.size(), 90u);
}

}  // namespace
}  // namespace pairlab::annotate
