// The contact frame as the metrics define it (trainer/contact_frame.h), which the studio's
// playback markers show too: the frame of the closest approach of the annotated hands.
#include "trainer/contact_frame.h"

#include <gtest/gtest.h>

#include "dataset/layout.h"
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
  EXPECT_EQ(contact_frames(kinect_v2_layout(), clip, clip.target), std::vector<int>{23});
  const Clip both = approach(40, 11, Hand::Both, Hand::Both);
  EXPECT_EQ(contact_frames(kinect_v2_layout(), both, both.target), (std::vector<int>{11, 11}));
}

TEST(ContactFrame, UnknownHandsCountNowhereAndNoneGivesMinusOne) {
  Clip clip = approach(30, 10, Hand::Right, Hand::Right);
  const int hand = kinect_v2_layout().hand_right;
  clip.input[10].state[hand] = JointState::NotTracked;
  const int f = contact_frames(kinect_v2_layout(), clip, clip.target)[0];
  EXPECT_TRUE(f == 9 || f == 11) << f;
  for (Pose& p : clip.input) p.state[hand] = JointState::NotTracked;
  EXPECT_EQ(contact_frames(kinect_v2_layout(), clip, clip.target)[0], -1);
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
  EXPECT_EQ(contact_frames(kinect_v2_layout(), clip, late)[0], 28);
  const auto m = clip_metrics(kinect_v2_layout(), clip, late,
                              std::vector<bool>(kinect_v2_layout().joint_count(), false));
  EXPECT_DOUBLE_EQ(m.contact_frame_error, 5.0);
}

}  // namespace
}  // namespace pairlab::trainer
