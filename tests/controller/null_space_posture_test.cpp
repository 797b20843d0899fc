#include "ajar/controller/null_space_posture.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/LU>

#include "test_util.h"

namespace ajar::controller {
namespace {

using test::NearEach;
using test::Vec;

// J_p (3 x 4) = [[1,0,0,0],[0,1,0,0],[0,0,1,1]]: joints 2 and 3 both move the hand along z, so
// null(J_p) = span(0, 0, 1, -1).
Jacobian3 CoupledJacobian() {
  Jacobian3 J_p = Jacobian3::Zero(3, 4);
  J_p(0, 0) = 1;
  J_p(1, 1) = 1;
  J_p(2, 2) = 1;
  J_p(2, 3) = 1;
  return J_p;
}

TEST(NullSpacePostureTest, ValueByHand) {
  // All ranges [-1, 1]: r_i = r_min = 2, qbar = 0, so w = -q.
  const JointLimits limits{Vec({-1, -1, -1, -1}), Vec({1, 1, 1, 1})};
  const VectorJ q = Vec({0.2, 0, 0.5, 0});
  const VectorJ K = Vec({1, 1, 2, 4});
  const NullSpacePostureParams params{.gain_per_s = 2, .pinv_damping = 0, .max_speed_rad_per_s = 1e9};
  // w = (-0.2, 0, -0.5, 0); A = J_p K = [[1,0,0,0],[0,1,0,0],[0,0,2,4]];
  // A A^T = diag(1, 1, 20); A w = (-0.2, 0, -1) -> y = (-0.2, 0, -0.05);
  // A^T y = (-0.2, 0, -0.1, -0.2); P w = w - A^T y = (0, 0, -0.4, 0.2);
  // u_null = 2 * P w = (0, 0, -0.8, 0.4).
  const VectorJ u = NullSpacePostureVelocity(q, CoupledJacobian(), K, limits, params);
  EXPECT_TRUE(NearEach(u, Vec({0, 0, -0.8, 0.4}), 1e-15));
  // No static force: J_p K u = (0, 0, 2 * -0.8 + 4 * 0.4) = 0.
  EXPECT_TRUE(NearEach(CoupledJacobian() * K.cwiseProduct(u), Eigen::Vector3d::Zero(), 1e-15));
}

TEST(NullSpacePostureTest, WeightsByNarrowestRange) {
  // J_p = 0: nothing moves the hand, N = I, u_null = k_null w.
  // Ranges (2, 4, 2, 4), r_min = 2, qbar = (0, 0, 0, 2), q = (0.5, 1, -0.5, 3):
  // w = (-0.5 * 1, -1 * (2/4)^2, 0.5 * 1, -(3 - 2) * (2/4)^2) = (-0.5, -0.25, 0.5, -0.25).
  const JointLimits limits{Vec({-1, -2, -1, 0}), Vec({1, 2, 1, 4})};
  const NullSpacePostureParams params{.gain_per_s = 3, .pinv_damping = 0, .max_speed_rad_per_s = 1e9};
  const VectorJ u = NullSpacePostureVelocity(Vec({0.5, 1, -0.5, 3}), Jacobian3::Zero(3, 4),
                                             Vec({5, 1, 7, 2}), limits, params);
  EXPECT_TRUE(NearEach(u, Vec({-1.5, -0.75, 1.5, -0.75}), 1e-15));
}

TEST(NullSpacePostureTest, AddsNoStaticForceWithNonUniformStiffness) {
  // A 7-joint arm-like J_p with entries of both signs; K far from uniform.
  Jacobian3 J_p(3, 7);
  J_p << 0.1, -0.4, 0.3, 0.25, -0.05, 0.12, 0.0,  //
      0.5, 0.02, -0.2, 0.11, 0.3, -0.07, 0.01,    //
      0.0, 0.45, 0.15, -0.3, 0.08, 0.2, -0.02;
  const VectorJ K = Vec({800, 600, 450, 300, 120, 60, 20});
  const JointLimits limits{Vec({-2.9, -2.0, -2.9, -2.0, -2.9, -2.0, -2.9}),
                           Vec({2.9, 2.0, 2.9, 2.0, 2.9, 2.0, 2.9})};
  const VectorJ q = Vec({2.1, -1.5, 0.3, 1.9, -2.5, 0.4, 1.0});
  const NullSpacePostureParams params{.gain_per_s = 1.5, .pinv_damping = 0, .max_speed_rad_per_s = 1e9};
  const VectorJ u = NullSpacePostureVelocity(q, J_p, K, limits, params);
  ASSERT_GT(u.norm(), 0.1);  // the posture term does move the set-point
  // Torque change K u is of order 800 N m/rad * 1 rad/s; its hand force vanishes to rounding.
  const Eigen::Matrix3d JJt = J_p * J_p.transpose();
  const Eigen::Vector3d force_rate = JJt.inverse() * (J_p * K.cwiseProduct(u));
  EXPECT_LT(force_rate.norm(), 1e-11);
  EXPECT_LT((J_p * K.cwiseProduct(u)).norm(), 1e-12);
}

// With strongly uneven stiffness the oblique projector K^-1 N K would lower F here (dF/dt = -0.14,
// found in review); the orthogonal projection onto null(J_p K) raises it.
// w = (0, 0, 0.5, 0.5); A = [[1,0,0,0],[0,1,0,0],[0,0,1,0.05]]; A A^T = diag(1, 1, 1.0025);
// A w = (0, 0, 0.525) -> y3 = 0.525 / 1.0025; P w = (0, 0, 0.5 - y3, 0.5 - 0.05 y3).
TEST(NullSpacePostureTest, NeverDescendsTheQualityFunctionWithUnevenStiffness) {
  const JointLimits limits{Vec({-1, -1, -1, -1}), Vec({1, 1, 1, 1})};
  const VectorJ q = Vec({0, 0, -0.5, -0.5});
  const VectorJ K = Vec({1, 1, 1, 0.05});
  const NullSpacePostureParams params{.gain_per_s = 1, .pinv_damping = 0, .max_speed_rad_per_s = 1e9};
  const VectorJ u = NullSpacePostureVelocity(q, CoupledJacobian(), K, limits, params);
  const double y3 = 0.525 / 1.0025;
  EXPECT_TRUE(NearEach(u, Vec({0, 0, 0.5 - y3, 0.5 - 0.05 * y3}), 1e-15));
  // dF/dt = grad F . u with grad F_i = -q_i / (n r_i^2) = q_i / -16.
  const double dF_dt = (-q).dot(u) / 16.0;
  EXPECT_GT(dF_dt, 0.0);
  EXPECT_TRUE(NearEach(CoupledJacobian() * K.cwiseProduct(u), Eigen::Vector3d::Zero(), 1e-15));
}

// The same case as ValueByHand, u = (0, 0, -0.8, 0.4), with a 0.2 rad/s cap: scaled by 0.2 / 0.8,
// direction kept, so still force-free.
TEST(NullSpacePostureTest, SpeedCapScalesTheWholeTerm) {
  const JointLimits limits{Vec({-1, -1, -1, -1}), Vec({1, 1, 1, 1})};
  const VectorJ q = Vec({0.2, 0, 0.5, 0});
  const VectorJ K = Vec({1, 1, 2, 4});
  const NullSpacePostureParams params{.gain_per_s = 2, .pinv_damping = 0, .max_speed_rad_per_s = 0.2};
  const VectorJ u = NullSpacePostureVelocity(q, CoupledJacobian(), K, limits, params);
  EXPECT_TRUE(NearEach(u, Vec({0, 0, -0.2, 0.1}), 1e-15));
  EXPECT_TRUE(NearEach(CoupledJacobian() * K.cwiseProduct(u), Eigen::Vector3d::Zero(), 1e-15));
}

TEST(NullSpacePostureTest, ZeroAtMidRange) {
  const JointLimits limits{Vec({-1, -2, 0, 1}), Vec({1, 2, 4, 2})};
  const VectorJ q_mid = Vec({0, 0, 2, 1.5});
  const NullSpacePostureParams params{.gain_per_s = 2, .pinv_damping = 0.1, .max_speed_rad_per_s = 1e9};
  const VectorJ u =
      NullSpacePostureVelocity(q_mid, CoupledJacobian(), Vec({1, 2, 3, 4}), limits, params);
  EXPECT_TRUE(NearEach(u, VectorJ::Zero(4), 0));
}

TEST(NullSpacePostureTest, ZeroGainSwitchesItOff) {
  const JointLimits limits{Vec({-1, -1, -1, -1}), Vec({1, 1, 1, 1})};
  const NullSpacePostureParams params{.gain_per_s = 0, .pinv_damping = 0, .max_speed_rad_per_s = 1e9};
  const VectorJ u = NullSpacePostureVelocity(Vec({0.9, -0.9, 0.9, 0.5}), CoupledJacobian(),
                                             Vec({1, 2, 3, 4}), limits, params);
  EXPECT_TRUE(NearEach(u, VectorJ::Zero(4), 0));
}

// Forearm clearance (ajar's addition): w_clear = -sum_k theta_k grad theta_k. A toy point whose
// position from the hand joint 0 moves along y and joint 1 along z: J_EP = [[0,0],[1,0],[0,1]].
ForearmPoint ToyPoint(const Eigen::Vector3d& p_EP_W) {
  ForearmPoint point;
  point.p_EP_W = p_EP_W;
  point.J_EP = Jacobian3::Zero(3, 2);
  point.J_EP(1, 0) = 1;
  point.J_EP(2, 1) = 1;
  return point;
}

TEST(ForearmClearanceTest, ValueByHand) {
  const Eigen::Vector3d d_hat(0, 1, 0);
  // At (0.5, 0, 0), theta = pi/2: joint 0 moves the point along y, so d theta / d q0 = -1/0.5 = -2
  // and -theta grad theta = (pi/2 * 2, 0) = (pi, 0).
  const ForearmPoint across = ToyPoint({0.5, 0, 0});
  EXPECT_TRUE(NearEach(ForearmClearanceGradient(&across, 1, d_hat, 0, 2), Vec({M_PI, 0}), 1e-15));
  // At (0.2, 0.2, 0), theta = pi/4 = atan2(0.2, 0.2 + q0): d theta / d q0 = -0.2 / 0.08 = -2.5, so
  // -theta grad theta = (pi/4 * 2.5, 0). Two points add.
  const ForearmPoint points[] = {across, ToyPoint({0.2, 0.2, 0})};
  EXPECT_TRUE(NearEach(ForearmClearanceGradient(points, 2, d_hat, 0, 2),
                       Vec({M_PI + 0.625 * M_PI, 0}), 1e-14));
  // Joint 1 moves the points along z, which leaves both angles unchanged at first order. Only
  // d_hat's direction counts, not its length.
  EXPECT_TRUE(NearEach(ForearmClearanceGradient(&across, 1, 3 * d_hat, 0, 2), Vec({M_PI, 0}), 1e-15));
}

// With a free angle theta_0 only the excess counts: -(theta - theta_0) grad theta.
TEST(ForearmClearanceTest, AFreeAngleLeavesAPointWithinItAloneAndCountsOnlyTheExcess) {
  const Eigen::Vector3d d_hat(0, 1, 0);
  const ForearmPoint across = ToyPoint({0.5, 0, 0});  // theta = pi/2, d theta / d q0 = -2
  // theta_0 = pi/3: (pi/2 - pi/3) * 2 = pi/3.
  EXPECT_TRUE(NearEach(ForearmClearanceGradient(&across, 1, d_hat, M_PI / 3, 2),
                       Vec({M_PI / 3, 0}), 1e-15));
  const ForearmPoint near = ToyPoint({0.2, 0.2, 0});  // theta = pi/4 < pi/3: left alone
  EXPECT_TRUE(NearEach(ForearmClearanceGradient(&near, 1, d_hat, M_PI / 3, 2), Vec({0, 0}), 0));
}

TEST(ForearmClearanceTest, NothingAlongTheMotionAtTheHandOrWithoutADirection) {
  const ForearmPoint ahead = ToyPoint({0, 0.3, 0});    // theta = 0: already where it should be
  const ForearmPoint behind = ToyPoint({0, -0.3, 0});  // theta = pi: no way round is preferred
  const ForearmPoint at_hand = ToyPoint({0, 0, 0});
  for (const ForearmPoint* point : {&ahead, &behind, &at_hand}) {
    EXPECT_TRUE(NearEach(ForearmClearanceGradient(point, 1, {0, 1, 0}, 0, 2), Vec({0, 0}), 0));
  }
  const ForearmPoint across = ToyPoint({0.5, 0, 0});
  EXPECT_TRUE(NearEach(ForearmClearanceGradient(&across, 1, {0, 0, 0}, 0, 2), Vec({0, 0}), 0));
}

// The clearance objective goes through the posture term's projection and speed bound: with
// uniform stiffness P projects onto null(J_p) = span(0, 0, 1, -1).
TEST(ForearmClearanceTest, JoinsThePostureTermForceFreeAndBounded) {
  const JointLimits limits{Vec({-1, -1, -1, -1}), Vec({1, 1, 1, 1})};
  const VectorJ q_mid = VectorJ::Zero(4);  // eq. (9)'s own w is zero here
  const VectorJ K = VectorJ::Ones(4);
  const VectorJ w_clear = Vec({1, 0, 0, 0.5});
  NullSpacePostureParams params{.gain_per_s = 1, .pinv_damping = 0, .max_speed_rad_per_s = 1e9,
                                .clearance_gain_per_s = 2, .clearance_free_angle_rad = 0,
                                .clearance_turn_radius_m = 0.3};
  // k_clear w_clear = (2, 0, 0, 1); its part along (0, 0, 1, -1)/sqrt(2) is -1/sqrt(2), so
  // P (2, 0, 0, 1) = (0, 0, -0.5, 0.5).
  const VectorJ u = NullSpacePostureVelocity(q_mid, CoupledJacobian(), K, limits, params, w_clear);
  EXPECT_TRUE(NearEach(u, Vec({0, 0, -0.5, 0.5}), 1e-15));
  params.max_speed_rad_per_s = 0.25;
  EXPECT_TRUE(NearEach(
      NullSpacePostureVelocity(q_mid, CoupledJacobian(), K, limits, params, w_clear),
      Vec({0, 0, -0.25, 0.25}), 1e-15));
  // A hand moving at 0.09 m/s turns a 0.3 m panel at 0.3 rad/s: the bound rises to that.
  EXPECT_TRUE(NearEach(
      NullSpacePostureVelocity(q_mid, CoupledJacobian(), K, limits, params, w_clear, 0.09),
      Vec({0, 0, -0.3, 0.3}), 1e-15));
  // Eq. (9)'s term keeps its own bound whatever the hand's speed: at q = (0, 0, 0.9, 0), w = -q and
  // P w = (0, 0, -0.45, 0.45), scaled to 0.25 rad/s.
  params.clearance_gain_per_s = 0;
  EXPECT_TRUE(NearEach(NullSpacePostureVelocity(Vec({0, 0, 0.9, 0}), CoupledJacobian(), K, limits,
                                                params, w_clear, 0.09),
                       Vec({0, 0, -0.25, 0.25}), 1e-15));
  params.clearance_gain_per_s = 2;
  // Off (k_clear 0), w_clear is not read: the posture term is what it was, bit for bit.
  params.clearance_gain_per_s = 0;
  const VectorJ q = Vec({0.2, 0, 0.5, 0});
  EXPECT_TRUE(NearEach(NullSpacePostureVelocity(q, CoupledJacobian(), K, limits, params, w_clear),
                       NullSpacePostureVelocity(q, CoupledJacobian(), K, limits, params), 0));
}

// Near a limit the clearance fades out, direction kept: it slows within 0.2 rad of the limit of a
// joint it moves towards and stops 0.07 rad short, so that it never pins a set-point at a limit.
TEST(ForearmClearanceTest, FadesOutAsAJointItMovesComesNearItsLimit) {
  const JointLimits limits{Vec({-1, -1, -1, -1}), Vec({1, 1, 1, 1})};
  const VectorJ K = VectorJ::Ones(4);
  const VectorJ w_clear = Vec({1, 0, 0, 0.5});  // projected and scaled by 2: (0, 0, -0.5, 0.5)
  const NullSpacePostureParams params{.gain_per_s = 0, .pinv_damping = 0,
                                      .max_speed_rad_per_s = 1e9, .clearance_gain_per_s = 2,
                                      .clearance_free_angle_rad = 0, .clearance_turn_radius_m = 0.3};
  const auto u_at = [&](double q3) {
    return NullSpacePostureVelocity(Vec({0, 0, 0, q3}), CoupledJacobian(), K, limits, params,
                                    w_clear);
  };
  EXPECT_TRUE(NearEach(u_at(0.8), Vec({0, 0, -0.5, 0.5}), 1e-15));  // 0.2 rad of room: full
  // 0.135 rad of room: (0.135 - 0.07) / (0.2 - 0.07) = 0.5.
  EXPECT_TRUE(NearEach(u_at(0.865), Vec({0, 0, -0.25, 0.25}), 1e-14));
  EXPECT_TRUE(NearEach(u_at(0.95), Vec({0, 0, 0, 0}), 0));  // within 0.07 rad: stopped
}

TEST(ForearmClearanceTest, ANegativeGainOrAFreeAngleOutsideZeroToPiIsRejected) {
  NullSpacePostureParams params{.gain_per_s = 1, .pinv_damping = 0, .max_speed_rad_per_s = 1,
                                .clearance_gain_per_s = -1};
  ConfigCheck problem = params.Validate();
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->field, "clearance_gain_per_s");
  params.clearance_gain_per_s = 1;
  for (const double angle : {-0.1, M_PI, std::nan("")}) {
    params.clearance_free_angle_rad = angle;
    problem = params.Validate();
    ASSERT_TRUE(problem.has_value()) << angle;
    EXPECT_EQ(problem->field, "clearance_free_angle_rad");
  }
  params.clearance_free_angle_rad = M_PI / 4;
  problem = params.Validate();
  ASSERT_TRUE(problem.has_value()) << "with clearance on, its turn radius must be > 0";
  EXPECT_EQ(problem->field, "clearance_turn_radius_m");
  params.clearance_turn_radius_m = 0.3;
  EXPECT_FALSE(params.Validate().has_value());
}

}  // namespace
}  // namespace ajar::controller
