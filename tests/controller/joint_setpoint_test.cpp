#include "ajar/controller/joint_setpoint.h"

#include <gtest/gtest.h>

#include "config_problem.h"

#include <limits>
#include <stdexcept>

#include "ajar/controller/null_space_posture.h"
#include "test_util.h"

namespace ajar::controller {
namespace {

using test_support::kValid;
using test_support::Problem;

using test::NearEach;
using test::Vec;

JointSetpointParams BaseParams() {
  JointSetpointParams params;
  params.kappa_d_N_per_s = 10;
  params.k_cor_per_s = 5;
  params.pinv_damping = 0;
  params.force_limit = {.limit_N = 10, .band_N = 2};
  params.null_space = {.gain_per_s = 0, .pinv_damping = 0, .max_speed_rad_per_s = 1e9};
  return params;
}

JointLimits WideLimits(int n) {
  return JointLimits{VectorJ::Constant(n, -2.0), VectorJ::Constant(n, 2.0)};
}

// A 3-joint arm: J_p = [[1,0,1],[0,2,0],[0,0,1]] (invertible); the angular rows are filled with
// 5s to show that they play no part (the wrench's angular part is zero).
Jacobian6 HandJacobian() {
  Jacobian6 J = Jacobian6::Constant(6, 3, 5.0);
  J.topRows<3>() << 1, 0, 1,  //
      0, 2, 0,                //
      0, 0, 1;
  return J;
}

// No measured torque (the paper's law does not read it).
VectorJ Still(int n) { return VectorJ::Zero(n); }

TEST(JointSetpointTest, Equations6And7ByHand) {
  const VectorJ K = Vec({2, 4, 0.5});
  const JointSetpointController controller(BaseParams(), K, WideLimits(3));
  const Eigen::Vector3d d_hat(0.6, 0.8, 0);
  // Eq. (6): kappa_d d_hat = (6, 8, 0); J_p^T (6, 8, 0) = (6, 2*8, 6 + 0) = (6, 16, 6);
  // K^-1 (6, 16, 6) = (3, 4, 12), |.| = sqrt(9 + 16 + 144) = 13, d_hat_q = (3, 4, 12) / 13.
  // Deflection dq = 0.01 (3, 4, 12) + 0.1 (4, -3, 0) = (0.43, -0.26, 0.12), where (4, -3, 0) is
  // orthogonal to (3, 4, 12). So dq_perp = (0.4, -0.3, 0) and eq. (7) with k_cor = 5 gives
  // u_cor = (-2, 1.5, 0).
  const VectorJ q = Vec({0.1, 0.2, 0.3});
  const VectorJ q_d = q + Vec({0.43, -0.26, 0.12});
  SetpointCommand command;
  controller.Compute(q, q_d, HandJacobian(), d_hat, Still(3), &command);

  // Force estimate: tau = K dq = (0.86, -1.04, 0.06) = J_p^T f solved exactly (J_p square):
  // f_y = -1.04 / 2 = -0.52, f_x = 0.86, f_x + f_z = 0.06 -> f_z = -0.8. |f| = sqrt(1.65) < 8,
  // so s = clamp((10 - 1.28) / 2) = 1.
  EXPECT_TRUE(NearEach(command.f_hat_WE, Eigen::Vector3d(0.86, -0.52, -0.8), 1e-14));
  EXPECT_EQ(command.exploration_scale, 1.0);
  EXPECT_TRUE(NearEach(command.u_exp, Vec({3, 4, 12}), 1e-14));
  EXPECT_TRUE(NearEach(command.u_cor, Vec({-2, 1.5, 0}), 1e-14));
  EXPECT_TRUE(NearEach(command.u_null, VectorJ::Zero(3), 0));
  // u = (3 - 2, 4 + 1.5, 12 + 0).
  EXPECT_TRUE(NearEach(command.u, Vec({1, 5.5, 12}), 1e-14));
}

TEST(JointSetpointTest, CorrectionRemovesExactlyThePerpendicularPart) {
  const VectorJ K = Vec({2, 4, 0.5});
  const JointSetpointController controller(BaseParams(), K, WideLimits(3));
  const VectorJ q = Vec({0.1, 0.2, 0.3});
  const VectorJ dq = Vec({0.43, -0.26, 0.12});
  SetpointCommand command;
  controller.Compute(q, q + dq, HandJacobian(), Eigen::Vector3d(0.6, 0.8, 0), Still(3),
                     &command);
  // The correction is orthogonal to d_hat_q = (3, 4, 12) / 13: it leaves the parallel part alone.
  EXPECT_NEAR(command.u_cor.dot(Vec({3, 4, 12})), 0, 1e-14);
  // One step of length 1 / k_cor leaves only the parallel part 0.01 (3, 4, 12) of dq.
  const VectorJ dq_after = dq + command.u_cor / 5.0;
  EXPECT_TRUE(NearEach(dq_after, Vec({0.03, 0.04, 0.12}), 1e-15));

  // A deflection already along d_hat_q needs no correction.
  controller.Compute(q, q + Vec({0.03, 0.04, 0.12}), HandJacobian(),
                     Eigen::Vector3d(0.6, 0.8, 0), Still(3), &command);
  EXPECT_TRUE(NearEach(command.u_cor, VectorJ::Zero(3), 1e-15));
}

TEST(JointSetpointTest, NoJointDirectionWhenTheArmCannotPushAlongTheEstimate) {
  // J_p = diag(1, 1, 0): the hand cannot move (or push) along z. With d_hat = z, u_exp = 0 and
  // d_hat_q is undefined; the correction then pulls the whole deflection back:
  // u_cor = -2 (0.5, -0.25, 1) = (-1, 0.5, -2).
  Jacobian6 J = Jacobian6::Zero(6, 3);
  J(0, 0) = 1;
  J(1, 1) = 1;
  JointSetpointParams params = BaseParams();
  params.k_cor_per_s = 2;
  const JointSetpointController controller(params, Vec({2, 4, 0.5}), WideLimits(3));
  SetpointCommand command;
  controller.Compute(Still(3), Vec({0.5, -0.25, 1}), J, Eigen::Vector3d::UnitZ(), Still(3),
                     &command);
  EXPECT_TRUE(NearEach(command.u_exp, VectorJ::Zero(3), 0));
  EXPECT_TRUE(NearEach(command.u_cor, Vec({-1, 0.5, -2}), 1e-15));
  EXPECT_TRUE(command.u.allFinite());
}

// J_p = I_3, K = (2, 4, 0.5), dq = (1.5, 1, 0): tau = (3, 4, 0) = f, |f| = 5 N.
// d_hat = x, kappa_d = 10: unscaled u_exp = K^-1 (10, 0, 0) = (5, 0, 0).
double ScaleAtForceLimit(double limit_N, SetpointCommand* command) {
  JointSetpointParams params = BaseParams();
  params.force_limit = {.limit_N = limit_N, .band_N = 2};
  const JointSetpointController controller(params, Vec({2, 4, 0.5}), WideLimits(3));
  controller.Compute(Still(3), Vec({1.5, 1, 0}), Jacobian6::Identity(6, 3),
                     Eigen::Vector3d::UnitX(), Still(3), command);
  EXPECT_TRUE(NearEach(command->f_hat_WE, Eigen::Vector3d(3, 4, 0), 1e-15));
  EXPECT_TRUE(NearEach(command->u_exp, command->exploration_scale * Vec({5, 0, 0}), 1e-15));
  return command->exploration_scale;
}

TEST(JointSetpointTest, ForceLimitScalesExploration) {
  SetpointCommand command;
  EXPECT_EQ(ScaleAtForceLimit(100, &command), 1.0);  // well under: (100 - 5) / 2 -> 1
  EXPECT_TRUE(NearEach(command.u_exp, Vec({5, 0, 0}), 1e-15));
  EXPECT_EQ(ScaleAtForceLimit(6, &command), 0.5);  // in the band: (6 - 5) / 2
  EXPECT_EQ(ScaleAtForceLimit(5, &command), 0.0);  // at the limit: exploration stops
  EXPECT_TRUE(NearEach(command.u_exp, VectorJ::Zero(3), 0));
  EXPECT_EQ(ScaleAtForceLimit(4, &command), -0.5);  // over: (4 - 5) / 2, backs off
  EXPECT_TRUE(NearEach(command.u_exp, Vec({-2.5, 0, 0}), 1e-15));
  EXPECT_EQ(ScaleAtForceLimit(1, &command), -1.0);  // far over: (1 - 5) / 2 -> -1
}

TEST(JointSetpointTest, NullSpaceTermIsAdded) {
  JointSetpointParams params = BaseParams();
  params.null_space = {.gain_per_s = 0.7, .pinv_damping = 0, .max_speed_rad_per_s = 1e9};
  // A 4-joint arm so that J_p has a null space: J_p = [[1,0,0,0],[0,1,0,0],[0,0,1,1]].
  Jacobian6 J = Jacobian6::Zero(6, 4);
  J(0, 0) = 1;
  J(1, 1) = 1;
  J(2, 2) = 1;
  J(2, 3) = 1;
  const VectorJ K = Vec({3, 1, 2, 4});
  const JointLimits limits = WideLimits(4);
  const JointSetpointController controller(params, K, limits);
  const VectorJ q = Vec({0.5, -1, 1.5, -0.3});
  SetpointCommand command;
  controller.Compute(q, q + Vec({0.1, 0, 0, 0}), J, Eigen::Vector3d::UnitX(), Still(4),
                     &command);
  const VectorJ expected_null =
      NullSpacePostureVelocity(q, J.topRows<3>(), K, limits, params.null_space);
  ASSERT_GT(expected_null.norm(), 0.1);
  EXPECT_TRUE(NearEach(command.u_null, expected_null, 0));
  EXPECT_TRUE(NearEach(command.u, command.u_exp + command.u_cor + command.u_null, 1e-15));
}

// measured_torque: the law acts on the transmitted torque tau_ext, not on the deflection. Same
// arm as Equations6And7ByHand (K = (2, 4, 0.5), d_hat_q = (3, 4, 12) / 13), no deflection at all
// (q_d = q), and tau_ext = K (0.43, -0.26, 0.12) = (0.86, -1.04, 0.06): the law must give what the
// paper's law gives for that deflection. f_hat = (0.86, -0.52, -0.8), u_cor = (-2, 1.5, 0).
TEST(JointSetpointTest, MeasuredTorqueActsOnTheTransmittedForce) {
  JointSetpointParams params = BaseParams();
  params.measured_torque = true;
  const VectorJ K = Vec({2, 4, 0.5});
  const JointSetpointController controller(params, K, WideLimits(3));
  const VectorJ q = Vec({0.1, 0.2, 0.3});
  SetpointCommand command;
  controller.Compute(q, q, HandJacobian(), Eigen::Vector3d(0.6, 0.8, 0),
                     Vec({0.86, -1.04, 0.06}), &command);
  EXPECT_TRUE(NearEach(command.f_hat_WE, Eigen::Vector3d(0.86, -0.52, -0.8), 1e-14));
  EXPECT_TRUE(NearEach(command.u_cor, Vec({-2, 1.5, 0}), 1e-14));
  EXPECT_TRUE(NearEach(command.u_exp, Vec({3, 4, 12}), 1e-14));

  // Over the force limit (10 N, band 2) on the transmitted force though the spring commands
  // nothing: tau_ext = J_p^T (12, 0, 0) = (12, 0, 12), |f| = 12 -> s = (10 - 12) / 2 = -1.
  controller.Compute(q, q, HandJacobian(), Eigen::Vector3d(0.6, 0.8, 0),
                     Vec({12, 0, 12}), &command);
  EXPECT_TRUE(NearEach(command.f_hat_WE, Eigen::Vector3d(12, 0, 0), 1e-14));
  EXPECT_EQ(command.exploration_scale, -1.0);
  // It backs off along the measured force, not along -d_hat (which would press on across it):
  // s kappa_d K^-1 J_p^T f_hat / |f_hat| = -10 K^-1 J_p^T (1, 0, 0) = -10 K^-1 (1, 0, 1)
  // = (-5, 0, -20).
  EXPECT_TRUE(NearEach(command.u_exp, Vec({-5, 0, -20}), 1e-14));
  // The paper's law backs off along -d_hat: -(3, 4, 12) for the same deflection.
  JointSetpointParams paper = params;
  paper.measured_torque = false;
  const JointSetpointController paper_law(paper, K, WideLimits(3));
  paper_law.Compute(q, q + Vec({6, 0, 24}), HandJacobian(), Eigen::Vector3d(0.6, 0.8, 0),
                    Still(3), &command);
  EXPECT_EQ(command.exploration_scale, -1.0);
  EXPECT_TRUE(NearEach(command.u_exp, Vec({-3, -4, -12}), 1e-14));
}

TEST(JointSetpointTest, ValidateNamesFieldValueAndExpectation) {
  EXPECT_EQ(BaseParams().Validate(), kValid);
  EXPECT_EQ(JointSetpointParams{}.Validate(), Problem("kappa_d_N_per_s", "0", "a finite value > 0"));
  JointSetpointParams params = BaseParams();
  params.k_cor_per_s = -1;
  EXPECT_EQ(params.Validate(), Problem("k_cor_per_s", "-1", "a finite value >= 0"));
  params = BaseParams();
  params.pinv_damping = std::numeric_limits<double>::infinity();
  EXPECT_EQ(params.Validate(), Problem("pinv_damping", "inf", "a finite value >= 0"));
  params = BaseParams();
  params.force_limit.band_N = 0;
  EXPECT_EQ(params.Validate(), Problem("force_limit.band_N", "0", "a finite value > 0"));
  params = BaseParams();
  params.force_limit.limit_N = -5;
  EXPECT_EQ(params.Validate(), Problem("force_limit.limit_N", "-5", "a finite value > 0"));
  params = BaseParams();
  params.null_space.gain_per_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(params.Validate(), Problem("null_space.gain_per_s", "nan", "a finite value >= 0"));
  params = BaseParams();
  params.null_space.pinv_damping = -0.5;
  EXPECT_EQ(params.Validate(), Problem("null_space.pinv_damping", "-0.5", "a finite value >= 0"));
}

// The constructor's ConfigError ("" when it accepted), checked against the problem it names.
std::string ConstructorError(const JointSetpointParams& params, const VectorJ& stiffness,
                             const JointLimits& limits) {
  try {
    const JointSetpointController controller(params, stiffness, limits);
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.file(), "JointSetpointController");
    EXPECT_EQ(error.what(), "JointSetpointController: " + error.message());
    return error.what();
  }
  return "";
}

TEST(JointSetpointTest, ConstructorRejectsBadParamsAndArm) {
  EXPECT_EQ(ConstructorError(BaseParams(), Vec({1, 2, 3}), WideLimits(3)), "");
  EXPECT_EQ(ConstructorError(JointSetpointParams{}, Vec({1, 2, 3}), WideLimits(3)),
            "JointSetpointController: field 'kappa_d_N_per_s': expected a finite value > 0, got 0");
  EXPECT_EQ(ConstructorError(BaseParams(), Vec({1, 0, 3}), WideLimits(3)),
            "JointSetpointController: field 'stiffness[1]': expected a finite value > 0, got 0");
  EXPECT_EQ(ConstructorError(BaseParams(), VectorJ(0), JointLimits{}),
            "JointSetpointController: field 'stiffness': expected 1 to 7 entries, got 0 entries");
  EXPECT_EQ(ConstructorError(BaseParams(), Vec({1, 2, 3}), WideLimits(2)),
            "JointSetpointController: field 'limits.lower': expected 3 entries, got 2 entries");
  EXPECT_EQ(
      ConstructorError(BaseParams(), Vec({1, 2, 3}), JointLimits{Vec({-1, -1, 1}), Vec({1, 1, 1})}),
      "JointSetpointController: field 'limits.upper[2]': expected > limits.lower[2] (1), got 1");
}

TEST(IntegrateSetpointTest, EulerStepInsideTheLimits) {
  // Limits [-1, 1] and [0, 2], margin 0.125: allowed [-0.875, 0.875] and [0.125, 1.875].
  const JointLimits limits{Vec({-1, 0}), Vec({1, 2})};
  VectorJ q_d = Vec({0.5, 1});
  // q_d + u dt = (0.5 + 1 * 0.25, 1 - 3 * 0.25) = (0.75, 0.25): both inside, unchanged.
  IntegrateSetpoint(Vec({1, -3}), 0.25, limits, 0.125, &q_d);
  EXPECT_TRUE(NearEach(q_d, Vec({0.75, 0.25}), 0));
}

TEST(IntegrateSetpointTest, ClampsToTheLimitsLessTheMargin) {
  const JointLimits limits{Vec({-1, 0}), Vec({1, 2})};
  VectorJ q_d = Vec({0.5, 1});
  // (0.5 + 10 * 0.25, 1 - 10 * 0.25) = (3, -1.5) -> clamped to (1 - 0.1, 0 + 0.1).
  IntegrateSetpoint(Vec({10, -10}), 0.25, limits, 0.1, &q_d);
  EXPECT_EQ(q_d(0), 1 - 0.1);
  EXPECT_EQ(q_d(1), 0 + 0.1);
  // A set-point already outside the allowed band (e.g. after a margin change) is pulled in even
  // with u = 0.
  q_d = Vec({-1, 2});
  IntegrateSetpoint(Vec({0, 0}), 0.25, limits, 0.1, &q_d);
  EXPECT_EQ(q_d(0), -1 + 0.1);
  EXPECT_EQ(q_d(1), 2 - 0.1);
}

}  // namespace
}  // namespace ajar::controller
