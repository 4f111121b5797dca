// Deadlines widen on a slow machine and never shrink (dataset/timeouts.h).
#include "dataset/timeouts.h"

#include <gtest/gtest.h>

namespace pairlab {
namespace {

TEST(TimeoutScale, ASlowMachineWidensEveryDeadlineAndNothingShrinksThem) {
  EXPECT_EQ(parse_timeout_scale("3", 1.0), 3.0);
  EXPECT_EQ(parse_timeout_scale("2.5", 1.0), 2.5);
  EXPECT_EQ(parse_timeout_scale(nullptr, 5.0), 5.0);
  EXPECT_EQ(parse_timeout_scale("", 5.0), 5.0);
  for (const char* ignored : {"0.5", "0", "-2", "nan", "inf", "1e9", "3x", "fast"})
    EXPECT_EQ(parse_timeout_scale(ignored, 1.0), 1.0) << ignored;
  // Whatever this build and environment chose, a deadline is at least what was asked.
  EXPECT_GE(timeout_scale(), 1.0);
  EXPECT_GE(scaled(std::chrono::seconds(3)).count(), 3000);
  EXPECT_EQ(scaled(std::chrono::milliseconds(200)).count(),
            static_cast<long long>(std::ceil(200 * timeout_scale())));
}

}  // namespace
}  // namespace pairlab
