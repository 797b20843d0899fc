#include "ajar/controller/constraint_estimator.h"

#include <gtest/gtest.h>

#include "config_problem.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "test_util.h"

namespace ajar::controller {
namespace {

using test_support::kValid;
using test_support::Problem;

using test::NearEach;
using Fallback = ConstraintEstimatorParams::Fallback;

ConstraintEstimatorParams Params(int window_size, double deadband, Fallback fallback) {
  ConstraintEstimatorParams params;
  params.window_size = window_size;
  params.deadband_m_per_s = deadband;
  params.fallback = fallback;
  return params;
}

// lag_compensation, N = 4: samples (1, 0, 0) twice, then (1, 0.5, 0) twice. Mean of 4:
// (1, 0.25, 0); mean of the newest 2: (1, 0.5, 0); extrapolated 2 (1, 0.5, 0) - (1, 0.25, 0) =
// (1, 0.75, 0), unit (0.8, 0.6, 0): 22.8 deg from the mean, under the 30 deg cap. The speed and
// the validity stay the mean's: |(1, 0.25, 0)| = sqrt(1.0625).
TEST(ConstraintEstimatorTest, LagCompensationExtrapolatesOverTheWindowsDelay) {
  ConstraintEstimatorParams params = Params(4, 0.1, Fallback::kLastValid);
  params.lag_compensation = true;
  ConstraintEstimator estimator(params);
  estimator.Update({1, 0, 0});
  estimator.Update({1, 0, 0});
  estimator.Update({1, 0.5, 0});
  const ConstraintEstimate& estimate = estimator.Update({1, 0.5, 0});
  EXPECT_TRUE(NearEach(estimate.d_hat_W, Eigen::Vector3d(0.8, 0.6, 0), 1e-15));
  EXPECT_DOUBLE_EQ(estimate.speed_m_per_s, std::sqrt(1.0625));
  EXPECT_TRUE(estimate.valid());
  // Without it: the mean's direction, (1, 0.25, 0) / sqrt(1.0625).
  ConstraintEstimator plain(Params(4, 0.1, Fallback::kLastValid));
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 0, 0),
                                   Eigen::Vector3d(1, 0.5, 0), Eigen::Vector3d(1, 0.5, 0)})
    plain.Update(v);
  EXPECT_TRUE(NearEach(plain.estimate().d_hat_W,
                       Eigen::Vector3d(1, 0.25, 0) / std::sqrt(1.0625), 1e-15));
}

// A knock: (1, 0, 0) three times, then (-1, 2, 0). Mean (0.5, 0.5, 0); newest half (0, 1, 0);
// extrapolated (-0.5, 1.5, 0) would turn the estimate 63 deg from the mean's 45 deg: over the
// cap, so the mean's direction stands, (1, 1, 0) / sqrt(2).
TEST(ConstraintEstimatorTest, LagCompensationDoesNotFollowAKnock) {
  ConstraintEstimatorParams params = Params(4, 0.1, Fallback::kLastValid);
  params.lag_compensation = true;
  ConstraintEstimator estimator(params);
  for (int k = 0; k < 3; ++k) estimator.Update({1, 0, 0});
  const ConstraintEstimate& estimate = estimator.Update({-1, 2, 0});
  EXPECT_TRUE(NearEach(estimate.d_hat_W, Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0), 1e-15));
}

