#include "ajar/controller/follow_setpoint.h"

#include "ajar/controller/linear_algebra.h"
#include "param_checks.h"

namespace ajar::controller {

FollowSetpointController::FollowSetpointController(const FollowSetpointParams& params,
                                                   const VectorJ& stiffness,
                                                   const JointLimits& limits)
    : params_(params), stiffness_(stiffness), limits_(limits) {
  ThrowIfInvalid("FollowSetpointController",
                 FirstProblem({params.Validate(), internal::CheckArm(stiffness, limits)}));
}

void FollowSetpointController::Compute(const VectorJ& q, const VectorJ& q_d, const Jacobian6& J_WE,
                                       const Jacobian6& J_WE_d, const Eigen::Vector3d& p_WE,
                                       const Eigen::Vector3d& p_WE_d,
                                       const Eigen::Vector3d& d_hat_W,
                                       SetpointCommand* command) const {
  // The force limit sees the force the joint springs actually command, through the real
  // configuration, exactly as in the joint law, so the two laws stop at the same force.
  const Jacobian3 J_p = J_WE.topRows<3>();
  const VectorJ dq = q_d - q;
  const VectorJ tau_spring = stiffness_.cwiseProduct(dq);
  command->f_hat_WE = StaticForceFromTorque(J_p, tau_spring, params_.cartesian.pinv_damping);
  command->exploration_scale = ExplorationScale(command->f_hat_WE.norm(), params_.force_limit);

  // Eqs. (4), (5) on the virtual manipulator.
  const Eigen::Vector3d dp_W = p_WE_d - p_WE;
  CartesianSetpointTerms terms;
  CartesianSetpoint(J_WE_d, d_hat_W, dp_W, command->exploration_scale, params_.cartesian, &terms);
  command->u_exp = terms.u_exp;
  command->u_cor = terms.u_cor;

  command->u_null = NullSpacePostureVelocity(q, J_p, stiffness_, limits_, params_.null_space);
  command->u = command->u_exp + command->u_cor + command->u_null;
}

ConfigCheck FollowSetpointParams::Validate() const {
  return FirstProblem({
      Within("cartesian", cartesian.Validate()),
      Within("force_limit", force_limit.Validate()),
      Within("null_space", null_space.Validate()),
  });
}

}  // namespace ajar::controller
