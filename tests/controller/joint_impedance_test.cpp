#include "ajar/controller/joint_impedance.h"

#include <gtest/gtest.h>

#include "config_problem.h"

#include <cmath>

#include "test_util.h"

namespace ajar::controller {
namespace {

using test_support::kValid;
using test_support::Problem;

using test::NearEach;
using test::Vec;

// M = [[2, 1], [1, 1]]: det = 1, M^-1 = [[1, -1], [-1, 2]], so m_ii = 1 / (M^-1)_ii = (1, 0.5),
// not the diagonal (2, 1).
MatrixJ CoupledMass() {
  MatrixJ M(2, 2);
  M << 2, 1,  //
      1, 1;
  return M;
}

// K = (4, 18), zeta = 1: D = 2 * 1 * sqrt(K m) = (2 sqrt(4 * 1), 2 sqrt(18 * 0.5)) = (4, 6).
JointImpedanceParams Params(double limit_0, double limit_1) {
  return JointImpedanceParams{
      .stiffness_Nm_per_rad = Vec({4, 18}),
      .damping_ratio = 1,
      .torque_limit_Nm = Vec({limit_0, limit_1}),
  };
}

// q = (0.25, -0.5), q_d = (0.75, 0): q_d - q = (0.5, 0.5) (exact in binary);
// qdot = (0.25, -0.5); g = (1, -2).
void RunLaw(const VectorJ& g, const JointImpedanceParams& params, JointImpedanceCommand* command) {
  JointImpedance(Vec({0.25, -0.5}), Vec({0.25, -0.5}), Vec({0.75, 0}), g, CoupledMass(), params,
                 command);
}

TEST(JointImpedanceTest, LawByHand) {
  JointImpedanceCommand command;
  RunLaw(Vec({1, -2}), Params(100, 100), &command);
  // Damping from 1 / (M^-1)_ii; with M_ii it would be (2 sqrt(8), 2 sqrt(18)) = (5.66, 8.49).
  EXPECT_TRUE(NearEach(command.damping_Nms, Vec({4, 6}), 1e-12));
  // tau_0 = 4 * 0.5 - 4 * 0.25 + 1 = 2;  tau_1 = 18 * 0.5 - 6 * (-0.5) - 2 = 9 + 3 - 2 = 10.
  EXPECT_TRUE(NearEach(command.tau_Nm, Vec({2, 10}), 1e-12));
  EXPECT_EQ(command.saturated_joints, 0);
}

TEST(JointImpedanceTest, SaturatesBothSigns) {
  JointImpedanceCommand command;
  // tau = (2, 9 + 3 - 30) = (2, -18); limits (1.5, 8) -> (1.5, -8), both saturated.
  RunLaw(Vec({1, -30}), Params(1.5, 8), &command);
  EXPECT_TRUE(NearEach(command.tau_Nm, Vec({1.5, -8}), 0));
  EXPECT_EQ(command.saturated_joints, 2);
  // Only joint 1 over: tau = (2, 10), limits (3, 9.5) -> (2, 9.5).
  RunLaw(Vec({1, -2}), Params(3, 9.5), &command);
  EXPECT_NEAR(command.tau_Nm(0), 2, 1e-12);
  EXPECT_EQ(command.tau_Nm(1), 9.5);
  EXPECT_EQ(command.saturated_joints, 1);
}

TEST(JointImpedanceTest, SaturationCountsOnlyTorquesBeyondTheLimit) {
  // Diagonal M = I, zero velocity, no gravity: tau = K dq exactly = (4 * 0.5, 18 * 0.5) = (2, 9).
  JointImpedanceCommand command;
  JointImpedance(Vec({0, 0}), Vec({0, 0}), Vec({0.5, 0.5}), Vec({0, 0}), MatrixJ::Identity(2, 2),
                 Params(2, 8.5), &command);
  EXPECT_EQ(command.tau_Nm(0), 2.0);  // exactly at the limit: passes, not counted
  EXPECT_EQ(command.tau_Nm(1), 8.5);  // beyond: clipped, counted
  EXPECT_EQ(command.saturated_joints, 1);
}

TEST(JointImpedanceTest, MassMatrixThatIsNotPositiveDefiniteFallsBackToItsDiagonal) {
  // M = diag(-1, 4) has no Cholesky factor; the law still returns finite torques, damping from
  // max(M_ii, 0) = (0, 4): D = (0, 2 sqrt(18 * 4)) = (0, 12 sqrt(2)).
  MatrixJ M = MatrixJ::Zero(2, 2);
  M.diagonal() << -1, 4;
  JointImpedanceCommand command;
  JointImpedance(Vec({0, 0}), Vec({1, 1}), Vec({0, 0}), Vec({0, 0}), M, Params(100, 100), &command);
  EXPECT_TRUE(NearEach(command.damping_Nms, Vec({0, 12 * std::sqrt(2.0)}), 1e-12));
  EXPECT_TRUE(command.tau_Nm.allFinite());
}

TEST(JointImpedanceTest, ValidateNamesFieldValueAndExpectation) {
  EXPECT_EQ(Params(1, 1).Validate(2), kValid);
  EXPECT_EQ(Params(1, 1).Validate(3), Problem("stiffness_Nm_per_rad", "2 entries", "3 entries"));
  EXPECT_EQ(Params(1, 1).Validate(8), Problem("num_joints", "8", "1 to 7"));
  EXPECT_EQ(Params(1, -1).Validate(2), Problem("torque_limit_Nm[1]", "-1", "a finite value > 0"));
  JointImpedanceParams params = Params(1, 1);
  params.damping_ratio = 0;
  EXPECT_EQ(params.Validate(2), Problem("damping_ratio", "0", "a finite value > 0"));
  params = Params(1, 1);
  params.stiffness_Nm_per_rad(0) = std::nan("");
  EXPECT_EQ(params.Validate(2), Problem("stiffness_Nm_per_rad[0]", "nan", "a finite value > 0"));
}

}  // namespace
}  // namespace ajar::controller
