#include "ajar/controller/null_space_posture.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ajar::controller
