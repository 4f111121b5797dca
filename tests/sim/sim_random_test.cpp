// The simulator's random numbers are pinned: a study regenerated from its seed on another
// machine or standard library must give the same takes.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/performer.h"
#include "sim/random.h"

namespace pairlab::sim {
namespace {

TEST(SimulatorRandomNumbers, AreTheSameOnEveryStandardLibrary) {
  Rng rng(42);
  EXPECT_EQ(rng.bits(), 2576493707698874361ull);
  EXPECT_DOUBLE_EQ(rng.uniform(), 0.9693205787161252);
  EXPECT_NEAR(rng.normal(), 0.021917593614617373, 1e-15);  // libm log/cos: last-bit tolerance
  EXPECT_NEAR(rng.normal(), 2.6506113217330887, 1e-15);
  EXPECT_EQ(derive_seed(7, "body:P01"), 15199300172176259414ull);
}

TEST(SimulatorRandomNumbers, HaveTheRightMoments) {
  Rng rng(3);
  double sum = 0, sum2 = 0, usum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sum2 += x * x;
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    usum += u;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  EXPECT_NEAR(usum / n, 0.5, 0.005);
  for (int i = 0; i < 1000; ++i) {
    const int k = rng.integer(2, 6);
    ASSERT_GE(k, 2);
    ASSERT_LE(k, 6);
  }
}

TEST(SimulatorRandomNumbers, NamedSubSeedsAreUnrelated) {
  EXPECT_NE(derive_seed(1, "sensor"), derive_seed(1, "choreography"));
  EXPECT_NE(derive_seed(1, "sensor"), derive_seed(2, "sensor"));
  EXPECT_EQ(derive_seed(1, "sensor"), derive_seed(1, "sensor"));
}

TEST(HandDistance, IsUnknownWhenAHandIsNotTracked) {
  Frame frame;
  frame.a = Pose(kJoints);
  frame.b = Pose(kJoints);
  for (int j = 0; j < kJoints; ++j) frame.a.state[j] = frame.b.state[j] = JointState::Tracked;
  frame.a.position.col(kHandRight) = Eigen::Vector3f(0.1f, 0.0f, 3.0f);
  frame.b.position.col(kHandRight) = Eigen::Vector3f(-0.1f, 0.0f, 3.0f);
  frame.b.position.col(kHandLeft) = Eigen::Vector3f(-0.1f, 0.0f, 3.3f);
  EXPECT_NEAR(hand_distance(frame, HandCombination::from_code("RR")), 0.2, 1e-6);
  EXPECT_NEAR(hand_distance(frame, HandCombination::from_code("RL")), std::sqrt(0.04 + 0.09), 1e-6);
  frame.b.state[kHandRight] = JointState::NotTracked;
  EXPECT_TRUE(std::isnan(hand_distance(frame, HandCombination::from_code("RR"))));
  EXPECT_TRUE(std::isnan(hand_distance(frame, HandCombination::from_code("BB"))));
}

}  // namespace
}  // namespace pairlab::sim
