#include "annotate/suggest.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dataset/contact_frame.h"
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

// A tracker that cannot see a hand reports it Inferred, and where: the far hand's votes come
// from the near fist (so it is placed beside it), or the far arm behind the trunk is left
// hanging. The plan then says which hands were used.
void mislabel_far_hand_at_near_fist(std::vector<Frame>& frames, Hand near, Hand far) {
  const Layout& layout = kinect_v2_layout();
  const int from = near == Hand::Left ? layout.hand_left : layout.hand_right;
  const int to = far == Hand::Left ? layout.hand_left : layout.hand_right;
  for (Frame& f : frames) {
    f.a.position.col(to) = f.a.position.col(from) + Eigen::Vector3f(0.0f, 0.03f, 0.02f);
    f.a.state[to] = JointState::Inferred;
  }
}

// An RR bump whose A has its left hand reported beside its right fist.
std::vector<Frame> bump_with_far_hand_at_the_fist() {
  FistBump spec;
  spec.contact = 47;
  spec.jitter_m = 0.008;
  auto frames = make_fist_bump(spec);
  mislabel_far_hand_at_near_fist(frames, Hand::Right, Hand::Left);
  return frames;
}

TEST(Suggest, ThePlannedHandDecidesWhereTheTrackerPutAnUnseenHandAtTheFist) {
  const auto frames = bump_with_far_hand_at_the_fist();
  const auto unplanned = suggest(kinect_v2_layout(), frames);
  ASSERT_TRUE(unplanned.hand_a);
  EXPECT_EQ(unplanned.hand_a->hand, Hand::Both);  // what the evidence alone says
  const auto planned = suggest(kinect_v2_layout(), frames, {}, HandCombination{});
  ASSERT_TRUE(planned.hand_a && planned.hand_b && planned.contact);
  EXPECT_EQ(planned.hand_a->hand, Hand::Right);
  EXPECT_TRUE(planned.hand_a->from_plan);
  EXPECT_LE(planned.hand_a->confidence, 0.4);
  EXPECT_EQ(planned.hand_b->hand, Hand::Right);
  EXPECT_FALSE(planned.hand_b->from_plan);
  EXPECT_NEAR(planned.contact->frame, 47, 2);
}

TEST(Suggest, ThePlannedBothHandsDecideWhereTheFarHandIsLeftHangingUnseen) {
  FistBump spec;
  spec.hand_a = Hand::Both;
  spec.hand_b = Hand::Both;
  spec.contact = 47;
  spec.jitter_m = 0.008;
  auto frames = make_fist_bump(spec);
  const auto rest = make_fist_bump(FistBump{});  // the same persons, A's left hand hanging
  const Layout& layout = kinect_v2_layout();
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (const char* part : {"HandLeft", "WristLeft", "HandTipLeft", "ThumbLeft", "ElbowLeft"}) {
      const int j = layout.index_of(part);
      frames[f].a.position.col(j) = rest[f].a.position.col(j);
      frames[f].a.state[j] = JointState::Inferred;
    }
  }
  EXPECT_EQ(suggest(layout, frames).hand_a->hand, Hand::Right);
  const auto planned = suggest(layout, frames, {}, HandCombination{Hand::Both, Hand::Both});
  EXPECT_EQ(planned.hand_a->hand, Hand::Both);
  EXPECT_EQ(planned.hand_b->hand, Hand::Both);
}

// A tracker losing one pair of two-handed fists where their pixels merge: A's right hand,
// Inferred, stalls 12 cm short of B's left through the contact and dips onto it as the fists part.
// The mean of both pairs then has its minimum four frames late; the pair kept Tracked times it.
TEST(Suggest, BothHandsAreTimedOnThePairTheTrackerKeptThroughTheContact) {
  FistBump spec;
  spec.hand_a = Hand::Both;
  spec.hand_b = Hand::Both;
  spec.contact = 47;
  spec.jitter_m = 0.004;
  auto frames = make_fist_bump(spec);
  const Layout& layout = kinect_v2_layout();
  const Eigen::Vector3f toward_a(1, 0, 0);  // A stands at +x
  for (int f = 42; f <= 54; ++f) {
    const float short_of_b = f <= 50 ? 0.12f : 0.03f;
    frames[f].a.position.col(layout.hand_right) =
        frames[f].b.position.col(layout.hand_left) + short_of_b * toward_a;
    frames[f].a.state[layout.hand_right] = JointState::Inferred;
  }
  std::vector<double> mean(frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f)
    mean[f] = named_hands_distance(layout, frames[f].a, frames[f].b, Hand::Both, Hand::Both);
  ASSERT_GE(contact_frame(mean), 50);
  SuggestOptions both_pairs;  // timing on the mean of both pairs whatever their tracking
  both_pairs.pair_tracked_margin = 2.0;
  both_pairs.pair_closer_m = 10.0;
  both_pairs.wrist_share = 0.0;  // on the hand joints alone, which this tracker moved
  EXPECT_GE(suggest(layout, frames, both_pairs).contact->frame, 50);

  const auto s = suggest(layout, frames);
  ASSERT_TRUE(s.contact);
  EXPECT_NEAR(s.contact->frame, 47, 2);
  EXPECT_EQ(s.hand_a->hand, Hand::Both);
  EXPECT_EQ(s.hand_b->hand, Hand::Both);
}

