// Damped least-squares IK on the LWR: reachable targets are reached inside the limits, an
// unreachable one is reported as such, and the same call gives the same answer.
#include "ajar/geometry/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace ajar::geometry {
namespace {

const std::string kLwrPath = std::string(AJAR_SOURCE_DIR) + "/worlds/robots/lwr4.urdf";

KinematicChain Lwr() { return KinematicChain::FromUrdfFile(kLwrPath, "lwr_base", "lwr_ee"); }

IkOptions Options() {
  IkOptions options;
  options.max_iterations = 500;
  options.position_tolerance_m = 1e-4;
  options.direction_tolerance_rad = 1e-3;
  options.damping = 0.05;
  options.limit_margin_rad = 0.05;
  options.posture_gain = 0.1;
  return options;
}

// The arm's usual working posture: elbow bent, hand forward and down.
VectorJ ReadyPose() {
  VectorJ q(7);
  q << 0, 0.5, 0, 1.3, 0, 1.0, 0;
  return q;
}

// Targets that certainly are reachable: FK of random configurations well inside the limits.
VectorJ RandomConfiguration(const KinematicChain& chain, std::mt19937* rng) {
  VectorJ q(chain.num_joints());
  for (int i = 0; i < chain.num_joints(); ++i) {
    const ChainJoint& joint = chain.joints()[static_cast<std::size_t>(i)];
    std::uniform_real_distribution<double> u(0.6 * joint.lower, 0.6 * joint.upper);
    q(i) = u(*rng);
  }
  return q;
}

void ExpectInsideLimits(const KinematicChain& chain, const VectorJ& q, double margin) {
  for (int i = 0; i < chain.num_joints(); ++i) {
    const ChainJoint& joint = chain.joints()[static_cast<std::size_t>(i)];
    EXPECT_GE(q(i), joint.lower + margin - 1e-12) << joint.name;
    EXPECT_LE(q(i), joint.upper - margin + 1e-12) << joint.name;
  }
}

TEST(IkTest, ReachesReachablePositionTargets) {
  const KinematicChain chain = Lwr();
  const IkOptions options = Options();
  KinematicsData data(chain);
  std::mt19937 rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    ForwardKinematics(chain, Eigen::Isometry3d::Identity(), RandomConfiguration(chain, &rng),
                      &data);
    IkTarget target;
    target.p_WE = data.X_WE.translation();
    const std::optional<IkResult> result =
        SolveIk(chain, Eigen::Isometry3d::Identity(), target, ReadyPose(), options);
    ASSERT_TRUE(result.has_value()) << "target " << target.p_WE.transpose();
    ExpectInsideLimits(chain, result->q, options.limit_margin_rad);
    // Checked again with an independent FK call, not only the solver's own report.
    ForwardKinematics(chain, Eigen::Isometry3d::Identity(), result->q, &data);
    EXPECT_LT((data.X_WE.translation() - target.p_WE).norm(), options.position_tolerance_m);
    EXPECT_LT(result->position_error_m, options.position_tolerance_m);
    EXPECT_GT(result->iterations, 0);
  }
}

TEST(IkTest, ReachesPositionAndAxisDirectionTargets) {
  const KinematicChain chain = Lwr();
  const IkOptions options = Options();
  KinematicsData data(chain);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translate(Eigen::Vector3d(0.5, -0.3, 0.4));  // a mounted arm, to exercise X_WB
  X_WB.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  std::mt19937 rng(43);
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    ForwardKinematics(chain, X_WB, RandomConfiguration(chain, &rng), &data);
    IkTarget target;
    target.p_WE = data.X_WE.translation();
    target.axis_E = Eigen::Vector3d::UnitZ();
    target.direction_W = data.X_WE.linear().col(2);
    const std::optional<IkResult> result = SolveIk(chain, X_WB, target, ReadyPose(), options);
    ASSERT_TRUE(result.has_value()) << "target " << target.p_WE.transpose();
    ExpectInsideLimits(chain, result->q, options.limit_margin_rad);
    ForwardKinematics(chain, X_WB, result->q, &data);
    EXPECT_LT((data.X_WE.translation() - target.p_WE).norm(), options.position_tolerance_m);
    const double angle = std::acos(std::clamp(data.X_WE.linear().col(2).dot(*target.direction_W),
                                              -1.0, 1.0));
    EXPECT_LT(angle, options.direction_tolerance_rad);
  }
}

TEST(IkTest, PointsTheHandDownAtATableTarget) {
  // The grasp-from-above case: a handle 0.6 m in front at table height, hand z axis pointing down.
  const KinematicChain chain = Lwr();
  IkTarget target;
  target.p_WE = Eigen::Vector3d(0.6, 0.1, 0.25);
  target.direction_W = Eigen::Vector3d(0, 0, -1);
  const std::optional<IkResult> result =
      SolveIk(chain, Eigen::Isometry3d::Identity(), target, ReadyPose(), Options());
  ASSERT_TRUE(result.has_value());
  KinematicsData data(chain);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), result->q, &data);
  EXPECT_LT((data.X_WE.translation() - target.p_WE).norm(), 1e-4);
  EXPECT_GT(-data.X_WE.linear()(2, 2), std::cos(1e-3));
}

