#pragma once
// Joint-compliance set-point law, eqs. (6) and (7) of Lutscher & Cheng:
//   u_exp = K_q^-1 J^T [kappa_d d_hat_p, 0]^T                         (6)
//   d_hat_q = u_exp / |u_exp|,  dq_perp = (I_n - d_hat_q d_hat_q^T) (q_d - q)
//   u_cor = -k_cor dq_perp                                             (7)
//   u = s * u_exp + u_cor + u_null,   q_d <- q_d + u dt
// Closed-loop aim: the joint spring torque K_q (q_d - q) stays aligned with J^T [d_hat_p, 0], i.e.
// the static hand force points along the estimated tangent and grows at rate kappa_d (N/s) until
// the mechanism moves; under joint compliance that force is *not* along the Cartesian set-point
// offset, which is why the Cartesian baseline (follow_setpoint.h) fails on heavy mechanisms.
// s is the force-limit scale (force_limit.h), u_null the posture term (null_space_posture.h, with
// its forearm clearance objective when asked for).
//
// ajar's addition (not in the paper; off unless asked for, so the law above is eqs. (6)-(7)):
// measured_torque: the force the law acts on is what the hand transmits, estimated from the joint
// torque sensors, tau_ext = tau_J - g(q), not the spring's command K_q (q_d - q). Under joint
// compliance the two differ by the damping torque D_q qdot (and the arm's own inertia), which in
// motion presses the hand across the path and past the limit. Eq. (7) then removes the part of
// K_q^-1 tau_ext across d_hat_q, and the force limit bounds |f_hat| of tau_ext; past the limit
// (s < 0) exploration backs off along f_hat instead of along -d_hat, so that it relieves a force
// pointing across the estimate too (a start guessed across a drawer's axis).
//
// J is the arm's Jacobian at the measured q (forces act through the real configuration).
// Real-time contract: Compute() neither allocates, blocks nor throws.
#include "ajar/controller/force_limit.h"
#include "ajar/controller/null_space_posture.h"

#include "ajar/controller/types.h"

namespace ajar::controller {

struct JointSetpointParams {
  double kappa_d_N_per_s = 0;  ///< kappa_d: rate of force build-up along d_hat (> 0)
  double k_cor_per_s = 0;      ///< k_cor: correction gain (>= 0)
  double pinv_damping = 0;     ///< lambda of the force estimate's damped inverse (>= 0)
  bool measured_torque = false;  ///< act on tau_ext = tau_J - g(q) (see above)
  ForceLimitParams force_limit;
  NullSpacePostureParams null_space;
  /// Nothing when usable, else the first problem; a part's field is prefixed with the part's
  /// name ("force_limit.band_N").
  ConfigCheck Validate() const;
};

/// One cycle's output, with its parts for traces and tests. All (n x 1), rad/s unless noted.
struct SetpointCommand {
  VectorJ u;       ///< total set-point velocity: integrate into q_d
  VectorJ u_exp;   ///< exploration term, already scaled by exploration_scale
  VectorJ u_cor;   ///< correction term
  VectorJ u_null;  ///< null-space posture term
  /// The static hand force the law acts on, N, in W: the spring's command, or with
  /// measured_torque the force the joint torques say the hand transmits.
  Eigen::Vector3d f_hat_WE = Eigen::Vector3d::Zero();
  double exploration_scale = 0;                         ///< s in [-1, 1]
};

class JointSetpointController {
 public:
  /// stiffness: diag(K_q) (n x 1, N m/rad, > 0). Throws ConfigError on params Validate()
  /// rejects, or a stiffness or limits that do not describe an arm of 1 to kMaxJoints joints.
  JointSetpointController(const JointSetpointParams& params, const VectorJ& stiffness,
                          const JointLimits& limits);

  /// q, q_d: measured and virtual joint positions; J_WE: Jacobian at q; d_hat_W: unit estimate;
  /// tau_ext: measured joint torques less the model's gravity torques, N m (n x 1; read only
  /// with measured_torque); w_clear, hand_speed_m_per_s: the forearm clearance's gradient and the
  /// hand's speed (null_space_posture.h, read only with null_space.clearance_gain_per_s > 0).
  void Compute(const VectorJ& q, const VectorJ& q_d, const Jacobian6& J_WE,
               const Eigen::Vector3d& d_hat_W, const VectorJ& tau_ext, SetpointCommand* command,
               const VectorJ& w_clear = VectorJ(), double hand_speed_m_per_s = 0) const;

  const JointSetpointParams& params() const { return params_; }

 private:
  JointSetpointParams params_;
  VectorJ stiffness_;
  JointLimits limits_;
};

/// q_d <- q_d + u dt, clamped into [lower + margin, upper - margin] so the virtual arm never asks a
/// joint to push into its limit.
void IntegrateSetpoint(const VectorJ& u, double dt_s, const JointLimits& limits, double margin_rad,
                       VectorJ* q_d);

}  // namespace ajar::controller