// The fists of a bump held for ten frames, where a depth tracker's hand joints drift
// together (both fists' pixels merge into one blob and each hand joint is drawn toward its
// middle: seed 42, P07-P08-RL-high, the tracked hands 6.5 to 2.5 cm apart while the truth's
// went from 2.4 to 5.7 and the wrists held). The hand joints alone come closest at the end of
// the hold and the contact is found late; the point halfway to the wrists drifts half as far,
// within the arrival's band.
std::vector<Frame> bump_held_with_hands_drifting_together(int contact, int hold, float drift_m) {
  FistBump spec;
  spec.contact = contact;
  auto frames = make_fist_bump(spec);
  const Layout& layout = kinect_v2_layout();
  std::vector<Frame> held(frames.begin(), frames.begin() + contact + 1);
  for (int k = 1; k <= hold; ++k) {
    Frame f = frames[contact];
    Eigen::Vector3f b_to_a =
        f.a.position.col(layout.hand_right) - f.b.position.col(layout.hand_right);
    b_to_a.normalize();
    const float each = 0.5f * drift_m * static_cast<float>(k) / static_cast<float>(hold);
    f.a.position.col(layout.hand_right) -= each * b_to_a;
    f.b.position.col(layout.hand_right) += each * b_to_a;
    held.push_back(f);
  }
  held.insert(held.end(), frames.begin() + contact + 1, frames.end());
  for (std::size_t i = 0; i < held.size(); ++i) {
    held[i].index = static_cast<int>(i);
    held[i].time_s = static_cast<double>(i) / 30.0;
  }
  return held;
}

TEST(Suggest, TheContactIsTimedOnTheFistsWhereTheirHandJointsDriftTogetherInTheHold) {
  const int contact = 40;
  const auto frames = bump_held_with_hands_drifting_together(contact, 10, 0.02f);
  SuggestOptions hands_only;
  hands_only.wrist_share = 0.0;
  ASSERT_GE(suggest(kinect_v2_layout(), frames, hands_only).contact->frame, contact + 3);
  const auto s = suggest(kinect_v2_layout(), frames);
  ASSERT_TRUE(s.contact);
  EXPECT_NEAR(s.contact->frame, contact, 2);
  // What is reported and plotted stays the hand joints' distance.
  EXPECT_NEAR(s.contact->distance_m, 0.08, 0.01);
}

TEST(Suggest, HandsOtherThanThePlannedOnesAreFoundWhereTheirJointsAreTracked) {
  struct Case {
    HandCombination performed, planned;
  };
  for (const Case& c : {Case{{Hand::Left, Hand::Right}, {Hand::Right, Hand::Right}},
                        Case{{Hand::Right, Hand::Left}, {Hand::Left, Hand::Left}},
                        Case{{Hand::Right, Hand::Right}, {Hand::Both, Hand::Both}},
                        Case{{Hand::Both, Hand::Both}, {Hand::Left, Hand::Right}}}) {
    FistBump spec;
    spec.hand_a = c.performed.a;
    spec.hand_b = c.performed.b;
    spec.contact = 47;
    spec.jitter_m = 0.008;
    const auto s = suggest(kinect_v2_layout(), make_fist_bump(spec), {}, c.planned);
    ASSERT_TRUE(s.hand_a && s.hand_b && s.contact);
    EXPECT_EQ(s.hand_a->hand, c.performed.a)
        << c.performed.code() << " planned " << c.planned.code();
    EXPECT_EQ(s.hand_b->hand, c.performed.b)
        << c.performed.code() << " planned " << c.planned.code();
    EXPECT_FALSE(s.hand_a->from_plan || s.hand_b->from_plan);
    EXPECT_NEAR(s.contact->frame, 47, 2) << c.performed.code();
  }
}

TEST(Suggest, OnePersonWithBothHandsAgainstASingleHandIsTakenBackToThePlan) {
  // The protocol has both persons use both hands or neither: A's left hand, Tracked but placed
  // at the fist by the tracker, is not enough to report A with both hands against B's one.
  auto frames = bump_with_far_hand_at_the_fist();
  for (Frame& f : frames) f.a.state[kinect_v2_layout().hand_left] = JointState::Tracked;
  EXPECT_EQ(suggest(kinect_v2_layout(), frames).hand_a->hand, Hand::Both);
  const auto planned = suggest(kinect_v2_layout(), frames, {}, HandCombination{});
  EXPECT_EQ(planned.hand_a->hand, Hand::Right);
  EXPECT_EQ(planned.hand_b->hand, Hand::Right);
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