// reversal_guard, N = 2, dead-band 0.1: (1, 0, 0) twice gives +x. A bounce, (-3, 0.2, 0): mean
// (-1, 0.1, 0), 174 deg from +x, so it is taken reversed: (1, -0.1, 0) / sqrt(1.01). Without the
// guard the estimate turns round to (-1, 0.1, 0) / sqrt(1.01).
TEST(ConstraintEstimatorTest, ReversalGuardKeepsTheSenseThroughABounce) {
  ConstraintEstimatorParams params = Params(2, 0.1, Fallback::kLastValid);
  params.reversal_guard = true;
  ConstraintEstimator guarded(params);
  ConstraintEstimator plain(Params(2, 0.1, Fallback::kLastValid));
  for (ConstraintEstimator* e : {&guarded, &plain}) {
    e->Update({1, 0, 0});
    EXPECT_TRUE(NearEach(e->Update({1, 0, 0}).d_hat_W, Eigen::Vector3d(1, 0, 0), 1e-15));
  }
  const ConstraintEstimate& kept = guarded.Update({-3, 0.2, 0});
  EXPECT_TRUE(NearEach(kept.d_hat_W, Eigen::Vector3d(1, -0.1, 0) / std::sqrt(1.01), 1e-15));
  EXPECT_TRUE(kept.valid());
  EXPECT_DOUBLE_EQ(kept.speed_m_per_s, std::sqrt(1.01));
  EXPECT_TRUE(NearEach(plain.Update({-3, 0.2, 0}).d_hat_W,
                       Eigen::Vector3d(-1, 0.1, 0) / std::sqrt(1.01), 1e-15));
}

// The first measurement after Reset has no sense to keep: opposite to the initial axis it stands
// as measured (a start-up search found the way open there). The next one is held to it.
TEST(ConstraintEstimatorTest, ReversalGuardLetsTheFirstMeasurementOpposeTheInitialAxis) {
  ConstraintEstimatorParams params = Params(1, 0.1, Fallback::kLastValid);
  params.reversal_guard = true;
  ConstraintEstimator estimator(params);
  estimator.Reset({1, 0, 0});
  EXPECT_TRUE(NearEach(estimator.Update({-1, 0, 0}).d_hat_W, Eigen::Vector3d(-1, 0, 0), 1e-15));
  EXPECT_TRUE(NearEach(estimator.Update({0, 0, 0}).d_hat_W, Eigen::Vector3d(-1, 0, 0), 1e-15));
  EXPECT_TRUE(NearEach(estimator.Update({2, 0, 0}).d_hat_W, Eigen::Vector3d(-1, 0, 0), 1e-15));
  // Reset forgets the sense.
  estimator.Reset({1, 0, 0});
  EXPECT_TRUE(NearEach(estimator.Update({0, -1, 0}).d_hat_W, Eigen::Vector3d(0, -1, 0), 1e-15));
}

TEST(ConstraintEstimatorTest, BeforeAnySampleTheEstimateIsTheInitialAxis) {
  ConstraintEstimator estimator(Params(3, 0.1, Fallback::kLastValid));
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitX(), 0));
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kInitialAxis);
  EXPECT_EQ(estimator.estimate().speed_m_per_s, 0);
  EXPECT_FALSE(estimator.estimate().valid());

  // Reset normalises the axis: (0, 0, 2) / 2 = (0, 0, 1).
  estimator.Reset(Eigen::Vector3d(0, 0, 2));
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitZ(), 0));
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kInitialAxis);
}

TEST(ConstraintEstimatorTest, NormalisesAfterFiltering) {
  ConstraintEstimator estimator(Params(2, 0.0, Fallback::kLastValid));
  estimator.Update(Eigen::Vector3d(1, 0, 0));
  const ConstraintEstimate& estimate = estimator.Update(Eigen::Vector3d(0, 3, 0));
  // mean = ((1,0,0) + (0,3,0)) / 2 = (0.5, 1.5, 0); |mean| = sqrt(0.25 + 2.25) = sqrt(2.5);
  // direction = (0.5, 1.5, 0) / sqrt(2.5) = (1, 3, 0) / sqrt(10).
  EXPECT_TRUE(NearEach(estimate.d_hat_W, Eigen::Vector3d(1, 3, 0) / std::sqrt(10.0), 1e-15));
  EXPECT_NEAR(estimate.speed_m_per_s, std::sqrt(2.5), 1e-15);
  EXPECT_EQ(estimate.source, EstimateSource::kMeasured);
  EXPECT_TRUE(estimate.valid());
  // Normalising before filtering would give the mean of (1,0,0) and (0,1,0), i.e. (1,1,0)/sqrt(2).
  EXPECT_GT((estimate.d_hat_W - Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0)).norm(), 0.1);
}

