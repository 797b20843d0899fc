// The episode's metrics from hand-made samples: every figure below is worked out by hand.
#include "episode_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>
#include <limits>

#include "ajar/config/world_file.h"
#include "ajar/geometry/base_zone.h"
#include "ajar/robot/robot_model.h"
#include "test_worlds.h"

namespace ajar::sim {
namespace {

using controller::VectorJ;

constexpr double kDeg = M_PI / 180.0;

// Two joints, each within [-1, 2] rad.
controller::JointLimits TwoJoints() {
  controller::JointLimits limits;
  limits.lower = VectorJ::Constant(2, -1.0);
  limits.upper = VectorJ::Constant(2, 2.0);
  return limits;
}

VectorJ Q(double q0, double q1) {
  VectorJ q(2);
  q << q0, q1;
  return q;
}

const Eigen::Isometry3d kStill = Eigen::Isometry3d::Identity();

TEST(EpisodeMetricsTest, ForceAcrossTheTangentMakesThePerpendicularRatio) {
  EpisodeMetrics metrics(TwoJoints(), 100, 20.0);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  metrics.StartControl(Q(0, 0), kStill, Eigen::Vector3d::Zero());
  // Within the first 20 ms: 10 N straight across the tangent counts for nothing but the travel.
  metrics.ObserveHandle(0.01, {0.01, 0, 0}, x, {0, 10, 0}, x);
  // (3, 4, 0) N against the tangent x: |f| 5 N, |f_perp| 4 N, ratio 0.8.
  metrics.ObserveHandle(0.03, {0.02, 0, 0}, x, {3, 4, 0}, x);
  // Under 1 N: the peak sees it, the ratio does not.
  metrics.ObserveHandle(0.04, {0.03, 0, 0}, x, {0.5, 0, 0}, x);
  // (6, 0, 8) N: |f| 10 N, |f_perp| 8 N, ratio 0.8; and 2 N straight across: ratio 1. The
  // estimate 30 deg off the tangent in the xy plane.
  metrics.ObserveHandle(0.05, {0.04, 0, 0}, x, {6, 0, 8}, x);
  const Eigen::Vector3d d_hat(std::cos(30 * kDeg), std::sin(30 * kDeg), 0);
  metrics.ObserveHandle(0.06, {0.04, 0.03, 0}, x, {0, 2, 0}, d_hat);
  EpisodeResult r;
  metrics.WriteTo(&r);
  EXPECT_DOUBLE_EQ(r.perp_force_ratio, (0.8 + 0.8 + 1.0) / 3);
  EXPECT_DOUBLE_EQ(r.peak_force_N, 10.0);
  // 1 cm four times along x, then 3 cm along y.
  EXPECT_NEAR(r.handle_travel_m, 0.07, 1e-12);
  EXPECT_NEAR(r.max_estimate_error_deg, 30.0, 1e-9);
}

TEST(EpisodeMetricsTest, TheEstimateCountsOnlyAfterTwoCentimetres) {
  EpisodeMetrics metrics(TwoJoints(), 100, 20.0);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  metrics.StartControl(Q(0, 0), kStill, Eigen::Vector3d::Zero());
  metrics.ObserveHandle(0.03, {0.015, 0, 0}, x, {1, 0, 0}, y);  // 90 deg off, 1.5 cm: not yet
  EpisodeResult r;
  metrics.WriteTo(&r);
  EXPECT_EQ(r.max_estimate_error_deg, 0.0);
  metrics.ObserveHandle(0.04, {0.025, 0, 0}, x, {1, 0, 0}, -x);  // opposite, 2.5 cm: 180 deg
  metrics.WriteTo(&r);
  EXPECT_NEAR(r.max_estimate_error_deg, 180.0, 1e-9);
}

TEST(EpisodeMetricsTest, PostureGivesTheLimitMarginAndTheGraspError) {
  EpisodeMetrics metrics(TwoJoints(), 100, 20.0);
  // Joint 1 at 1.5 rad is 0.5 rad from its upper limit.
  metrics.StartControl(Q(0, 1.5), kStill, Eigen::Vector3d::Zero());
  EpisodeResult r;
  metrics.WriteTo(&r);
  EXPECT_DOUBLE_EQ(r.min_joint_limit_margin_deg, 0.5 * 180.0 / M_PI);
  // Joint 0 at -0.9 rad: 0.1 rad from its lower limit.
  metrics.ObservePosture(Q(-0.9, 0), kStill, 0.003);
  metrics.ObservePosture(Q(0, 0), kStill, 0.001);
  metrics.WriteTo(&r);
  EXPECT_DOUBLE_EQ(r.min_joint_limit_margin_deg, (-0.9 - -1.0) * 180.0 / M_PI);
  EXPECT_DOUBLE_EQ(r.max_grasp_error_m, 0.003);
}

TEST(EpisodeMetricsTest, ContactsCountTimeFirstPairAndLargestForce) {
  EpisodeMetrics metrics(TwoJoints(), 100, 20.0);
  const double dt = 0.001;
  EXPECT_FALSE(metrics.RecordContacts({}, dt));
  EXPECT_TRUE(metrics.RecordContacts({{"arm/link_7", "furniture/cabinet", 12.0}}, dt));
  EXPECT_TRUE(metrics.RecordContacts(
      {{"arm/link_5", "furniture/wall", 3.0}, {"furniture/wall", "base/platform", 30.0}}, dt));
  EpisodeResult r;
  metrics.WriteTo(&r);
  EXPECT_DOUBLE_EQ(r.arm_contact_time_s, 2 * dt);
  EXPECT_EQ(r.first_contact, "arm/link_7 ~ furniture/cabinet");
  EXPECT_DOUBLE_EQ(r.max_contact_force_N, 30.0);
  EXPECT_DOUBLE_EQ(r.base_contact_time_s, dt);
  EXPECT_EQ(r.first_base_contact, "furniture/wall ~ base/platform");
}

TEST(EpisodeMetricsTest, TheGraspLettingGoCountsItsForceAtOnce) {
  EpisodeMetrics metrics(TwoJoints(), 100, 20.0);
  metrics.StartControl(Q(0, 0), kStill, Eigen::Vector3d::Zero());
  metrics.ObserveGraspLoss({0, 30, 40});  // at any time: 50 N
  EpisodeResult r;
  metrics.WriteTo(&r);
  EXPECT_DOUBLE_EQ(r.peak_force_N, 50.0);
}

TEST(EpisodeMetricsTest, NothingMeasuredIsZero) {
  EpisodeResult r;
  r.peak_force_N = r.min_joint_limit_margin_deg = r.perp_force_ratio = 1;
  EpisodeMetrics(TwoJoints(), 100, 20.0).WriteTo(&r);
  EXPECT_EQ(r.peak_force_N, 0.0);
  EXPECT_EQ(r.min_joint_limit_margin_deg, 0.0);
  EXPECT_EQ(r.perp_force_ratio, 0.0);
  EXPECT_EQ(r.p99_force_N, 0.0);
  EXPECT_EQ(r.mean_perp_force_N, 0.0);
  ASSERT_TRUE(r.force_above_limit_share.has_value());
  EXPECT_EQ(*r.force_above_limit_share, 0.0);
  EXPECT_EQ(r.first_contact, "");
}

// 200 settled steps along x with |f| = 1, 2, ..., 200 N, each half of it across the tangent
// (f = (0.6, 0.8, 0) |f|: 0.8 |f| across). Nearest rank of the 99th percentile: ceil(0.99 * 200)
// = 198, the 198th smallest, 198 N. Above the 150 N limit: 151 ... 200, 50 of 200 steps. Mean
// force across the motion: 0.8 * mean(1..200) = 0.8 * 100.5 = 80.4 N. A step in the first 20 ms
// counts in none of them.
TEST(EpisodeMetricsTest, PercentileShareAboveTheLimitAndMeanForceAcross) {
  EpisodeMetrics metrics(TwoJoints(), 201, 150.0);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  metrics.StartControl(Q(0, 0), kStill, Eigen::Vector3d::Zero());
  metrics.ObserveHandle(0.01, Eigen::Vector3d::Zero(), x, {0, 1000, 0}, x);
  for (int k = 200; k >= 1; --k)  // out of order: the percentile sorts
    metrics.ObserveHandle(0.03 + 0.001 * k, Eigen::Vector3d::Zero(), x,
                          Eigen::Vector3d(0.6, 0.8, 0) * k, x);
  EpisodeResult r;
  metrics.WriteTo(&r);
  EXPECT_DOUBLE_EQ(r.p99_force_N, 198.0);
  ASSERT_TRUE(r.force_above_limit_share.has_value());
  EXPECT_DOUBLE_EQ(*r.force_above_limit_share, 50.0 / 200.0);
  EXPECT_NEAR(r.mean_perp_force_N, 80.4, 1e-9);
  EXPECT_DOUBLE_EQ(r.peak_force_N, 200.0);  // the 1000 N of the first 20 ms not counted
}

TEST(EpisodeMetricsTest, NoStatedLimitGivesNoShare) {
  EpisodeMetrics metrics(TwoJoints(), 10, std::nullopt);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  metrics.StartControl(Q(0, 0), kStill, Eigen::Vector3d::Zero());
  metrics.ObserveHandle(0.03, Eigen::Vector3d::Zero(), x, {500, 0, 0}, x);
  EpisodeResult r;
  metrics.WriteTo(&r);
  EXPECT_FALSE(r.force_above_limit_share.has_value());
  EXPECT_DOUBLE_EQ(r.p99_force_N, 500.0);
  EXPECT_DOUBLE_EQ(r.mean_perp_force_N, 0.0);
}

// The platform drives 1 m along x turning 90 deg, then 0.5 m along y turning back 30 deg: 1.5 m
// and 120 deg. The arm's posture in the platform frame stays, so do its distances to the platform
// and the zone: those of the first pose.
TEST(EpisodeMetricsTest, ThePlatformsTravelTurnAndDistances) {
  const config::WorldSpec world = config::LoadWorldFile(testing::MobileWorldPath());
  const geometry::KinematicChain chain = robot::LoadRobotChain(world.robot);
  const geometry::PlatformModel platform = robot::LoadRobotPlatform(world.robot);
  const geometry::BaseZoneParams& zone = world.params.mobile->zone;
  VectorJ q(chain.num_joints());
  for (int i = 0; i < q.size(); ++i) q[i] = (*world.robot.home_rad)[static_cast<std::size_t>(i)];
  const auto pose = [](double x, double y, double yaw_deg) {
    Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
    X_WP.translation() = Eigen::Vector3d(x, y, 0);
    X_WP.linear() = Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return X_WP;
  };
  EpisodeMetrics once(chain.limits(), 100, std::nullopt);
  once.MeasureBase(chain, platform, zone);
  once.StartControl(q, pose(0, 0, 0), Eigen::Vector3d::Zero());
  EpisodeResult at_start;
  once.WriteTo(&at_start);

  EpisodeMetrics metrics(chain.limits(), 100, std::nullopt);
  metrics.MeasureBase(chain, platform, zone);
  metrics.StartControl(q, pose(0, 0, 0), Eigen::Vector3d::Zero());
  metrics.ObservePosture(q, pose(1, 0, 90), 0);
  metrics.ObservePosture(q, pose(1, 0.5, 60), 0);
  EpisodeResult r;
  metrics.WriteTo(&r);
  EXPECT_NEAR(r.base_travel_m, 1.5, 1e-12);
  EXPECT_NEAR(r.base_rotation_deg, 120.0, 1e-9);
  EXPECT_EQ(at_start.base_travel_m, 0.0);
  EXPECT_NEAR(r.min_arm_zone_distance_m, at_start.min_arm_zone_distance_m, 1e-9);
  EXPECT_NEAR(r.min_arm_base_distance_m, at_start.min_arm_base_distance_m, 1e-9);
  // The zone holds the platform: no link is nearer the platform than the zone.
  EXPECT_GE(r.min_arm_base_distance_m, r.min_arm_zone_distance_m);
}

// The minima skip the steps a motion bound says cannot lower them; they must be the minima over
// every step, to the bit. The arm sweeps towards the platform and away twice (the second pass
// nearer), the platform drives and turns: against BaseZone::Distances at every step.
TEST(EpisodeMetricsTest, TheArmsMinimaAreThoseOfEveryStep) {
  const config::WorldSpec world = config::LoadWorldFile(testing::MobileWorldPath());
  const geometry::KinematicChain chain = robot::LoadRobotChain(world.robot);
  const geometry::PlatformModel platform = robot::LoadRobotPlatform(world.robot);
  geometry::BaseZoneParams zone = world.params.mobile->zone;
  geometry::BaseZoneParams body = zone;
  body.shape = geometry::BaseZoneParams::Shape::kBox;
  body.margin_m = 0;
  body.height_m = 0;
  const geometry::BaseZone zone_model(chain, platform, zone), body_model(chain, platform, body);
  VectorJ home(chain.num_joints());
  for (int i = 0; i < home.size(); ++i)
    home[i] = (*world.robot.home_rad)[static_cast<std::size_t>(i)];
  constexpr int kSteps = 3000;
  EpisodeMetrics metrics(chain.limits(), kSteps, std::nullopt);
  metrics.MeasureBase(chain, platform, zone);
  geometry::KinematicsData data(chain);
  std::vector<geometry::ZoneDistance> d(16);
  double zone_min = std::numeric_limits<double>::infinity(), body_min = zone_min;
  int computed_steps_needed = 0;
  double last_zone_min = zone_min;
  for (int k = 0; k < kSteps; ++k) {
    const double t = static_cast<double>(k) / kSteps;
    VectorJ q = home;
    q[1] += 0.9 * std::sin(2 * M_PI * t) * (t < 0.5 ? 0.6 : 1.0);  // the shoulder dips, twice
    q[2] -= 0.5 * std::sin(4 * M_PI * t);
    Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
    X_WP.translation() = Eigen::Vector3d(0.8 * t, 0.3 * std::sin(3 * t), 0);
    X_WP.linear() = Eigen::AngleAxisd(1.2 * t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    if (k == 0) metrics.StartControl(q, X_WP, Eigen::Vector3d::Zero());
    else metrics.ObservePosture(q, X_WP, 0);
    geometry::ForwardKinematics(chain, X_WP * platform.X_PA, q, &data);
    for (const geometry::BaseZone* model : {&zone_model, &body_model}) {
      const int n = model->Distances(data, X_WP, d.data());
      double smallest = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i) smallest = std::min(smallest, d[static_cast<std::size_t>(i)].distance_m);
      double& running = model == &zone_model ? zone_min : body_min;
      running = std::min(running, smallest);
    }
    if (zone_min < last_zone_min) ++computed_steps_needed;
    last_zone_min = zone_min;
  }
  EpisodeResult r;
  metrics.WriteTo(&r);
  EXPECT_EQ(r.min_arm_zone_distance_m, zone_min);
  EXPECT_EQ(r.min_arm_base_distance_m, body_min);
  // The minimum fell on the second pass too: steps a wrong bound would have skipped.
  EXPECT_GT(computed_steps_needed, 10);
}

}  // namespace
}  // namespace ajar::sim
