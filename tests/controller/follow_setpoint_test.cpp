#include "ajar/controller/follow_setpoint.h"

#include <gtest/gtest.h>

#include "config_problem.h"

#include <cmath>
#include <stdexcept>

#include "test_util.h"

namespace ajar::controller {
namespace {

using test_support::kValid;
using test_support::Problem;

using test::NearEach;
using test::Vec;

FollowSetpointParams BaseParams() {
  FollowSetpointParams params;
  params.cartesian = {.nu_d_m_per_s = 0.1, .k_cor_per_s = 2, .pinv_damping = 0};
  params.force_limit = {.limit_N = 6, .band_N = 2};
  params.null_space = {.gain_per_s = 0, .pinv_damping = 0, .max_speed_rad_per_s = 1e9};
  return params;
}

JointLimits WideLimits(int n) {
  return JointLimits{VectorJ::Constant(n, -2.0), VectorJ::Constant(n, 2.0)};
}

// Virtual arm (at q_d): J = [[A, 0], [C, I_3]], A = diag(1, 2, 4), C = e_x e_x^T, with
// J^-1 [v, 0] = [A^-1 v, -(v_x, 0, 0)] (as in cartesian_setpoint_test.cpp).
Jacobian6 VirtualJacobian() {
  Jacobian6 J = Jacobian6::Zero(6, 6);
  J.diagonal() << 1, 2, 4, 1, 1, 1;
  J(3, 0) = 1;
  return J;
}

// Measured arm (at q): same translational rows [A | 0], no coupling.
Jacobian6 MeasuredJacobian() {
  Jacobian6 J = Jacobian6::Zero(6, 6);
  J.diagonal() << 1, 2, 4, 1, 1, 1;
  return J;
}

TEST(FollowSetpointTest, FollowLawByHand) {
  const VectorJ K = Vec({2, 4, 8, 1, 1, 1});
  const FollowSetpointController controller(BaseParams(), K, WideLimits(6));
  const VectorJ q = Vec({0.1, 0.2, 0.3, 0.4, 0.5, 0.6});
  // dq = (1.5, 2, 0, 0.25, 0, 0): tau = K dq = (3, 8, 0, 0.25, 0, 0). J_p tau = (3, 16, 0)
  // (joint 3 does not move the hand, so its torque makes no hand force);
  // (J_p J_p^T)^-1 = diag(1, 1/4, 1/16) -> f = (3, 4, 0), |f| = 5; s = (6 - 5) / 2 = 0.5.
  const VectorJ q_d = q + Vec({1.5, 2, 0, 0.25, 0, 0});
  const Eigen::Vector3d p_WE(1, 1, 1);
  const Eigen::Vector3d p_WE_d = p_WE + Eigen::Vector3d(0.1, 0.2, 0.3);
  SetpointCommand command;
  controller.Compute(q, q_d, MeasuredJacobian(), VirtualJacobian(), p_WE, p_WE_d,
                     Eigen::Vector3d(0.6, 0, 0.8), &command);

  EXPECT_TRUE(NearEach(command.f_hat_WE, Eigen::Vector3d(3, 4, 0), 1e-14));
  EXPECT_NEAR(command.exploration_scale, 0.5, 1e-14);
  // Eq. (4) on the virtual arm with s = 0.5 (worked in cartesian_setpoint_test.cpp):
  // v = 0.05 (0.6, 0, 0.8) -> (0.03, 0, 0.01, -0.03, 0, 0).
  EXPECT_TRUE(NearEach(command.u_exp, Vec({0.03, 0, 0.01, -0.03, 0, 0}), 1e-14));
  // Eq. (5): dp = (0.1, 0.2, 0.3), dp_perp = (-0.08, 0.2, 0.06), -2 J^-1 [dp_perp, 0].
  EXPECT_TRUE(NearEach(command.u_cor, Vec({0.16, -0.2, -0.03, -0.16, 0, 0}), 1e-14));
  EXPECT_TRUE(NearEach(command.u_null, VectorJ::Zero(6), 0));
  EXPECT_TRUE(NearEach(command.u, Vec({0.19, -0.2, -0.02, -0.19, 0, 0}), 1e-14));
}

TEST(FollowSetpointTest, ForceLimitSeesTheJointSpringForce) {
  // Same arm, the deflection (3, 2, 0, 0, 0, 0) and no Cartesian offset at all: the force limit
  // reacts to the joint springs' force, which the Cartesian law itself never looks at.
  const FollowSetpointController controller(BaseParams(), Vec({2, 4, 8, 1, 1, 1}), WideLimits(6));
  SetpointCommand command;
  controller.Compute(VectorJ::Zero(6), Vec({3, 2, 0, 0, 0, 0}), MeasuredJacobian(),
                     VirtualJacobian(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                     Eigen::Vector3d::UnitX(), &command);
  // tau = (6, 8, 0, ...), J_p tau = (6, 16, 0), f = (6, 16 / 4, 0) = (6, 4, 0), |f| = sqrt(52)
  // = 7.21 > 6: s = (6 - sqrt(52)) / 2 = -0.61, exploration backs off.
  EXPECT_TRUE(NearEach(command.f_hat_WE, Eigen::Vector3d(6, 4, 0), 1e-14));
  const double s = (6 - std::sqrt(52.0)) / 2;
  EXPECT_NEAR(command.exploration_scale, s, 1e-15);
  // v = s * 0.1 * x -> J^-1 [v, 0] = (0.1 s, 0, 0, -0.1 s, 0, 0).
  EXPECT_TRUE(NearEach(command.u_exp, Vec({0.1 * s, 0, 0, -0.1 * s, 0, 0}), 1e-15));
}

TEST(FollowSetpointTest, NullSpaceUsesTheMeasuredJacobian) {
  FollowSetpointParams params = BaseParams();
  params.null_space = {.gain_per_s = 0.5, .pinv_damping = 0, .max_speed_rad_per_s = 1e9};
  const VectorJ K = Vec({2, 4, 8, 1, 1, 1});
  const JointLimits limits = WideLimits(6);
  const FollowSetpointController controller(params, K, limits);
  Jacobian6 J_WE = MeasuredJacobian();
  J_WE.row(2) << 0, 0, 1, 1, 1, 1;  // joints 3-5 now move the hand along z at q
  const VectorJ q = Vec({0.5, -1, 1.5, -0.3, 1.2, -1.8});
  SetpointCommand command;
  controller.Compute(q, q, J_WE, VirtualJacobian(), Eigen::Vector3d::Zero(),
                     Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), &command);
  const VectorJ from_measured =
      NullSpacePostureVelocity(q, J_WE.topRows<3>(), K, limits, params.null_space);
  const VectorJ from_virtual =
      NullSpacePostureVelocity(q, VirtualJacobian().topRows<3>(), K, limits, params.null_space);
  ASSERT_GT((from_measured - from_virtual).norm(), 0.1);
  EXPECT_TRUE(NearEach(command.u_null, from_measured, 0));
  EXPECT_TRUE(NearEach(command.u, command.u_exp + command.u_cor + command.u_null, 1e-15));
}

TEST(FollowSetpointTest, ValidateNamesFieldValueAndExpectation) {
  EXPECT_EQ(BaseParams().Validate(), kValid);
  EXPECT_EQ(FollowSetpointParams{}.Validate(),
            Problem("cartesian.nu_d_m_per_s", "0", "a finite value > 0"));
  FollowSetpointParams params = BaseParams();
  params.cartesian.k_cor_per_s = -1;
  EXPECT_EQ(params.Validate(), Problem("cartesian.k_cor_per_s", "-1", "a finite value >= 0"));
  params = BaseParams();
  params.force_limit.limit_N = 0;
  EXPECT_EQ(params.Validate(), Problem("force_limit.limit_N", "0", "a finite value > 0"));
  params = BaseParams();
  params.null_space.gain_per_s = -3;
  EXPECT_EQ(params.Validate(), Problem("null_space.gain_per_s", "-3", "a finite value >= 0"));
}

TEST(FollowSetpointTest, ConstructorRejectsBadParamsAndArm) {
  EXPECT_THROW(FollowSetpointController(FollowSetpointParams{}, Vec({1, 1}), WideLimits(2)),
               ConfigError);
  try {
    const FollowSetpointController controller(BaseParams(), Vec({-1, 1}), WideLimits(2));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.field(), "stiffness[0]");
    EXPECT_EQ(error.value(), "-1");
    EXPECT_STREQ(error.what(),
                 "FollowSetpointController: field 'stiffness[0]': expected a finite value > 0, got -1");
  }
}

}  // namespace
}  // namespace ajar::controller