TEST(IkTest, ReportsAnUnreachableTarget) {
  const KinematicChain chain = Lwr();
  IkTarget target;
  target.p_WE = Eigen::Vector3d(3, 0, 0.3);  // the arm reaches about 1.2 m
  EXPECT_FALSE(SolveIk(chain, Eigen::Isometry3d::Identity(), target, ReadyPose(), Options())
                   .has_value());
}

// Stretched towards a target 3 m away the arm stalls within a few dozen iterations; the solve
// stops there instead of running out its iterations (a million here).
TEST(IkTest, StopsAnUnreachableSolveOnceItStalls) {
  const KinematicChain chain = Lwr();
  IkTarget target;
  target.p_WE = Eigen::Vector3d(3, 0, 0.3);
  IkOptions options = Options();
  options.max_iterations = 1000000;
  IkReport report;
  EXPECT_FALSE(
      SolveIk(chain, Eigen::Isometry3d::Identity(), target, ReadyPose(), options, &report));
  EXPECT_EQ(report.stop, IkStop::kStalled) << IkStopName(report.stop);
  EXPECT_LT(report.iterations, 200);
}

TEST(IkTest, ReportsHowASolvedSolveEnded) {
  const KinematicChain chain = Lwr();
  IkTarget target;
  target.p_WE = Eigen::Vector3d(0.4, -0.3, 0.6);
  target.direction_W = Eigen::Vector3d(1, 0, 0);
  IkReport report{IkStop::kStalled, -1};
  const std::optional<IkResult> result =
      SolveIk(chain, Eigen::Isometry3d::Identity(), target, ReadyPose(), Options(), &report);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(report.stop, IkStop::kSolved);
  EXPECT_EQ(report.iterations, result->iterations);
  EXPECT_GT(report.iterations, 0);
}

// This solve also stalls on a saddle (J2 and J6 on their bounds, J1, J3 and J5 at 0) for some 50
// iterations before rounding lets it go on: the stall rule's probe must tell that from a minimum.
TEST(IkTest, KeepsTheMarginEvenWhenTheSeedIsOutsideIt) {
  const KinematicChain chain = Lwr();
  IkOptions options = Options();
  options.limit_margin_rad = 0.2;
  VectorJ seed = ReadyPose();
  seed(3) = -2.09;  // J4 at its limit, inside the margin
  KinematicsData data(chain);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), ReadyPose(), &data);
  IkTarget target;
  target.p_WE = data.X_WE.translation();
  const std::optional<IkResult> result =
      SolveIk(chain, Eigen::Isometry3d::Identity(), target, seed, options);
  ASSERT_TRUE(result.has_value());
  ExpectInsideLimits(chain, result->q, options.limit_margin_rad);
}

TEST(IkTest, AlreadySolvedSeedReturnsAtOnce) {
  const KinematicChain chain = Lwr();
  KinematicsData data(chain);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), ReadyPose(), &data);
  IkTarget target;
  target.p_WE = data.X_WE.translation();
  const std::optional<IkResult> result =
      SolveIk(chain, Eigen::Isometry3d::Identity(), target, ReadyPose(), Options());
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->iterations, 0);
  EXPECT_EQ(result->q, ReadyPose());
}

TEST(IkTest, IsDeterministic) {
  const KinematicChain chain = Lwr();
  IkTarget target;
  target.p_WE = Eigen::Vector3d(0.4, -0.3, 0.6);
  target.direction_W = Eigen::Vector3d(1, 0, 0);
  const std::optional<IkResult> a =
      SolveIk(chain, Eigen::Isometry3d::Identity(), target, ReadyPose(), Options());
  const std::optional<IkResult> b =
      SolveIk(chain, Eigen::Isometry3d::Identity(), target, ReadyPose(), Options());
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(a->q, b->q);
  EXPECT_EQ(a->iterations, b->iterations);
}

TEST(IkTest, RejectsInvalidOptions) {
  const KinematicChain chain = Lwr();
  IkTarget target;
  IkOptions options = Options();
  options.damping = 0;
  EXPECT_THROW(SolveIk(chain, Eigen::Isometry3d::Identity(), target, ReadyPose(), options),
               std::invalid_argument);
  EXPECT_THROW(SolveIk(chain, Eigen::Isometry3d::Identity(), target, VectorJ::Zero(6), Options()),
               std::invalid_argument);
  options = Options();
  options.limit_margin_rad = 2.5;  // wider than half of J2's range
  EXPECT_THROW(SolveIk(chain, Eigen::Isometry3d::Identity(), target, ReadyPose(), options),
               std::invalid_argument);
}

}  // namespace
}  // namespace ajar::geometry
