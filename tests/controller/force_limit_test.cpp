#include "ajar/controller/force_limit.h"

#include <gtest/gtest.h>

#include <limits>

namespace ajar::controller {
namespace {

// f_limit = 10 N, f_band = 2 N: s = clamp((10 - f) / 2, -1, 1).
constexpr ForceLimitParams kLimit{.limit_N = 10, .band_N = 2};

TEST(ForceLimitTest, FullRateWellUnderTheLimit) {
  EXPECT_EQ(ExplorationScale(0, kLimit), 1.0);  // (10 - 0) / 2 = 5 -> 1
  EXPECT_EQ(ExplorationScale(8, kLimit), 1.0);  // (10 - 8) / 2 = 1: edge of the band
}

TEST(ForceLimitTest, SlowsDownInsideTheBand) {
  EXPECT_EQ(ExplorationScale(9, kLimit), 0.5);     // (10 - 9) / 2
  EXPECT_EQ(ExplorationScale(9.5, kLimit), 0.25);  // (10 - 9.5) / 2
}

TEST(ForceLimitTest, StopsAtTheLimit) { EXPECT_EQ(ExplorationScale(10, kLimit), 0.0); }

TEST(ForceLimitTest, BacksOffOverTheLimit) {
  EXPECT_EQ(ExplorationScale(11, kLimit), -0.5);  // (10 - 11) / 2
  EXPECT_EQ(ExplorationScale(12, kLimit), -1.0);  // (10 - 12) / 2
  EXPECT_EQ(ExplorationScale(1e6, kLimit), -1.0);
  EXPECT_EQ(ExplorationScale(std::numeric_limits<double>::infinity(), kLimit), -1.0);
}

TEST(ForceLimitTest, NaNForceHoldsStill) {
  EXPECT_EQ(ExplorationScale(std::numeric_limits<double>::quiet_NaN(), kLimit), 0.0);
}

}  // namespace
}  // namespace ajar::controller
