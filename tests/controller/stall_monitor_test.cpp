#include "ajar/controller/stall_monitor.h"

#include <gtest/gtest.h>

#include "config_problem.h"

namespace ajar::controller {
namespace {

using test_support::kValid;
using test_support::Problem;

StallMonitorParams Params() {
  StallMonitorParams p;
  p.time_s = 0.5;
  p.stall_scale = 0.1;
  p.travel_m = 0.02;
  return p;
}

// 0.5 s at dt = 0.1 s: the verdict comes on the 5th still cycle with the force at its limit.
TEST(StallMonitorTest, BlockedAfterTimeWithTheForceAtItsLimitAndTheHandStill) {
  StallMonitor monitor(Params());
  monitor.Reset(Eigen::Vector3d::Zero());
  const Eigen::Vector3d wiggle(0.015, 0, 0);  // within travel_m: not motion
  for (int k = 1; k <= 4; ++k)
    EXPECT_EQ(monitor.Update(0.0, k % 2 ? wiggle : Eigen::Vector3d::Zero(), false, 0.1), StallVerdict::kWorking) << k;
  EXPECT_EQ(monitor.Update(0.0, Eigen::Vector3d::Zero(), false, 0.1), StallVerdict::kBlocked);
  EXPECT_EQ(monitor.Update(1.0, Eigen::Vector3d(1, 0, 0), false, 0.1), StallVerdict::kBlocked);  // it stays
}

TEST(StallMonitorTest, MotionRestartsTheClockWhereTheHandGot) {
  StallMonitor monitor(Params());
  monitor.Reset(Eigen::Vector3d::Zero());
  for (int k = 0; k < 4; ++k) monitor.Update(0.0, Eigen::Vector3d::Zero(), false, 0.1);
  EXPECT_EQ(monitor.Update(0.0, Eigen::Vector3d(0.03, 0, 0), false, 0.1), StallVerdict::kWorking);
  EXPECT_EQ(monitor.still_s(), 0.0);
  for (int k = 1; k <= 4; ++k)
    EXPECT_EQ(monitor.Update(0.0, Eigen::Vector3d(0.04, 0, 0), false, 0.1), StallVerdict::kWorking) << k;
  EXPECT_EQ(monitor.Update(0.0, Eigen::Vector3d(0.04, 0, 0), false, 0.1), StallVerdict::kBlocked);
}

// Still for long enough, but the force never reached its limit: the robot is still building up
// force (keeps watching), or its set-point sat at a joint limit (kAtLimit).
TEST(StallMonitorTest, AtLimitWhenPinnedAndStillWithoutForce) {
  StallMonitor monitor(Params());
  monitor.Reset(Eigen::Vector3d::Zero());
  for (int k = 0; k < 10; ++k) EXPECT_EQ(monitor.Update(0.5, Eigen::Vector3d::Zero(), false, 0.1), StallVerdict::kWorking);
  EXPECT_EQ(monitor.Update(0.5, Eigen::Vector3d::Zero(), true, 0.1), StallVerdict::kAtLimit);
  EXPECT_STREQ(ToString(StallVerdict::kAtLimit), "at-limit");
  EXPECT_STREQ(ToString(StallVerdict::kBlocked), "blocked");
}

// The search's sweep lets the force dip below its limit and come back: a limit reached once during
// the still time counts.
TEST(StallMonitorTest, AForceLimitReachedOnceDuringTheStillTimeCounts) {
  StallMonitor monitor(Params());
  monitor.Reset(Eigen::Vector3d::Zero());
  EXPECT_EQ(monitor.Update(0.0, Eigen::Vector3d::Zero(), false, 0.1), StallVerdict::kWorking);
  for (int k = 0; k < 3; ++k) monitor.Update(0.8, Eigen::Vector3d::Zero(), false, 0.1);
  EXPECT_EQ(monitor.Update(0.8, Eigen::Vector3d::Zero(), false, 0.1), StallVerdict::kBlocked);
}

TEST(StallMonitorTest, ValidateNamesTheField) {
  StallMonitorParams p = Params();
  EXPECT_EQ(p.Validate(), kValid);
  p.time_s = 0;
  EXPECT_EQ(p.Validate(), Problem("time_s", "0", "a finite value > 0"));
  p = Params();
  p.stall_scale = 1;
  EXPECT_EQ(p.Validate(), Problem("stall_scale", "1", "a value in [-1, 1)"));
  p = Params();
  p.travel_m = -1;
  EXPECT_EQ(p.Validate(), Problem("travel_m", "-1", "a finite value > 0"));
  // The constructor checks them too: a monitor is never built on what Validate() rejects.
  EXPECT_THROW(StallMonitor{p}, ConfigError);
}

}  // namespace
}  // namespace ajar::controller
