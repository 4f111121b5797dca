#include "dataset/pair_assignment.h"

#include <gtest/gtest.h>

#include "dataset/errors.h"

namespace pairlab {
namespace {

constexpr long long kFrameUs = 33369;

// A standing person: every joint of the nite2 layout near (x, 1.0, z).
Pose person_at(float x, float z) {
  const Layout& layout = nite2_layout();
  Pose pose(layout.joint_count());
  for (int j = 0; j < layout.joint_count(); ++j) {
    pose.position.col(j) = Eigen::Vector3f(x + 0.01f * static_cast<float>(j % 3), 1.0f, z);
    pose.state[j] = JointState::Tracked;
  }
  return pose;
}

BodyFrame frame_with(long long sequence, std::vector<TrackedBody> bodies) {
  BodyFrame frame;
  frame.sequence = sequence;
  frame.device_time_us = sequence * kFrameUs;
  frame.host_time_us = 1000000 + sequence * kFrameUs;
  frame.bodies = std::move(bodies);
  return frame;
}

float centre_x(const Pose& pose) {
  return body_centre(pose)->x();
}

TEST(PairAssignment, PersonAIsTheOneOnThePlansSide) {
  PairAssigner assigner(nite2_layout());
  auto out =
      assigner.assign(frame_with(0, {{7, person_at(-0.5f, 3.0f)}, {9, person_at(0.5f, 3.0f)}}));
  EXPECT_EQ(out.body_a, 9);
  EXPECT_EQ(out.body_b, 7);
  EXPECT_GT(centre_x(out.frame.a), 0.0f);
  EXPECT_FALSE(assigner.report().flagged());

  PairAssignmentOptions mirrored;
  mirrored.a_side = -1;
  PairAssigner other(nite2_layout(), mirrored);
  out = other.assign(frame_with(0, {{7, person_at(-0.5f, 3.0f)}, {9, person_at(0.5f, 3.0f)}}));
  EXPECT_EQ(out.body_a, 7);
}

TEST(PairAssignment, TrackerSwappingIdsDoesNotSwapThePeople) {
  PairAssigner assigner(nite2_layout());
  for (int f = 0; f < 10; ++f) {
    assigner.assign(frame_with(f, {{1, person_at(0.5f, 3.0f)}, {2, person_at(-0.5f, 3.0f)}}));
  }
  // The tracker now calls the person on the left 2 and the one on the right 1.
  auto out =
      assigner.assign(frame_with(10, {{2, person_at(0.51f, 3.0f)}, {1, person_at(-0.49f, 3.0f)}}));
  EXPECT_EQ(out.body_a, 2);
  EXPECT_GT(centre_x(out.frame.a), 0.0f);
  EXPECT_LT(centre_x(out.frame.b), 0.0f);
  EXPECT_EQ(assigner.report().id_changes, 2);
}

TEST(PairAssignment, PeopleWhoCrossOverKeepTheirLetters) {
  // Continuity beats side: A walks from +x to -x past B in small steps.
  PairAssigner assigner(nite2_layout());
  for (int f = 0; f <= 20; ++f) {
    const float ax = 0.5f - 0.05f * static_cast<float>(f);
    auto out =
        assigner.assign(frame_with(f, {{1, person_at(ax, 2.5f)}, {2, person_at(-0.5f, 3.5f)}}));
    ASSERT_EQ(out.body_a, 1) << "frame " << f;
  }
}

TEST(PairAssignment, PersonReenteringWithNewIdIsFoundByWhereTheyStand) {
  PairAssigner assigner(nite2_layout());
  int f = 0;
  for (; f < 10; ++f) {
    assigner.assign(frame_with(f, {{1, person_at(0.5f, 3.0f)}, {2, person_at(-0.5f, 3.0f)}}));
  }
  // B leaves for a second (30 frames), then comes back as body 5, a little off where they were.
  for (; f < 40; ++f) {
    auto out = assigner.assign(frame_with(f, {{1, person_at(0.5f, 3.0f)}}));
    EXPECT_EQ(out.body_a, 1);
    EXPECT_EQ(out.body_b, -1);
    EXPECT_TRUE(out.frame.b.absent());
  }
  auto out =
      assigner.assign(frame_with(f, {{1, person_at(0.5f, 3.0f)}, {5, person_at(-1.4f, 2.8f)}}));
  EXPECT_EQ(out.body_a, 1);
  EXPECT_EQ(out.body_b, 5);
  const auto& report = assigner.report();
  EXPECT_TRUE(report.person_lost);
  EXPECT_EQ(report.frames_b_absent, 30);
  EXPECT_GT(report.longest_gap_b_s, 0.9);
  EXPECT_EQ(report.frames_a_absent, 0);
  ASSERT_EQ(report.warnings().size(), 1u);
  EXPECT_NE(report.warnings()[0].find("person B"), std::string::npos);
}

TEST(PairAssignment, ShortDropoutIsNotFlagged) {
  PairAssigner assigner(nite2_layout());
  for (int f = 0; f < 30; ++f) {
    std::vector<TrackedBody> bodies = {{1, person_at(0.5f, 3.0f)}};
    if (f < 10 || f >= 18) bodies.push_back({2, person_at(-0.5f, 3.0f)});  // 8 frames = 0.27 s
    assigner.assign(frame_with(f, bodies));
  }
  EXPECT_FALSE(assigner.report().person_lost);
  EXPECT_EQ(assigner.report().frames_b_absent, 8);
}

TEST(PairAssignment, ThirdPersonWalkingInIsFlaggedAndIgnored) {
  PairAssigner assigner(nite2_layout());
  for (int f = 0; f < 20; ++f) {
    std::vector<TrackedBody> bodies = {{1, person_at(0.4f, 3.0f)}, {2, person_at(-0.4f, 3.0f)}};
    if (f >= 5) bodies.push_back({3, person_at(2.0f - 0.02f * static_cast<float>(f), 3.5f)});
    auto out = assigner.assign(frame_with(f, bodies));
    EXPECT_EQ(out.body_a, 1);
    EXPECT_EQ(out.body_b, 2);
    if (f >= 5) {
      EXPECT_EQ(out.extra_bodies, std::vector<int>{3});
    }
  }
  const auto& report = assigner.report();
  EXPECT_TRUE(report.third_body);
  EXPECT_EQ(report.frames_with_extra_bodies, 15);
  EXPECT_EQ(report.max_bodies, 3);
  EXPECT_NE(report.warnings().at(0).find("third body"), std::string::npos);
}

TEST(PairAssignment, ThirdPersonPresentFromTheStartIsNotTakenForAOrB) {
  PairAssigner assigner(nite2_layout());
  auto out = assigner.assign(frame_with(
      0, {{4, person_at(2.2f, 3.0f)}, {1, person_at(0.4f, 3.0f)}, {2, person_at(-0.4f, 3.0f)}}));
  EXPECT_EQ(out.body_a, 1);
  EXPECT_EQ(out.body_b, 2);
}

TEST(PairAssignment, AbsentPersonIsAllNotTrackedAndFramesCountFromTheTakeStart) {
  PairAssigner assigner(nite2_layout());
  assigner.assign(frame_with(100, {{1, person_at(0.5f, 3.0f)}, {2, person_at(-0.5f, 3.0f)}}));
  assigner.restart_take();
  auto out = assigner.assign(frame_with(200, {{2, person_at(-0.5f, 3.0f)}}));
  EXPECT_EQ(out.frame.index, 0);
  EXPECT_DOUBLE_EQ(out.frame.time_s, 0.0);
  EXPECT_EQ(out.frame.host_time_us, 1000000 + 200 * kFrameUs);
  EXPECT_EQ(out.body_b, 2);  // who is who survives the restart
  ASSERT_EQ(out.frame.a.joint_count(), 15);
  EXPECT_TRUE(out.frame.a.absent());
  out = assigner.assign(frame_with(201, {{2, person_at(-0.5f, 3.0f)}}));
  EXPECT_EQ(out.frame.index, 1);
  EXPECT_NEAR(out.frame.time_s, kFrameUs * 1e-6, 1e-9);
}

TEST(PairAssignment, BodyOfAnotherLayoutIsRefusedWithItsIdAsTheDevicesFailure) {
  PairAssigner assigner(nite2_layout());
  Pose wrong(kinect_v2_layout().joint_count());
  try {
    assigner.assign(frame_with(0, {{3, wrong}}));
    FAIL() << "expected EnvironmentFailed";
  } catch (const EnvironmentFailed& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Device);
    EXPECT_NE(std::string(e.what()).find("body 3"), std::string::npos);
  }
}

}  // namespace
}  // namespace pairlab
