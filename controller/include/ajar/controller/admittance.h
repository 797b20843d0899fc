#pragma once
// Cartesian admittance of the mobile manipulator (Sec. 3.1 of Lutscher & Cheng), eq. (3):
// the wrist sensor's wrench drives the virtual target dynamics of a compliant frame C, whose pose
// X_WC the arm's position control then tracks.
//   translation:  M_p a_C + D_p v_C + K_p (p_WC - p_d) = f_ext_W,   f_ext_W = -f_WH
//   rotation:     M_r w_dot_C + D_r w_C = m_ext_W,                   m_ext_W = -m_WH
// f_WH, m_WH are the force and moment the robot applies to the environment at the grasp point
// (the project's sign, types.h); the environment pushes back with the opposite. At rest
//   f_WH = K_p (p_d - p_WC)
// which is the paper's f = K_p Delta p, Delta p = p_d - p: the static force lies along the offset,
// so the set-point law (cartesian_setpoint.h, CartesianSetpointVelocity) steers the force by
// moving p_d. M and D act on C's absolute motion (the paper's rewrite of (3) with p_d's own
// acceleration and velocity dropped). The rotational stiffness is zero ("damped force-follow
// behavior for the rotation"): the hand turns with the handle instead of fighting it. The
// rotation is about C's origin, the grasp point, so it does not move p_WC. Isotropic scalars.
//
// Discretisation, semi-implicit (symplectic) Euler with step h:
//   v+ = v + h (f_ext - D_p v - K_p (p - p_d)) / M_p,   p+ = p + h v+
//   w+ = w + h (m_ext - D_r w) / M_r,                   R_WC+ = exp([w+ h]x) R_WC
// (the exponential map: an AngleAxis of angle |w+| h about w+, the quaternion re-normalised).
// Stability: the translational step matrix has determinant 1 - h D/M and trace
// 2 - h D/M - h^2 K/M; it is stable (Jury) iff h^2 K + 2 h D < 4 M, i.e. h < 2 sqrt(M/K) without
// damping, less with it (h < 2 (sqrt(2) - 1) sqrt(M/K) ~ 0.83 sqrt(M/K) at critical damping
// D = 2 sqrt(M K)). The rotation is stable iff h D_r < 2 M_r. AdmittanceStableStepLimit() gives
// the bound; stay well below it (the discrete response is that of the continuous one only for
// h sqrt(K/M) << 1).
//
// Real-time contract: Update() neither allocates, blocks nor throws.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ajar/controller/config_error.h"

namespace ajar::controller {

/// Isotropic target dynamics of eq. (3). Every field finite and > 0.
struct AdmittanceParams {
  double mass_kg = 0;                  ///< M_p, translational virtual mass
  double damping_Ns_per_m = 0;         ///< D_p
  double stiffness_N_per_m = 0;        ///< K_p: the static force per metre of p_d - p_WC
  double rot_inertia_kgm2 = 0;         ///< M_r, rotational virtual inertia about the grasp point
  double rot_damping_Nms_per_rad = 0;  ///< D_r
  ConfigCheck Validate() const;  ///< nothing when usable, else the first problem
};

/// The largest step h (s) for which the discretisation above is stable: the smaller of
/// (sqrt(D_p^2 + 4 M_p K_p) - D_p) / K_p and 2 M_r / D_r. Stable only strictly below it.
double AdmittanceStableStepLimit(const AdmittanceParams& params);

class CartesianAdmittance {
 public:
  /// Throws ConfigError on params Validate() rejects. Starts at X_WC =
  /// identity, at rest.
  explicit CartesianAdmittance(const AdmittanceParams& params);

  /// Places C at X_WC (its rotation is re-orthonormalised through a quaternion), twist zero.
  void Reset(const Eigen::Isometry3d& X_WC);

  /// One step of h = dt_s (> 0) under the measured f_WH (N) and m_WH (N m, about the grasp point),
  /// both in W and applied by the robot, with the set-point p_d_W (m, in W).
  void Update(const Eigen::Vector3d& f_WH, const Eigen::Vector3d& m_WH,
              const Eigen::Vector3d& p_d_W, double dt_s) noexcept;

  /// The compliant frame's pose in W: what the arm's position control tracks.
  const Eigen::Isometry3d& X_WC() const { return X_WC_; }
  /// Translational velocity of C's origin, m/s, in W.
  const Eigen::Vector3d& v_WC() const { return v_WC_; }
  /// Angular velocity of C, rad/s, in W.
  const Eigen::Vector3d& w_WC() const { return w_WC_; }
  const AdmittanceParams& params() const { return params_; }

 private:
  AdmittanceParams params_;
  Eigen::Quaterniond q_WC_ = Eigen::Quaterniond::Identity();
  Eigen::Isometry3d X_WC_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_WC_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_WC_ = Eigen::Vector3d::Zero();
};

}  // namespace ajar::controller