// Until N samples have arrived the missing ones count as rest (zero velocity): the mean is always
// over N slots, so the first noisy samples are averaged down like all later ones.
TEST(ConstraintEstimatorTest, MissingSamplesCountAsRestUntilTheWindowIsFull) {
  ConstraintEstimator estimator(Params(4, 0.0, Fallback::kLastValid));
  // One sample of four: mean = (0, 0, 2) / 4 = (0, 0, 0.5).
  const ConstraintEstimate& estimate = estimator.Update(Eigen::Vector3d(0, 0, 2));
  EXPECT_EQ(estimate.speed_m_per_s, 0.5);
  EXPECT_TRUE(NearEach(estimate.d_hat_W, Eigen::Vector3d::UnitZ(), 0));
  // Two samples: ((0,0,2) + (0,4,0)) / 4 = (0, 1, 0.5), |.| = sqrt(1.25).
  estimator.Update(Eigen::Vector3d(0, 4, 0));
  EXPECT_NEAR(estimator.estimate().speed_m_per_s, std::sqrt(1.25), 1e-15);
  EXPECT_TRUE(
      NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d(0, 2, 1) / std::sqrt(5.0), 1e-15));
}

// A sample that alone would pass the dead-band does not, one cycle after the start: noise in the
// first cycles no longer reads as a direction.
TEST(ConstraintEstimatorTest, AFirstNoisySampleStaysInsideTheDeadBand) {
  ConstraintEstimator estimator(Params(100, 0.003, Fallback::kLastValid));
  estimator.Reset(Eigen::Vector3d(-1, 0, 0));
  const ConstraintEstimate& estimate = estimator.Update(Eigen::Vector3d(0, 0.004, 0));  // 4 mm/s
  EXPECT_FALSE(estimate.valid());
  EXPECT_NEAR(estimate.speed_m_per_s, 4e-5, 1e-18);
  EXPECT_EQ(estimate.d_hat_W, Eigen::Vector3d(-1, 0, 0));
}

TEST(ConstraintEstimatorTest, OldestSampleLeavesTheWindow) {
  ConstraintEstimator estimator(Params(2, 0.0, Fallback::kLastValid));
  estimator.Update(Eigen::Vector3d(1, 0, 0));
  estimator.Update(Eigen::Vector3d(0, 1, 0));
  // (1,0,0) is evicted: mean = ((0,1,0) + (0,0,4)) / 2 = (0, 0.5, 2), |.| = sqrt(4.25);
  // direction (0, 1, 4) / sqrt(17).
  estimator.Update(Eigen::Vector3d(0, 0, 4));
  EXPECT_NEAR(estimator.estimate().speed_m_per_s, std::sqrt(4.25), 1e-15);
  EXPECT_TRUE(
      NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d(0, 1, 4) / std::sqrt(17.0), 1e-15));
  // (0,1,0) is evicted: mean = ((0,0,4) + 0) / 2 = (0, 0, 2).
  estimator.Update(Eigen::Vector3d::Zero());
  EXPECT_EQ(estimator.estimate().speed_m_per_s, 2.0);
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitZ(), 0));
}

TEST(ConstraintEstimatorTest, WindowWrapsManyTimes) {
  ConstraintEstimator estimator(Params(3, 0.0, Fallback::kLastValid));
  for (int i = 0; i < 10; ++i) estimator.Update(Eigen::Vector3d(i, 0, 0));
  // Samples 7, 8, 9 remain: mean (8, 0, 0).
  EXPECT_EQ(estimator.estimate().speed_m_per_s, 8.0);
  for (int i = 0; i < 3; ++i) estimator.Update(Eigen::Vector3d(0, -1, 0));
  // Only the three (0,-1,0) remain: mean (0, -1, 0).
  EXPECT_EQ(estimator.estimate().speed_m_per_s, 1.0);
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d(0, -1, 0), 0));
}

