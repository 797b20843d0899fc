// One full control cycle allocates nothing (the real-time contract of every controller header),
// witnessed by tests/support/allocation_counter.h.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include "ajar/controller/constraint_estimator.h"
#include "ajar/controller/follow_setpoint.h"
#include "ajar/controller/joint_impedance.h"
#include "ajar/controller/joint_limit_quality.h"
#include "ajar/controller/joint_setpoint.h"
#include "ajar/controller/linear_algebra.h"
#include "ajar/controller/null_space_posture.h"
#include "allocation_counter.h"
#include "test_util.h"

namespace ajar::controller {
namespace {

using test::Vec;

// A 7-joint arm-like configuration with entries of both signs, so no product is trivially zero.
Jacobian6 ArmJacobian(double shift) {
  Jacobian6 J(6, 7);
  J << 0.1, -0.4, 0.3, 0.25, -0.05, 0.12, 0.0,  //
      0.5, 0.02, -0.2, 0.11, 0.3, -0.07, 0.01,  //
      0.0, 0.45, 0.15, -0.3, 0.08, 0.2, -0.02,  //
      0.0, 0.2, -0.5, 0.6, 0.1, -0.9, 0.3,      //
      0.0, 0.9, 0.4, -0.3, 0.7, 0.2, -0.1,      //
      1.0, 0.1, 0.7, 0.5, -0.6, 0.3, 0.95;
  J.array() += shift;
  return J;
}

TEST(ControlCycleAllocTest, FullCycleAllocatesNothing) {
  constexpr int n = 7;
  const VectorJ K = Vec({800, 800, 500, 500, 200, 100, 100});
  const JointLimits limits{Vec({-2.9, -2.0, -2.9, -2.0, -2.9, -2.0, -2.9}),
                           Vec({2.9, 2.0, 2.9, 2.0, 2.9, 2.0, 2.9})};

  // Set-up: everything that may allocate happens here.
  ConstraintEstimator estimator({.window_size = 8, .deadband_m_per_s = 0.01});
  estimator.Reset(Eigen::Vector3d(1, 0, 0));
  const JointSetpointController joint_law({.kappa_d_N_per_s = 5,
                                           .k_cor_per_s = 2,
                                           .pinv_damping = 0.01,
                                           .measured_torque = true,  // ajar's addition too
                                           .force_limit = {.limit_N = 40, .band_N = 5},
                                           .null_space = {.gain_per_s = 0.5,
                                                          .pinv_damping = 0.01,
                                                          .max_speed_rad_per_s = 1e9,
                                                          .clearance_gain_per_s = 2,  // and this
                                                          .clearance_free_angle_rad = 0.3,
                                                          .clearance_turn_radius_m = 0.3}},
                                          K, limits);
  // Three forearm points, as SetpointRobotController makes them.
  ForearmPoint forearm[3];
  for (int k = 0; k < 3; ++k) {
    forearm[k].p_EP_W = Eigen::Vector3d(0.1 * (k + 1), -0.05 * k, 0.2);
    forearm[k].J_EP = ArmJacobian(0.02 * k).topRows<3>();
  }
  VectorJ w_clear(n);
  const FollowSetpointController follow_law(
      {.cartesian = {.nu_d_m_per_s = 0.05, .k_cor_per_s = 2, .pinv_damping = 0.01},
       .force_limit = {.limit_N = 40, .band_N = 5},
       .null_space = {.gain_per_s = 0.5, .pinv_damping = 0.01, .max_speed_rad_per_s = 1e9}},
      K, limits);
  const JointImpedanceParams impedance{.stiffness_Nm_per_rad = K,
                                       .damping_ratio = 0.7,
                                       .torque_limit_Nm = VectorJ::Constant(n, 30.0)};
  MatrixJ M = MatrixJ::Identity(n, n);
  M(0, 1) = M(1, 0) = 0.2;
  M(2, 3) = M(3, 2) = -0.1;
  const VectorJ q = Vec({0.3, -0.8, 1.1, 1.5, -0.4, 0.9, 0.2});
  VectorJ q_d = q + VectorJ::Constant(n, 0.01);
  const VectorJ qdot = VectorJ::Constant(n, 0.05);
  const VectorJ g = VectorJ::Constant(n, 1.5);
  const Jacobian6 J_WE = ArmJacobian(0);
  const Jacobian6 J_WE_d = ArmJacobian(0.01);
  const Eigen::Vector3d p_WE(0.5, 0.1, 0.8);
  const Eigen::Vector3d p_WE_d(0.51, 0.1, 0.79);
  SetpointCommand joint_command;
  SetpointCommand follow_command;
  JointImpedanceCommand torque_command;
  Eigen::Matrix<double, 6, 1> twist;
  twist << 0.1, 0.2, 0.3, 0, 0, 0;
  double quality = 0;
  VectorJ other(n);

  test_support::AllocationCounter counter;
  for (int cycle = 0; cycle < 20; ++cycle) {
    const Eigen::Vector3d v_WE(0.02 + 0.001 * cycle, 0.01, -0.005);
    const ConstraintEstimate& estimate = estimator.Update(v_WE);
    w_clear = ForearmClearanceGradient(forearm, 3, estimate.d_hat_W, 0.3, n);
    joint_law.Compute(q, q_d, J_WE, estimate.d_hat_W, g, &joint_command, w_clear, v_WE.norm());
    IntegrateSetpoint(joint_command.u, 0.001, limits, 0.05, &q_d);
    JointImpedance(q, qdot, q_d, g, M, impedance, &torque_command);
    follow_law.Compute(q, q_d, J_WE, J_WE_d, p_WE, p_WE_d, estimate.d_hat_W, &follow_command);
    // The free functions on their own, too.
    other = DampedPseudoInverseTimes(J_WE, twist, 0.01);
    quality += JointLimitQuality(q_d, limits) + JointLimitQualityGradient(q_d, limits).sum();
  }
  EXPECT_EQ(counter.Stop(), 0) << "the control cycle allocated";
  // The cycle really ran: finite, non-trivial outputs.
  EXPECT_TRUE(estimator.estimate().valid());
  EXPECT_GT(joint_command.u.norm(), 0);
  EXPECT_GT(w_clear.norm(), 0);
  EXPECT_GT(follow_command.u.norm(), 0);
  EXPECT_GT(torque_command.tau_Nm.norm(), 0);
  EXPECT_TRUE(joint_command.u.allFinite() && follow_command.u.allFinite() &&
              torque_command.tau_Nm.allFinite() && other.allFinite() && std::isfinite(quality));
}

}  // namespace
}  // namespace ajar::controller
