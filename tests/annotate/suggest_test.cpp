#include "annotate/suggest.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/annotate/fist_bump.h"

namespace pairlab::annotate {
namespace {

using testing::FistBump;
using testing::make_fist_bump;

TEST(Suggest, FindsTheContactFrameAndHandsOfEveryCombination) {
  for (const auto& hands : HandCombination::all()) {
    FistBump spec;
    spec.hand_a = hands.a;
    spec.hand_b = hands.b;
    spec.contact = 47;
    spec.jitter_m = 0.008;
    const auto s = suggest(kinect_v2_layout(), make_fist_bump(spec));
    ASSERT_TRUE(s.contact);
    EXPECT_NEAR(s.contact->frame, 47, 2) << hands.code();
    ASSERT_TRUE(s.hand_a && s.hand_b);
    EXPECT_EQ(s.hand_a->hand, hands.a) << hands.code();
    EXPECT_EQ(s.hand_b->hand, hands.b) << hands.code();
    EXPECT_GT(s.contact->confidence, 0.5) << hands.code();
    EXPECT_LE(s.contact->confidence, 1.0);
  }
}

TEST(Suggest, SurvivesALostHandAroundContactAndAGlitch) {
  FistBump spec;
  spec.contact = 40;
  spec.jitter_m = 0.008;
  auto frames = make_fist_bump(spec);
  const int hand = kinect_v2_layout().hand_right;
  for (int f = 38; f < 42; ++f) frames[f].a.state[hand] = JointState::NotTracked;
  frames[70].a.position.col(hand) = frames[70].b.position.col(hand);  // a one-frame jump
  const auto s = suggest(kinect_v2_layout(), frames);
  ASSERT_TRUE(s.contact);
  EXPECT_NEAR(s.contact->frame, 40, 2);
  EXPECT_EQ(s.hand_a->hand, Hand::Right);
}

TEST(Suggest, NoContactWithoutThePartner) {
  FistBump spec;
  spec.with_b = false;
  const auto s = suggest(kinect_v2_layout(), make_fist_bump(spec));
  EXPECT_FALSE(s.contact);
  EXPECT_FALSE(suggest(kinect_v2_layout(), {}).contact);
}

TEST(Suggest, SuggestionAnnotationIsUnderTheReservedNameWithTheLowestConfidence) {
  const auto s = suggest(kinect_v2_layout(), make_fist_bump({}));
  const Annotation a = suggestion_annotation(7, s);
  EXPECT_EQ(a.annotator, kSuggestionAnnotator);
  EXPECT_EQ(a.take_id, 7);
  EXPECT_EQ(a.contact_frame, s.contact->frame);
  EXPECT_DOUBLE_EQ(a.confidence,
                   std::min({s.contact->confidence, s.hand_a->confidence, s.hand_b->confidence}));
}

}  // namespace
}  // namespace pairlab::annotate
