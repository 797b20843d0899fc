#include "ajar/controller/joint_limit_quality.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace ajar::controller {
namespace {

using test::NearEach;
using test::Vec;

// Two joints: ranges [-1, 1] and [0, 4]; qbar = (0, 2), r = (2, 4).
JointLimits TwoJointLimits() { return JointLimits{Vec({-1, 0}), Vec({1, 4})}; }

TEST(JointLimitQualityTest, ValueByHand) {
  // q = (0.5, 3): ((0.5 - 0) / 2)^2 + ((3 - 2) / 4)^2 = 0.0625 + 0.0625 = 0.125;
  // F = -0.125 / (2 * 2) = -0.03125.
  EXPECT_NEAR(JointLimitQuality(Vec({0.5, 3}), TwoJointLimits()), -0.03125, 1e-15);
}

TEST(JointLimitQualityTest, ZeroAtMidRangeAndMinusOneEighthAtTheLimits) {
  EXPECT_EQ(JointLimitQuality(Vec({0, 2}), TwoJointLimits()), 0.0);
  // q = (1, 0): (1/2)^2 + (-2/4)^2 = 0.5; F = -0.5 / 4 = -1/8.
  EXPECT_NEAR(JointLimitQuality(Vec({1, 0}), TwoJointLimits()), -0.125, 1e-15);
  EXPECT_NEAR(JointLimitQuality(Vec({-1, 4}), TwoJointLimits()), -0.125, 1e-15);
}

TEST(JointLimitQualityTest, GradientByHand) {
  // dF/dq_i = -(q_i - qbar_i) / (n r_i^2): -(0.5) / (2 * 4) = -0.0625; -(1) / (2 * 16) = -0.03125.
  EXPECT_TRUE(NearEach(JointLimitQualityGradient(Vec({0.5, 3}), TwoJointLimits()),
                       Vec({-0.0625, -0.03125}), 1e-15));
  EXPECT_TRUE(NearEach(JointLimitQualityGradient(Vec({0, 2}), TwoJointLimits()), Vec({0, 0}), 0));
}

TEST(JointLimitQualityTest, GradientMatchesFiniteDifferences) {
  const JointLimits limits{Vec({-2.9, -2.0, -0.5, 0.1}), Vec({2.9, 1.5, 3.0, 0.3})};
  const VectorJ q = Vec({1.3, -1.7, 0.2, 0.29});
  const VectorJ gradient = JointLimitQualityGradient(q, limits);
  // F is quadratic, so the central difference has no truncation error; what is left is rounding,
  // about eps |F| / h = 1e-16 / 1e-6.
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    VectorJ plus = q;
    VectorJ minus = q;
    plus(i) += h;
    minus(i) -= h;
    const double difference =
        (JointLimitQuality(plus, limits) - JointLimitQuality(minus, limits)) / (2 * h);
    EXPECT_NEAR(gradient(i), difference, 1e-9) << "joint " << i;
  }
}

}  // namespace
}  // namespace ajar::controller
