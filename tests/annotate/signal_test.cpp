#include "annotate/signal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace pairlab::annotate {
namespace {

TEST(Signal, SavitzkyGolayKeepsAQuadraticExactly) {
  std::vector<double> x(30), w(30, 1.0);
  for (int i = 0; i < 30; ++i) x[i] = 0.5 + 0.1 * i - 0.003 * i * i;
  const auto y = local_polynomial(x, w, 3, 2);
  for (int i = 0; i < 30; ++i) EXPECT_NEAR(y[i], x[i], 1e-9) << i;
}

TEST(Signal, LocalFitBridgesAShortGapAndLeavesALongOneEmpty) {
  std::vector<double> x(40), w(40, 1.0);
  for (int i = 0; i < 40; ++i) x[i] = 2.0 * i;
  for (int i = 10; i < 13; ++i) w[i] = 0.0;  // 3 missing
  for (int i = 20; i < 30; ++i) w[i] = 0.0;  // 10 missing
  const auto y = local_polynomial(x, w, 3, 1);
  EXPECT_NEAR(y[11], 22.0, 1e-9);
  EXPECT_TRUE(std::isnan(y[25]));
}

TEST(Signal, LocalFitRunsNoFurtherPastTheLastSampleThanTheSamplesGo) {
  // Two fists closing fast, then one of them lost for the rest of the contact: the quadratic
  // through the last samples goes on down (here to below the last sample), the distance does not.
  std::vector<double> x(20), w(20, 1.0);
  for (int i = 0; i < 20; ++i) x[i] = 0.6 - 0.002 * i * i;
  for (int i = 12; i < 20; ++i) w[i] = 0.0;
  const auto y = local_polynomial(x, w, 3, 2);
  EXPECT_NEAR(y[11], x[11], 1e-9) << "a sample of its own is fitted at the edge, as before";
  EXPECT_LT(x[12], x[11]) << "what the quadratic gives there";
  EXPECT_DOUBLE_EQ(y[12], x[11]);
  for (int i = 13; i < 20; ++i) EXPECT_TRUE(std::isnan(y[i])) << i;
  // The same gap with samples after it is bridged.
  for (int i = 15; i < 20; ++i) w[i] = 1.0;
  const auto bridged = local_polynomial(x, w, 3, 2);
  EXPECT_NEAR(bridged[13], x[13], 1e-9);
}

TEST(Signal, WeightedMedianRemovesASingleFrameGlitch) {
  std::vector<double> x(20, 1.0), w(20, 1.0);
  x[7] = 50.0;
  const auto y = weighted_median(x, w, 2);
  EXPECT_DOUBLE_EQ(y[7], 1.0);
}

TEST(Signal, OneEuroKeepsAStillSignalAndCutsItsJitter) {
  OneEuroFilter still(1.0, 0.5, 1.0);
  for (int i = 0; i < 10; ++i) EXPECT_DOUBLE_EQ(still(0.3, 1.0 / 30), 0.3);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  OneEuroFilter filter(1.0, 0.5, 1.0);
  double raw = 0.0, filtered = 0.0;
  for (int i = 0; i < 300; ++i) {
    const double v = noise(rng);
    const double out = filter(v, 1.0 / 30);
    if (i > 30) {
      raw += v * v;
      filtered += out * out;
    }
  }
  EXPECT_LT(filtered, 0.3 * raw);
}

}  // namespace
}  // namespace pairlab::annotate
