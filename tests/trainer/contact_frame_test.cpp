// The contact frame as the metrics define it (trainer/contact_frame.h), which the studio's
// playback markers show too: the frame of the closest approach of the annotated hands.
#include "trainer/contact_frame.h"

#include <gtest/gtest.h>

#include "annotate/suggest.h"
#include "dataset/layout.h"
#include "sim/performer.h"
#include "trainer/metrics.h"

namespace pairlab::trainer {
namespace {

// A's hand travels along x towards B's, closest at `contact`; B stands still.
Clip approach(int frames, int contact, Hand a_hand, Hand b_hand) {
  const Layout& layout = kinect_v2_layout();
  Clip clip;
  clip.input_hand = a_hand;
  clip.target_hand = b_hand;
  for (int f = 0; f < frames; ++f) {
    Pose a(layout.joint_count()), b(layout.joint_count());
    for (int j = 0; j < layout.joint_count(); ++j) {
      a.state[j] = b.state[j] = JointState::Tracked;
      a.position.col(j) = Eigen::Vector3f(0.5, 0.0, 3.0);
      b.position.col(j) = Eigen::Vector3f(-0.5, 0.0, 3.0);
    }
    const float gap = 0.05f + 0.01f * static_cast<float>(std::abs(f - contact));
    a.position.col(layout.hand_right) = Eigen::Vector3f(gap, 0.0, 3.0);
    a.position.col(layout.hand_left) = Eigen::Vector3f(gap, 0.0, 3.0);
    b.position.col(layout.hand_right) = b.position.col(layout.hand_left) =
        Eigen::Vector3f(0.0, 0.0, 3.0);
    clip.input.push_back(a);
    clip.target.push_back(b);
  }
  return clip;
}

TEST(ContactFrame, IsTheFrameOfTheClosestApproachOfTheAnnotatedHands) {
  const Clip clip = approach(40, 23, Hand::Right, Hand::Left);
  EXPECT_EQ(clip_contact_frame(kinect_v2_layout(), clip, clip.target), 23);
  const Clip both = approach(40, 11, Hand::Both, Hand::Both);
  EXPECT_EQ(clip_contact_frame(kinect_v2_layout(), both, both.target), 11);
}

TEST(ContactFrame, UnknownHandsCountNowhereAndNoneGivesMinusOne) {
  Clip clip = approach(30, 10, Hand::Right, Hand::Right);
  const int hand = kinect_v2_layout().hand_right;
  clip.input[10].state[hand] = JointState::NotTracked;
  const int f = clip_contact_frame(kinect_v2_layout(), clip, clip.target);
  EXPECT_TRUE(f == 9 || f == 11) << f;
  for (Pose& p : clip.input) p.state[hand] = JointState::NotTracked;
  EXPECT_EQ(clip_contact_frame(kinect_v2_layout(), clip, clip.target), -1);
}

TEST(ContactFrame, TheMetricsCountTheSameFrame) {
  const Clip clip = approach(40, 23, Hand::Right, Hand::Right);
  std::vector<Pose> late = clip.target;
  // A generated partner whose hand comes closest 5 frames later.
  const Clip shifted = approach(40, 28, Hand::Right, Hand::Right);
  const int hand = kinect_v2_layout().hand_right;
  for (int f = 0; f < 40; ++f) {
    const float x = shifted.input[f].position(0, hand) - clip.input[f].position(0, hand);
    late[f].position(0, hand) = -x;  // closest to A's hand at frame 28
  }
  EXPECT_EQ(clip_contact_frame(kinect_v2_layout(), clip, late), 28);
  const auto m = clip_metrics(kinect_v2_layout(), clip, late,
                              std::vector<bool>(kinect_v2_layout().joint_count(), false));
  EXPECT_DOUBLE_EQ(m.contact_frame_error, 5.0);
}

// The facing pairs of a both-hands clip closest at different frames (A's left with B's right at
// 10, A's right with B's left at 20): the clip has one contact frame, where the mean of the two
// is smallest, and it is the frame the simulator's truth would name (sim::hand_distance).
TEST(ContactFrame, ABothHandsClipHasOneContactFrameWhereTheFacingPairsTogetherAreClosest) {
  const Layout& layout = kinect_v2_layout();
  Clip clip = approach(32, 10, Hand::Both, Hand::Both);
  std::vector<double> truth_distance;
  for (int f = 0; f < 32; ++f) {
    clip.input[f].position.col(layout.hand_left) =
        Eigen::Vector3f(0.05f + 0.03f * static_cast<float>(std::abs(f - 10)), 0.0f, 3.0f);
    clip.input[f].position.col(layout.hand_right) =
        Eigen::Vector3f(0.05f + 0.05f * static_cast<float>(std::abs(f - 20)), 0.0f, 3.0f);
    truth_distance.push_back(sim::hand_distance(
        Frame{f, f / 30.0, 0, clip.input[f], clip.target[f]}, HandCombination::from_code("BB")));
  }
  EXPECT_EQ(clip_contact_frame(layout, clip, clip.target), 20);
  EXPECT_EQ(contact_frame(truth_distance), 20);
}

// One take of the simulator with both hands: the truth it stores, the suggestion and the metric
// count the same frame, whichever person is the clip's input. The suggestion's cleaning is left
// out (no median, a 3-frame quadratic fit that passes through every sample, no arrival shift):
// what it cleans is its own business, the distance it minimises is the shared one.
TEST(ContactFrame, TruthSuggestionAndMetricAgreeOnABothHandsTake) {
  const Layout& layout = kinect_v2_layout();
  const Participant a{0, "P01", 1.62, Handedness::Right, "", ""};
  const Participant b{0, "P02", 1.80, Handedness::Left, "", ""};
  sim::NoiseModel ideal;
  ideal.enabled = false;
  for (int repetition = 1; repetition <= 3; ++repetition) {
    const sim::SimulatedTake take = sim::simulate_take(sim::cell_scenario(
        a, b, HandCombination::from_code("BB"), Height::Middle, repetition, 11, ideal));
    Clip clip;
    clip.input_hand = clip.target_hand = Hand::Both;
    for (const Frame& f : take.truth) {
      clip.input.push_back(f.a);
      clip.target.push_back(f.b);
    }
    EXPECT_EQ(clip_contact_frame(layout, clip, clip.target), take.contact_frame) << repetition;
    std::swap(clip.input, clip.target);
    EXPECT_EQ(clip_contact_frame(layout, clip, clip.target), take.contact_frame) << repetition;

    annotate::SuggestOptions exact;
    exact.median_half_window = 0;
    exact.fit_half_window = 1;
    exact.arrival_m = 0.0;
    const annotate::Suggestion suggestion = annotate::suggest(layout, take.truth, exact);
    ASSERT_TRUE(suggestion.contact && suggestion.hand_a && suggestion.hand_b);
    ASSERT_EQ(suggestion.hand_a->hand, Hand::Both) << repetition;
    ASSERT_EQ(suggestion.hand_b->hand, Hand::Both) << repetition;
    EXPECT_EQ(suggestion.contact->frame, take.contact_frame) << repetition;
  }
}

}  // namespace
}  // namespace pairlab::trainer
