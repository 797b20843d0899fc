#include "ajar/controller/direction_search.h"

#include <gtest/gtest.h>

#include "config_problem.h"

#include <cmath>

namespace ajar::controller {
namespace {

using test_support::kValid;
using test_support::Problem;

DirectionSearchParams Params() {
  return {.enabled = true,
          .stall_time_s = 0.5,
          .stall_scale = 0.1,
          .cone_rate_rad_per_s = 0.5,
          .max_cone_rad = 1.0,
          .azimuth_rate_rad_per_s = M_PI / 2,
          .handover_travel_m = 0.02};
}

ConstraintEstimate Fallback(const Eigen::Vector3d& d) {
  ConstraintEstimate e;
  e.d_hat_W = d;
  e.source = EstimateSource::kLastValid;
  return e;
}

ConstraintEstimate Measured(const Eigen::Vector3d& d) {
  ConstraintEstimate e;
  e.d_hat_W = d;
  e.source = EstimateSource::kMeasured;
  e.speed_m_per_s = 0.01;
  return e;
}

const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();

TEST(DirectionSearchTest, FollowsTheGuessUntilTheForceHasSatAtItsLimitLongEnough) {
  DirectionSearch search(Params());
  search.Reset(2 * kX);  // normalised
  // s = 0.5 > stall_scale: not a stall, however long.
  for (int i = 0; i < 10; ++i) EXPECT_EQ(search.Update(Fallback(kX), 0.5, 0.0, 0.25), kX);
  EXPECT_EQ(search.phase(), SearchPhase::kWaiting);
  // At the limit for 0.25 s, then eased: the clock restarts.
  search.Update(Fallback(kX), 0.0, 0.0, 0.25);
  search.Update(Fallback(kX), 0.3, 0.0, 0.25);
  EXPECT_EQ(search.Update(Fallback(kX), 0.0, 0.0, 0.25), kX);
  EXPECT_EQ(search.phase(), SearchPhase::kWaiting);
  // 0.25 + 0.25 = 0.5 s at the limit: the search starts on this cycle.
  search.Update(Fallback(kX), 0.0, 0.0, 0.25);
  EXPECT_EQ(search.phase(), SearchPhase::kSearching);
}

// d0 = x: the world axis least aligned with it is y (|d0| = (1, 0, 0), first minimum at index 1),
// so e1 = x × y = z and e2 = x × z = -y. After 1 s of search: theta = 0.5 * 1 = 0.5 rad,
// phi = pi/2 * 1, d = cos(0.5) x + sin(0.5) (cos(pi/2) z + sin(pi/2) (-y))
//   = (0.8775825619, -0.4794255386, 0).
TEST(DirectionSearchTest, SweepsAWideningConeAroundTheGuess) {
  DirectionSearch search(Params());
  search.Reset(kX);
  search.Update(Fallback(kX), 0.0, 0.0, 0.25);  // stalled 0.25 s
  search.Update(Fallback(kX), 0.0, 0.0, 0.25);  // stalled 0.5 s: searching, search time 0.25 s
  search.Update(Fallback(kX), 0.0, 0.0, 0.25);  // 0.5 s
  search.Update(Fallback(kX), 0.0, 0.0, 0.25);  // 0.75 s
  const Eigen::Vector3d d = search.Update(Fallback(kX), 0.0, 0.0, 0.25);  // 1.0 s
  EXPECT_NEAR(d.x(), std::cos(0.5), 1e-15);
  EXPECT_NEAR(d.y(), -std::sin(0.5), 1e-15);
  EXPECT_NEAR(d.z(), std::sin(0.5) * std::cos(M_PI / 2), 1e-15);
  EXPECT_NEAR(d.norm(), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(search.cone_rad(), 0.5);
  // The search goes on while the force sits anywhere: it ends only with motion.
  search.Update(Fallback(kX), 0.9, 0.0, 0.25);
  EXPECT_EQ(search.phase(), SearchPhase::kSearching);
}

TEST(DirectionSearchTest, ConeStopsWideningAtItsMaximum) {
  DirectionSearch search(Params());
  search.Reset(kX);
  for (int i = 0; i < 2; ++i) search.Update(Fallback(kX), 0.0, 0.0, 0.25);
  Eigen::Vector3d d;
  for (int i = 0; i < 40; ++i) d = search.Update(Fallback(kX), 0.0, 0.0, 0.25);  // 10 s of search
  EXPECT_DOUBLE_EQ(search.cone_rad(), 1.0);
  EXPECT_NEAR(d.dot(kX), std::cos(1.0), 1e-15);
}

TEST(DirectionSearchTest, MeasuredMotionLeadsAndAStallResumesTheSweep) {
  DirectionSearch search(Params());
  search.Reset(kX);
  // Stalled 0.25 s (waiting), 0.5 s (searching from here), then two more cycles: 0.75 s of search.
  for (int i = 0; i < 4; ++i) search.Update(Fallback(kX), 0.0, 0.0, 0.25);
  ASSERT_EQ(search.phase(), SearchPhase::kSearching);
  EXPECT_DOUBLE_EQ(search.cone_rad(), 0.375);  // 0.5 rad/s * 0.75 s
  // Motion measured: the estimate leads, the sweep pauses.
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  EXPECT_EQ(search.Update(Measured(up), 0.0, 0.005, 0.25), up);
  EXPECT_EQ(search.phase(), SearchPhase::kFollowing);
  // It dies out: the dead-band keeps `up`, the force sits at its limit. Within stall_time the
  // estimate still leads...
  EXPECT_EQ(search.Update(Fallback(up), 0.0, 0.005, 0.25), up);
  EXPECT_EQ(search.phase(), SearchPhase::kFollowing);
  // ...then the sweep resumes where it paused: search time 0.75 + 0.25 s, theta = 0.5.
  search.Update(Fallback(up), 0.0, 0.005, 0.25);
  EXPECT_EQ(search.phase(), SearchPhase::kSearching);
  EXPECT_DOUBLE_EQ(search.cone_rad(), 0.5);
}

TEST(DirectionSearchTest, HandsOverForGoodAfterEnoughTravel) {
  DirectionSearch search(Params());
  search.Reset(kX);
  for (int i = 0; i < 4; ++i) search.Update(Fallback(kX), 0.0, 0.0, 0.25);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  search.Update(Measured(up), 0.0, 0.01, 0.25);
  EXPECT_EQ(search.phase(), SearchPhase::kFollowing);
  search.Update(Measured(up), 0.0, 0.02, 0.25);  // 2 cm: handover_travel_m
  EXPECT_EQ(search.phase(), SearchPhase::kHandedOver);
  // Later stalls (the dead-band keeping its last valid estimate) are the estimator's business.
  for (int i = 0; i < 20; ++i) EXPECT_EQ(search.Update(Fallback(up), 0.0, 0.02, 0.25), up);
  EXPECT_EQ(search.phase(), SearchPhase::kHandedOver);
  // Reset starts over.
  search.Reset(kX);
  EXPECT_EQ(search.phase(), SearchPhase::kWaiting);
}

TEST(DirectionSearchTest, DisabledPassesTheEstimateThrough) {
  DirectionSearchParams params = Params();
  params.enabled = false;
  DirectionSearch search(params);
  search.Reset(kX);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(search.Update(Fallback(kX), 0.0, 0.0, 0.25), kX);
  EXPECT_EQ(search.phase(), SearchPhase::kWaiting);
}

TEST(DirectionSearchTest, ValidateNamesTheField) {
  DirectionSearchParams params = Params();
  params.max_cone_rad = 4.0;
  EXPECT_EQ(params.Validate(), Problem("max_cone_rad", "4", "a value in (0, pi]"));
  params = Params();
  params.stall_time_s = 0;
  EXPECT_EQ(params.Validate(), Problem("stall_time_s", "0", "a finite value > 0"));
  params.enabled = false;  // a search that never runs has nothing to check
  EXPECT_EQ(params.Validate(), kValid);
  params = Params();
  params.stall_scale = 1.0;
  EXPECT_EQ(params.Validate(), Problem("stall_scale", "1", "a value in [-1, 1)"));
  EXPECT_THROW(DirectionSearch{params}, ConfigError);
  DirectionSearch search(Params());
  EXPECT_THROW(search.Reset(Eigen::Vector3d::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace ajar::controller
