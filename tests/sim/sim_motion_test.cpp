// The simulated fist bump pinned physically: bodies stay rigid, the named hands meet at the
// true contact, motion stays within human limits, timing and heights follow the condition.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "dataset/layout.h"
#include "sim/performer.h"
#include "sim_support.h"

namespace pairlab::sim {
namespace {

using testing::Cell;
using testing::joint;
using testing::person;
using testing::study_people;

using testing::sample_takes;

std::string name(const Cell& cell) {
  return study_people()[cell.a].code + "-" + study_people()[cell.b].code + " " + cell.hands.code() +
         "-" + height_code(cell.height);
}

TEST(SimulatedMotion, BoneLengthsStayConstantInTruth) {
  const Layout& layout = kinect_v2_layout();
  for (const auto& [cell, take] : sample_takes()) {
    for (int who = 0; who < 2; ++who) {
      const Body body = body_of(study_people()[who == 0 ? cell.a : cell.b], testing::kStudySeed);
      const std::vector<double> expected = body.bone_lengths();
      double worst = 0;
      for (const Frame& frame : take.truth) {
        for (auto [parent, child] : layout.bones()) {
          const Pose& pose = person(frame, who);
          const double length = (joint(pose, child) - joint(pose, parent)).norm();
          worst = std::max(worst, std::abs(length - expected[child]));
        }
      }
      EXPECT_LT(worst, 1e-5) << name(cell) << " person " << who;
    }
  }
}

TEST(SimulatedMotion, NamedHandsMeetAtTheTrueContactFrame) {
  for (const auto& [cell, take] : sample_takes()) {
    const Frame& contact = take.truth.at(take.contact_frame);
    for (auto [side_a, side_b] : testing::contact_pairs(cell.hands)) {
      const double d = (joint(contact.a, testing::hand_joint(side_a)) -
                        joint(contact.b, testing::hand_joint(side_b)))
                           .norm();
      EXPECT_LT(d, 0.04) << name(cell);
    }
    EXPECT_EQ(take.contact_frame, static_cast<int>(std::lround(take.contact_time_s * 30.0)))
        << name(cell);
    // The fists are apart before and after: the contact is a meeting, not a resting place.
    EXPECT_GT(hand_distance(take.truth.front(), cell.hands), 0.3) << name(cell);
    EXPECT_GT(hand_distance(take.truth.back(), cell.hands), 0.3) << name(cell);
    EXPECT_EQ(take.hands, cell.hands);
  }
}

TEST(SimulatedMotion, TheHandThatIsNotNamedStaysAway) {
  for (const auto& [cell, take] : sample_takes()) {
    if (cell.hands.a == Hand::Both) continue;
    const Side used[2] = {cell.hands.a == Hand::Left ? Side::Left : Side::Right,
                          cell.hands.b == Hand::Left ? Side::Left : Side::Right};
    const Frame& contact = take.truth.at(take.contact_frame);
    const Eigen::Vector3d meeting = 0.5 * (joint(contact.a, testing::hand_joint(used[0])) +
                                           joint(contact.b, testing::hand_joint(used[1])));
    for (int who = 0; who < 2; ++who) {
      const int idle_hand = testing::hand_joint(used[who] == Side::Left ? Side::Right : Side::Left);
      EXPECT_GT((joint(person(contact, who), idle_hand) - meeting).norm(), 0.25) << name(cell);
      // It hangs at the side: it never rises far from where it started.
      const double start_y = joint(person(take.truth.front(), who), idle_hand).y();
      for (const Frame& frame : take.truth) {
        EXPECT_LT(std::abs(joint(person(frame, who), idle_hand).y() - start_y), 0.08)
            << name(cell) << " frame " << frame.index;
      }
    }
  }
}

TEST(SimulatedMotion, JointSpeedsStayWithinHumanLimits) {
  double fastest_hand = 0;
  for (const auto& [cell, take] : sample_takes()) {
    double peak_named = 0;
    for (std::size_t f = 1; f < take.truth.size(); ++f) {
      const double dt = take.truth[f].time_s - take.truth[f - 1].time_s;
      for (int who = 0; who < 2; ++who) {
        for (int j = 0; j < kJoints; ++j) {
          const double step =
              (joint(person(take.truth[f], who), j) - joint(person(take.truth[f - 1], who), j))
                  .norm();
          ASSERT_LT(step, 0.20) << name(cell) << " joint " << j << " frame " << f;
          if (j == kHandLeft || j == kHandRight) {
            fastest_hand = std::max(fastest_hand, step / dt);
            peak_named = std::max(peak_named, step / dt);
          }
        }
      }
    }
    EXPECT_GT(peak_named, 0.8) << name(cell);  // a reach, not a drift
  }
  EXPECT_LT(fastest_hand, 5.0);
}

// First frame at which a person's named hand has left its resting place by 3 cm.
int onset_frame(const SimulatedTake& take, int who) {
  const Hand hand = who == 0 ? take.hands.a : take.hands.b;
  std::vector<int> joints;
  if (hand != Hand::Right) joints.push_back(kHandLeft);
  if (hand != Hand::Left) joints.push_back(kHandRight);
  for (const Frame& frame : take.truth) {
    for (int j : joints) {
      if ((joint(person(frame, who), j) - joint(person(take.truth.front(), who), j)).norm() > 0.03)
        return frame.index;
    }
  }
  return -1;
}

TEST(SimulatedMotion, FollowerStartsAfterTheLeaderByAHumanReactionDelay) {
  std::set<int> leaders;
  for (const auto& [cell, take] : sample_takes()) {
    leaders.insert(take.leader);
    EXPECT_GE(take.reaction_delay_s, 0.15) << name(cell);
    EXPECT_LE(take.reaction_delay_s, 0.30) << name(cell);
    const int lead = onset_frame(take, take.leader);
    const int follow = onset_frame(take, 1 - take.leader);
    ASSERT_GE(lead, 0);
    ASSERT_GE(follow, 0);
    const double measured = (follow - lead) / 30.0;
    EXPECT_GT(measured, 0.05) << name(cell);
    // Onsets are seen through a 3 cm threshold on profiles of different speeds: +-4 frames.
    EXPECT_NEAR(measured, take.reaction_delay_s, 0.135) << name(cell);
    EXPECT_NEAR(take.onset_s[1 - take.leader] - take.onset_s[take.leader], take.reaction_delay_s,
                0.031)
        << name(cell);
  }
  EXPECT_EQ(leaders.size(), 2u);  // sometimes A leads, sometimes B
}

TEST(SimulatedMotion, HeightConditionOrdersTheContactHeights) {
  std::map<std::string, std::map<Height, double>> by_pair;
  for (const auto& [cell, take] : sample_takes()) {
    const Frame& contact = take.truth.at(take.contact_frame);
    double y = 0;
    const auto pairs = testing::contact_pairs(cell.hands);
    for (auto [sa, sb] : pairs) {
      y += joint(contact.a, testing::hand_joint(sa)).y() +
           joint(contact.b, testing::hand_joint(sb)).y();
    }
    y /= 2.0 * pairs.size();
    by_pair[study_people()[cell.a].code + study_people()[cell.b].code + cell.hands.code()]
           [cell.height] = y;
    // Relative to the two bodies: high is about head level, low below the chest.
    const double floor = -1.0;
    const double mean_height =
        0.5 * (study_people()[cell.a].height_m + study_people()[cell.b].height_m);
    const double relative = (y - floor) / mean_height;
    if (cell.height == Height::High) {
      EXPECT_GT(relative, 0.84) << name(cell);
    } else if (cell.height == Height::Middle) {
      EXPECT_NEAR(relative, 0.725, 0.07) << name(cell);
    } else {
      EXPECT_LT(relative, 0.63) << name(cell);
    }
  }
  for (const auto& [pair, heights] : by_pair) {
    EXPECT_GT(heights.at(Height::High), heights.at(Height::Middle) + 0.1) << pair;
    EXPECT_GT(heights.at(Height::Middle), heights.at(Height::Low) + 0.1) << pair;
  }
}

TEST(SimulatedMotion, PersonsStayInTheSensorsRangeAndOnTheFloor) {
  for (const auto& [cell, take] : sample_takes()) {
    for (const Frame& frame : take.truth) {
      for (int who = 0; who < 2; ++who) {
        for (int j = 0; j < kJoints; ++j) {
          const Eigen::Vector3d p = joint(person(frame, who), j);
          ASSERT_GT(p.z(), 0.5) << name(cell);
          ASSERT_LT(p.z(), 4.5) << name(cell);
          ASSERT_LT(std::abs(p.x()),
                    p.z() * std::tan(35.0 * M_PI / 180.0));  // 70 deg field of view
          ASSERT_GT(p.y(), -1.0) << name(cell) << " joint " << j << " below the floor";
        }
      }
      // A on the sensor's left (+x), B on its right, never swapping.
      EXPECT_GT(joint(frame.a, kSpineBase).x(), joint(frame.b, kSpineBase).x() + 0.6);
    }
  }
}

TEST(SimulatedMotion, TakesHaveIdleBeforeAndAfterTheBump) {
  for (const auto& [cell, take] : sample_takes()) {
    const int n = static_cast<int>(take.truth.size());
    EXPECT_GE(n, 90) << name(cell);
    EXPECT_LE(n, 150) << name(cell);
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(take.truth[i].index, i);
      EXPECT_DOUBLE_EQ(take.truth[i].time_s, i / 30.0);
      EXPECT_EQ(take.frames[i].index, i);
    }
    EXPECT_GT(std::min(take.onset_s[0], take.onset_s[1]), 0.75) << name(cell);
    // The last 0.7 s: hands back at rest, only sway left.
    for (int who = 0; who < 2; ++who) {
      for (int j : {kHandLeft, kHandRight}) {
        const Eigen::Vector3d end = joint(person(take.truth.back(), who), j);
        for (int i = n - 21; i < n; ++i) {
          EXPECT_LT((joint(person(take.truth[i], who), j) - end).norm(), 0.03) << name(cell);
        }
      }
    }
  }
}

TEST(SimulatedMotion, BothLeanTowardTheirPartnerForTheBump) {
  for (const auto& [cell, take] : sample_takes()) {
    const Frame& start = take.truth.front();
    const Frame& contact = take.truth.at(take.contact_frame);
    // A faces -x, B faces +x.
    EXPECT_LT(joint(contact.a, kSpineShoulder).x(), joint(start.a, kSpineShoulder).x() - 0.01);
    EXPECT_GT(joint(contact.b, kSpineShoulder).x(), joint(start.b, kSpineShoulder).x() + 0.01);
  }
}

TEST(SimulatedMotion, RepetitionsOfACellVary) {
  std::set<int> contact_frames;
  std::vector<Eigen::Vector3d> meetings;
  for (int repetition = 1; repetition <= 6; ++repetition) {
    const SimulatedTake take = testing::take_of(
        {0, 1, HandCombination::from_code("RR"), Height::Middle, repetition}, testing::no_noise());
    contact_frames.insert(take.contact_frame);
    meetings.push_back(joint(take.truth.at(take.contact_frame).a, kHandRight));
  }
  EXPECT_GE(contact_frames.size(), 3u);
  double spread = 0;
  for (const auto& m : meetings) spread = std::max(spread, (m - meetings.front()).norm());
  EXPECT_GT(spread, 0.02);
  EXPECT_LT(spread, 0.3);
}

TEST(SimulatedMotion, BothHandsMeetAtOnceInABothHandsBump) {
  const SimulatedTake take =
      testing::take_of({2, 5, HandCombination::from_code("BB"), Height::High, 2});
  const Frame& contact = take.truth.at(take.contact_frame);
  const double left_right = (joint(contact.a, kHandLeft) - joint(contact.b, kHandRight)).norm();
  const double right_left = (joint(contact.a, kHandRight) - joint(contact.b, kHandLeft)).norm();
  EXPECT_LT(left_right, 0.04);
  EXPECT_LT(right_left, 0.04);
  // The two meeting points are apart, about a shoulder width.
  EXPECT_GT((joint(contact.a, kHandLeft) - joint(contact.a, kHandRight)).norm(), 0.2);
}

}  // namespace
}  // namespace pairlab::sim
