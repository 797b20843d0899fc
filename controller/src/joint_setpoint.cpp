#include "ajar/controller/joint_setpoint.h"

#include <algorithm>

#include "ajar/controller/linear_algebra.h"
#include "param_checks.h"

namespace ajar::controller {
namespace {

// Below this |u_exp| (rad/s) the joint-space direction d_hat_q is rounding noise: J_p^T d_hat_p
// vanishes only when the arm is singular along d_hat_p. A direction is then not defined, so the
// correction acts on the whole deflection instead of on its part across d_hat_q.
constexpr double kMinExplorationSpeed = 1e-12;

}  // namespace

JointSetpointController::JointSetpointController(const JointSetpointParams& params,
                                                 const VectorJ& stiffness,
                                                 const JointLimits& limits)
    : params_(params), stiffness_(stiffness), limits_(limits) {
  ThrowIfInvalid("JointSetpointController",
                 FirstProblem({params.Validate(), internal::CheckArm(stiffness, limits)}));
}

void JointSetpointController::Compute(const VectorJ& q, const VectorJ& q_d, const Jacobian6& J_WE,
                                      const Eigen::Vector3d& d_hat_W, const VectorJ& tau_ext,
                                      SetpointCommand* command, const VectorJ& w_clear,
                                      double hand_speed_m_per_s) const {
  const Eigen::Index n = q.size();
  // The wrench's angular part is zero (point grasp, Sec. 2), so J^T [f, 0] = J_p^T f.
  const Jacobian3 J_p = J_WE.topRows<3>();

  // Eq. (6): u_exp = K_q^-1 J_p^T (kappa_d d_hat_p).
  const Eigen::Vector3d force_rate = params_.kappa_d_N_per_s * d_hat_W;
  VectorJ u_exp_raw(n);
  u_exp_raw.noalias() = J_p.transpose() * force_rate;
  u_exp_raw.array() /= stiffness_.array();

  // Eq. (7): remove the deflection's part across d_hat_q = u_exp / |u_exp|. With measured_torque
  // the deflection is the one the transmitted torque amounts to, K_q^-1 tau_ext.
  const VectorJ dq = q_d - q;
  VectorJ dq_perp = dq;
  if (params_.measured_torque) dq_perp.array() = tau_ext.array() / stiffness_.array();
  const double u_exp_norm = u_exp_raw.norm();
  if (u_exp_norm > kMinExplorationSpeed) {
    const VectorJ d_hat_q = u_exp_raw / u_exp_norm;
    dq_perp -= d_hat_q.dot(dq_perp) * d_hat_q;
  }
  command->u_cor = -params_.k_cor_per_s * dq_perp;

  // Force limit: the force the spring deflection commands at the hand, or the one it transmits.
  if (params_.measured_torque) {
    command->f_hat_WE = StaticForceFromTorque(J_p, tau_ext, params_.pinv_damping);
  } else {
    const VectorJ tau_spring = stiffness_.cwiseProduct(dq);
    command->f_hat_WE = StaticForceFromTorque(J_p, tau_spring, params_.pinv_damping);
  }
  const double f_hat_norm = command->f_hat_WE.norm();
  command->exploration_scale = ExplorationScale(f_hat_norm, params_.force_limit);
  command->u_exp = command->exploration_scale * u_exp_raw;
  // Past the limit (s < 0) eq. (6) backs the set-point off along -d_hat, which relieves the force
  // only where it points along d_hat. A start guessed across a drawer's axis presses the drawer
  // sideways, where -d_hat is as blocked as +d_hat: backing off along it built 180-690 N at
  // kappa_d. With measured_torque the back-off runs along the measured force instead, at the same
  // rate: K_q du = s kappa_d J_p^T f_hat / |f_hat| lowers the hand force whichever way it points.
  if (params_.measured_torque && command->exploration_scale < 0 && f_hat_norm > 0) {
    command->u_exp.noalias() =
        J_p.transpose() * ((command->exploration_scale * params_.kappa_d_N_per_s / f_hat_norm) *
                           command->f_hat_WE);
    command->u_exp.array() /= stiffness_.array();
  }

  command->u_null =
      NullSpacePostureVelocity(q, J_p, stiffness_, limits_, params_.null_space, w_clear,
                               hand_speed_m_per_s);
  command->u = command->u_exp + command->u_cor + command->u_null;
}

ConfigCheck JointSetpointParams::Validate() const {
  return FirstProblem({
      CheckPositive("kappa_d_N_per_s", kappa_d_N_per_s),
      CheckNonNegative("k_cor_per_s", k_cor_per_s),
      CheckNonNegative("pinv_damping", pinv_damping),
      Within("force_limit", force_limit.Validate()),
      Within("null_space", null_space.Validate()),
  });
}

void IntegrateSetpoint(const VectorJ& u, double dt_s, const JointLimits& limits, double margin_rad,
                       VectorJ* q_d) {
  for (Eigen::Index i = 0; i < q_d->size(); ++i) {
    const double lower = limits.lower(i) + margin_rad;
    const double upper = limits.upper(i) - margin_rad;
    // min(max()) rather than std::clamp: a margin wider than half the range (lower > upper) is
    // undefined behaviour for std::clamp; here it pins the joint at upper - margin.
    (*q_d)(i) = std::min(std::max((*q_d)(i) + u(i) * dt_s, lower), upper);
  }
}

}  // namespace ajar::controller
