// Where a take stands in annotation, as the studio's lists show it (annotate/review.h).
#include "annotate/review.h"

#include <gtest/gtest.h>

#include "annotate/records.h"
#include "annotate/suggest_study.h"
#include "tests/annotate/study_fixture.h"

namespace pairlab::annotate {
namespace {

using testing::FistBump;
using testing::StudyTest;

Annotation by(Id take, const std::string& who, int contact, std::optional<bool> accepted) {
  Annotation a;
  a.take_id = take;
  a.annotator = who;
  a.contact_frame = contact;
  a.hand_a = Hand::Right;
  a.hand_b = Hand::Right;
  a.accepted = accepted;
  return a;
}

class Review : public StudyTest {};

TEST_F(Review, TheAnnotatorsOwnVersionSpeaksElseThePersonsNotTheSuggestion) {
  const Id take = add_take("t1");
  EXPECT_EQ(review_take(study().annotation_history(take), "ana").state, ReviewState::Unannotated);
  suggest_and_save(study(), {study().take(take)});
  auto r = review_take(study().annotation_history(take), "ana");
  EXPECT_EQ(r.state, ReviewState::Unannotated);  // a suggestion is nobody's decision
  ASSERT_TRUE(r.suggested_contact);
  save_annotation(study(), by(take, "ben", 45, false));
  r = review_take(study().annotation_history(take), "ana");
  EXPECT_EQ(r.state, ReviewState::Rejected);  // ben's, as ana has none
  save_annotation(study(), by(take, "ana", 45, true));
  r = review_take(study().annotation_history(take), "ana");
  EXPECT_EQ(r.state, ReviewState::Accepted);
  EXPECT_TRUE(r.disagreement);  // ben rejected what ana accepted
  EXPECT_EQ(review_take(study().annotation_history(take), "ben").state, ReviewState::Rejected);
}

TEST_F(Review, PeopleWhoseContactsAreFarApartDisagree) {
  const Id take = add_take("t1");
  save_annotation(study(), by(take, "ana", 40, true));
  save_annotation(study(), by(take, "ben", 60, true));
  EXPECT_TRUE(review_takes(study(), study().takes(), "ana").at(take).disagreement);
}

TEST_F(Review, AnAdjudicationSettlesTheTakeForEveryoneAndItsVersionSpeaks) {
  const Id take = add_take("t1");
  save_annotation(study(), by(take, "ana", 40, true));
  save_annotation(study(), by(take, "ben", 60, false));
  auto r = review_take(study().annotation_history(take), "ana");
  EXPECT_EQ(r.settlement, Settlement::Disagreement);
  EXPECT_EQ(settlement_mark(r.settlement), "!");
  // Carol decides for ben's version: every annotator's list now reads "=" and ben's values,
  // ana's (the losing) version included.
  adjudicate(study(), *study().current_annotation(take, "ben"), "carol");
  for (const char* me : {"ana", "ben", "carol", ""}) {
    r = review_take(study().annotation_history(take), me);
    EXPECT_EQ(r.settlement, Settlement::Adjudicated) << me;
    EXPECT_EQ(settlement_mark(r.settlement), "=") << me;
    EXPECT_FALSE(r.disagreement) << me;
    ASSERT_TRUE(r.speaking) << me;
    EXPECT_EQ(r.speaking->contact_frame, 60) << me;
    EXPECT_EQ(r.state, ReviewState::Rejected) << me;
  }
  // Ana's word after the adjudication is hers to see; the take stays adjudicated.
  save_annotation(study(), by(take, "ana", 41, true));
  r = review_take(study().annotation_history(take), "ana");
  EXPECT_EQ(r.speaking->contact_frame, 41);
  EXPECT_EQ(r.settlement, Settlement::Adjudicated);
  EXPECT_EQ(review_take(study().annotation_history(take), "ben").speaking->contact_frame, 60);
  // A later version of carol's without the mark withdraws the adjudication, as the store says.
  save_annotation(study(), by(take, "carol", 60, false));
  EXPECT_FALSE(study().adjudicated_annotation(take));
  EXPECT_EQ(review_take(study().annotation_history(take), "ben").settlement,
            Settlement::Disagreement);
}

TEST_F(Review, AnnotatedHandsThatDifferFromThePlanAreNamed) {
  FistBump spec;
  spec.hand_a = Hand::Left;
  spec.hand_b = Hand::Left;
  const Id take = add_take("t1", spec);
  Annotation a = by(take, "ana", 45, std::nullopt);
  a.hand_a = Hand::Both;
  a.hand_b = Hand::Both;
  EXPECT_EQ(hands_differ_from_plan(study().take(take), a), "annotated BB, planned LL");
  a.hand_a = a.hand_b = Hand::Left;
  EXPECT_FALSE(hands_differ_from_plan(study().take(take), a));
}

class SuggestStudy : public StudyTest {};

TEST_F(SuggestStudy, StoresOneVersionPerTakeAndNothingWhenRunAgain) {
  add_take("t1");
  add_take("t2");
  std::vector<std::pair<int, int>> calls;
  auto report = suggest_and_save(study(), takes_to_suggest(study()),
                                 [&](int done, int total) { calls.emplace_back(done, total); });
  EXPECT_EQ(report.saved, 2);
  EXPECT_FALSE(report.stopped);
  EXPECT_EQ(calls, (std::vector<std::pair<int, int>>{{1, 2}, {2, 2}}));
  report = suggest_and_save(study(), takes_to_suggest(study()));
  EXPECT_EQ(report.saved, 0);
  EXPECT_EQ(report.takes.size(), 2u);
}

TEST_F(SuggestStudy, AStopKeepsTheTakesDoneAndLeavesTheRest) {
  const Id first = add_take("t1");
  const Id second = add_take("t2");
  std::stop_source stop;
  const auto report = suggest_and_save(
      study(), takes_to_suggest(study()), [&](int, int) { stop.request_stop(); }, stop.get_token());
  EXPECT_TRUE(report.stopped);
  EXPECT_EQ(report.takes.size(), 1u);
  EXPECT_TRUE(study().current_annotation(first, kSuggestionAnnotator));
  EXPECT_FALSE(study().current_annotation(second, kSuggestionAnnotator));
}

}  // namespace
}  // namespace pairlab::annotate