TEST(ConstraintEstimatorTest, MeanIsExactAfterALargeSampleLeaves) {
  // A running sum would keep the rounding of a large sample after it left the window:
  // fl(1e17 + 1) = 1e17 (the spacing of doubles at 1e17 is 16), so after adding the second 1
  // and subtracting 1e17 it holds 0 or 1 (by order), a mean of 0 or 0.5. Summing the window
  // afresh gives (1 + 1) / 2 = 1 exactly.
  ConstraintEstimator estimator(Params(2, 0.0, Fallback::kLastValid));
  estimator.Update(Eigen::Vector3d(1e17, 0, 0));
  estimator.Update(Eigen::Vector3d(1, 0, 0));
  estimator.Update(Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(estimator.estimate().speed_m_per_s, 1.0);
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitX(), 0));
}

TEST(ConstraintEstimatorTest, DeadbandFallsBackToLastValid) {
  ConstraintEstimator estimator(Params(1, 0.1, Fallback::kLastValid));
  estimator.Reset(Eigen::Vector3d(0, 0, 2));

  // Before any valid estimate the last valid one is the normalised initial axis (0, 0, 1).
  estimator.Update(Eigen::Vector3d(0.05, 0, 0));  // 0.05 <= 0.1: dropped
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kLastValid);
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitZ(), 0));
  EXPECT_EQ(estimator.estimate().speed_m_per_s, 0.05);

  estimator.Update(Eigen::Vector3d(0, 0.5, 0));  // 0.5 > 0.1: measured
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kMeasured);
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitY(), 0));

  estimator.Update(Eigen::Vector3d(0.01, 0, 0));  // dropped again: keeps (0, 1, 0)
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kLastValid);
  EXPECT_FALSE(estimator.estimate().valid());
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitY(), 0));
  EXPECT_EQ(estimator.estimate().speed_m_per_s, 0.01);
}

TEST(ConstraintEstimatorTest, DeadbandFallsBackToInitialAxis) {
  ConstraintEstimator estimator(Params(1, 0.1, Fallback::kInitialAxis));
  estimator.Reset(Eigen::Vector3d(0, 0, 2));

  estimator.Update(Eigen::Vector3d(0.05, 0, 0));
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kInitialAxis);
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitZ(), 0));

  estimator.Update(Eigen::Vector3d(0, 0.5, 0));
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kMeasured);
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitY(), 0));

  // Unlike kLastValid, a dropped sample goes back to the axis, not to (0, 1, 0).
  estimator.Update(Eigen::Vector3d(0.01, 0, 0));
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kInitialAxis);
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitZ(), 0));
}

TEST(ConstraintEstimatorTest, DeadbandEdgesAreStrict) {
  // Dead-band 0.5 m/s, window 1: the filtered speed is the sample's norm. |(0.5,0,0)| = 0.5
  // exactly (0.25 and its square root are exact in binary).
  ConstraintEstimator estimator(Params(1, 0.5, Fallback::kInitialAxis));
  estimator.Reset(Eigen::Vector3d::UnitZ());

  estimator.Update(Eigen::Vector3d(0.5, 0, 0));  // at the threshold: not strictly greater
  EXPECT_EQ(estimator.estimate().speed_m_per_s, 0.5);
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kInitialAxis);

  const double just_below = std::nextafter(0.5, 0.0);
  estimator.Update(Eigen::Vector3d(just_below, 0, 0));
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kInitialAxis);

  const double just_above = std::nextafter(0.5, 1.0);
  estimator.Update(Eigen::Vector3d(just_above, 0, 0));
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kMeasured);
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitX(), 0));
}

