#include "ajar/controller/cartesian_setpoint.h"

#include <gtest/gtest.h>

#include "config_problem.h"

#include "test_util.h"

namespace ajar::controller {
namespace {

using test_support::kValid;
using test_support::Problem;

using test::NearEach;
using test::Vec;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// A square, invertible 6 x 6 Jacobian J = [[A, 0], [C, I_3]] with A = diag(1, 2, 4) and
// C = e_x e_x^T (joint 0 also rotates the hand about x). Its inverse is
// J^-1 = [[A^-1, 0], [-C A^-1, I_3]], so J^-1 [v, 0] = [A^-1 v, -(v_x, 0, 0)]:
// joint 3 undoes the rotation that joint 0 causes.
Jacobian6 SquareJacobian() {
  Jacobian6 J = Jacobian6::Zero(6, 6);
  J.diagonal() << 1, 2, 4, 1, 1, 1;
  J(3, 0) = 1;
  return J;
}

TEST(CartesianSetpointTest, Equations4And5OnASquareJacobian) {
  const CartesianSetpointParams params{.nu_d_m_per_s = 0.1, .k_cor_per_s = 2, .pinv_damping = 0};
  const Eigen::Vector3d d_hat(0.6, 0, 0.8);
  const Eigen::Vector3d dp(0.1, 0.2, 0.3);
  CartesianSetpointTerms terms;
  CartesianSetpoint(SquareJacobian(), d_hat, dp, 0.5, params, &terms);

  // Eq. (4): v = s nu_d d_hat = 0.5 * 0.1 * (0.6, 0, 0.8) = (0.03, 0, 0.04);
  // J^-1 [v, 0] = (0.03 / 1, 0 / 2, 0.04 / 4, -0.03, 0, 0).
  EXPECT_TRUE(NearEach(terms.u_exp, Vec({0.03, 0, 0.01, -0.03, 0, 0}), 1e-15));

  // Eq. (5): d_hat . dp = 0.06 + 0.24 = 0.3; dp_perp = dp - 0.3 d_hat
  // = (0.1 - 0.18, 0.2, 0.3 - 0.24) = (-0.08, 0.2, 0.06);
  // J^-1 [dp_perp, 0] = (-0.08, 0.1, 0.015, 0.08, 0, 0); times -k_cor = -2:
  EXPECT_TRUE(NearEach(terms.u_cor, Vec({0.16, -0.2, -0.03, -0.16, 0, 0}), 1e-15));

  // The virtual hand: moves along d_hat at s nu_d, without rotating ...
  Vector6d expected_exp;
  expected_exp << 0.03, 0, 0.04, 0, 0, 0;
  EXPECT_TRUE(NearEach(SquareJacobian() * terms.u_exp, expected_exp, 1e-15));
  // ... and the correction moves it back across d_hat only, at rate k_cor.
  Vector6d expected_cor;
  expected_cor << 0.16, -0.4, -0.12, 0, 0, 0;
  EXPECT_TRUE(NearEach(SquareJacobian() * terms.u_cor, expected_cor, 1e-15));
  EXPECT_NEAR((SquareJacobian() * terms.u_cor).head<3>().dot(d_hat), 0, 1e-15);
  // The one law: together they move the virtual hand at CartesianSetpointVelocity().
  Vector6d expected = Vector6d::Zero();
  expected.head<3>() = CartesianSetpointVelocity(d_hat, dp, 0.5, params);
  EXPECT_TRUE(NearEach(SquareJacobian() * (terms.u_exp + terms.u_cor), expected, 1e-15));
}

TEST(CartesianSetpointTest, OffsetAlongTheEstimateNeedsNoCorrection) {
  const CartesianSetpointParams params{.nu_d_m_per_s = 0.1, .k_cor_per_s = 2, .pinv_damping = 0};
  CartesianSetpointTerms terms;
  CartesianSetpoint(SquareJacobian(), Eigen::Vector3d(0.6, 0, 0.8), Eigen::Vector3d(0.3, 0, 0.4),
                    1.0, params, &terms);
  EXPECT_TRUE(NearEach(terms.u_cor, VectorJ::Zero(6), 1e-15));
  // Negative scale (over the force limit) reverses the exploration: -0.1 (0.6, 0, 0.8).
  CartesianSetpoint(SquareJacobian(), Eigen::Vector3d(0.6, 0, 0.8), Eigen::Vector3d::Zero(), -1.0,
                    params, &terms);
  EXPECT_TRUE(NearEach(terms.u_exp, Vec({-0.06, 0, -0.02, 0.06, 0, 0}), 1e-15));
}

TEST(CartesianSetpointTest, DampedRedundant) {
  // J = [I_6 | 0] (6 x 7), lambda = 1: J^T (I + I)^-1 x = [x / 2, 0].
  Jacobian6 J = Jacobian6::Zero(6, 7);
  J.leftCols<6>().setIdentity();
  const CartesianSetpointParams params{.nu_d_m_per_s = 0.2, .k_cor_per_s = 1, .pinv_damping = 1};
  CartesianSetpointTerms terms;
  // v = 1 * 0.2 * (0, 1, 0); dp_perp of (0.5, 0.25, 0) across y = (0.5, 0, 0).
  CartesianSetpoint(J, Eigen::Vector3d::UnitY(), Eigen::Vector3d(0.5, 0.25, 0), 1.0, params,
                    &terms);
  EXPECT_TRUE(NearEach(terms.u_exp, Vec({0, 0.1, 0, 0, 0, 0, 0}), 1e-15));
  EXPECT_TRUE(NearEach(terms.u_cor, Vec({-0.25, 0, 0, 0, 0, 0, 0}), 1e-15));
}

TEST(CartesianSetpointTest, SetpointVelocityByHand) {
  const CartesianSetpointParams params{.nu_d_m_per_s = 0.1, .k_cor_per_s = 2, .pinv_damping = 0};
  const Eigen::Vector3d d_hat(0.6, 0, 0.8);
  // s nu_d d_hat = 0.5 * 0.1 * (0.6, 0, 0.8) = (0.03, 0, 0.04); dp_perp of (0.1, 0.2, 0.3) is
  // (-0.08, 0.2, 0.06) (as above), times -k_cor = -2: (0.16, -0.4, -0.12). Sum:
  EXPECT_TRUE(
      NearEach(CartesianSetpointVelocity(d_hat, Eigen::Vector3d(0.1, 0.2, 0.3), 0.5, params),
               Eigen::Vector3d(0.19, -0.4, -0.08), 1e-15));
  // An offset along d_hat needs no correction: only s nu_d d_hat = -0.1 (0.6, 0, 0.8) is left.
  EXPECT_TRUE(NearEach(CartesianSetpointVelocity(d_hat, Eigen::Vector3d(0.3, 0, 0.4), -1.0, params),
                       Eigen::Vector3d(-0.06, 0, -0.08), 1e-15));
  // Scale 0, an offset straight across d_hat = e_z: p_d moves back at k_cor, -2 (0.05, -0.01, 0).
  EXPECT_TRUE(NearEach(CartesianSetpointVelocity(Eigen::Vector3d::UnitZ(),
                                                 Eigen::Vector3d(0.05, -0.01, 0.7), 0.0, params),
                       Eigen::Vector3d(-0.1, 0.02, 0), 1e-15));
}

TEST(CartesianSetpointTest, ValidateNamesFieldValueAndExpectation) {
  using P = CartesianSetpointParams;
  EXPECT_EQ((P{.nu_d_m_per_s = 0.1, .k_cor_per_s = 0, .pinv_damping = 0}).Validate(), kValid);
  EXPECT_EQ(P{}.Validate(), Problem("nu_d_m_per_s", "0", "a finite value > 0"));
  EXPECT_EQ((P{.nu_d_m_per_s = 0.1, .k_cor_per_s = -2, .pinv_damping = 0}).Validate(),
            Problem("k_cor_per_s", "-2", "a finite value >= 0"));
  EXPECT_EQ((P{.nu_d_m_per_s = 0.1, .k_cor_per_s = 1, .pinv_damping = -0.01}).Validate(),
            Problem("pinv_damping", "-0.01", "a finite value >= 0"));
}

}  // namespace
}  // namespace ajar::controller