TEST(ConstraintEstimatorTest, ZeroDeadbandAndZeroVelocityFallsBackInsteadOfNaN) {
  ConstraintEstimator estimator(Params(2, 0.0, Fallback::kLastValid));
  estimator.Reset(Eigen::Vector3d(0, 3, 0));
  estimator.Update(Eigen::Vector3d::Zero());  // speed 0 is not > 0
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kLastValid);
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitY(), 0));
  // Two opposite samples cancel to a zero mean: still no NaN.
  estimator.Update(Eigen::Vector3d(1, 0, 0));
  estimator.Update(Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(estimator.estimate().speed_m_per_s, 0);
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kLastValid);
  EXPECT_TRUE(estimator.estimate().d_hat_W.allFinite());
}

TEST(ConstraintEstimatorTest, ResetEmptiesWindowAndForgetsLastValid) {
  ConstraintEstimator estimator(Params(3, 0.1, Fallback::kLastValid));
  estimator.Update(Eigen::Vector3d(1, 0, 0));
  estimator.Update(Eigen::Vector3d(1, 0, 0));
  ASSERT_TRUE(estimator.estimate().valid());

  estimator.Reset(Eigen::Vector3d(0, 2, 0));
  // Window emptied: the mean is (0, 0, 3) / 3, not ((1,0,0)*2 + (0,0,3))/3.
  estimator.Update(Eigen::Vector3d(0, 0, 3));
  EXPECT_EQ(estimator.estimate().speed_m_per_s, 1.0);
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitZ(), 0));

  // Last valid forgotten: a dropped mean right after Reset gives the new axis (0, 1, 0).
  estimator.Reset(Eigen::Vector3d(0, 2, 0));
  estimator.Update(Eigen::Vector3d(0.01, 0, 0));
  EXPECT_EQ(estimator.estimate().source, EstimateSource::kLastValid);
  EXPECT_TRUE(NearEach(estimator.estimate().d_hat_W, Eigen::Vector3d::UnitY(), 0));
}

TEST(ConstraintEstimatorTest, ResetRejectsAZeroOrNonFiniteAxis) {
  ConstraintEstimator estimator(Params(3, 0.1, Fallback::kLastValid));
  EXPECT_THROW(estimator.Reset(Eigen::Vector3d::Zero()), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(estimator.Reset(Eigen::Vector3d(nan, 0, 0)), std::invalid_argument);
}

TEST(ConstraintEstimatorTest, ValidateNamesFieldValueAndExpectation) {
  EXPECT_EQ(Params(1, 0.0, Fallback::kLastValid).Validate(), kValid);
  EXPECT_EQ(Params(0, 0.1, Fallback::kLastValid).Validate(),
            Problem("window_size", "0", "an integer >= 1"));
  EXPECT_EQ(Params(-3, 0.1, Fallback::kLastValid).Validate(),
            Problem("window_size", "-3", "an integer >= 1"));
  EXPECT_EQ(Params(5, -0.25, Fallback::kLastValid).Validate(),
            Problem("deadband_m_per_s", "-0.25", "a finite value >= 0"));
  EXPECT_EQ(Params(5, std::numeric_limits<double>::infinity(), Fallback::kLastValid).Validate(),
            Problem("deadband_m_per_s", "inf", "a finite value >= 0"));
  EXPECT_EQ(Params(5, std::numeric_limits<double>::quiet_NaN(), Fallback::kLastValid).Validate(),
            Problem("deadband_m_per_s", "nan", "a finite value >= 0"));
  EXPECT_EQ(Params(5, 0.1, static_cast<Fallback>(7)).Validate(),
            Problem("fallback", "7", "kLastValid or kInitialAxis"));
}

TEST(ConstraintEstimatorTest, ConstructorThrowsTheValidateProblem) {
  try {
    ConstraintEstimator estimator(Params(0, 0.1, Fallback::kLastValid));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.problem(), *Params(0, 0.1, Fallback::kLastValid).Validate());
    EXPECT_STREQ(error.what(),
                 "ConstraintEstimator: field 'window_size': expected an integer >= 1, got 0");
  }
}

}  // namespace
}  // namespace ajar::controller
