#pragma once
// Cartesian-compliance set-point law, eqs. (4) and (5) of Lutscher & Cheng:
//   u_exp = J^# [nu_d d_hat_p, 0]^T                                    (4)
//   dp_perp = (I_3 - d_hat_p d_hat_p^T) dp,   dp = p_d - p
//   u_cor = -k_cor J^# [dp_perp, 0]^T                                  (5)
// with J^# the damped pseudo-inverse (linear_algebra.h). Closed-loop aim: the virtual end-effector
// p_d moves along the estimate at nu_d while the offset p_d - p (hence, for an isotropic Cartesian
// stiffness, the static force) is kept parallel to d_hat_p.
//
// For a Cartesian-compliant robot (admittance.h) the virtual set-point is p_d itself, and the
// bracketed Cartesian velocity of (4) + (5) is p_d's own velocity:
//   p_d_dot = s nu_d d_hat_p - k_cor (I_3 - d_hat_p d_hat_p^T)(p_d - p)
// CartesianSetpointVelocity() is that law; CartesianSetpoint() maps it through J^# for a robot
// whose virtual end-effector is a configuration q_d. Both are the one law, written once.
//
// J is the Jacobian of the *virtual* manipulator (at q_d): u moves the virtual configuration.
// Real-time contract: neither function allocates, blocks nor throws.
#include "ajar/controller/config_error.h"
#include "ajar/controller/types.h"

namespace ajar::controller {

struct CartesianSetpointParams {
  double nu_d_m_per_s = 0;  ///< nu_d: exploration speed of the virtual end-effector (> 0)
  double k_cor_per_s = 0;   ///< k_cor (>= 0)
  double pinv_damping = 0;  ///< lambda of J^# (>= 0)
  ConfigCheck Validate() const;  ///< nothing when usable, else the first problem
};

/// Terms of eqs. (4) and (5), rad/s (n x 1).
struct CartesianSetpointTerms {
  VectorJ u_exp;
  VectorJ u_cor;
};

/// p_d_dot (m/s, in W), the bracket of eqs. (4) + (5): s nu_d d_hat - k_cor (I - d_hat d_hat^T) dp.
/// d_hat_W: unit estimate; dp_W = p_d - p (m, in W); exploration_scale (in [-1, 1]) multiplies
/// nu_d: the force limit's s (force_limit.h), or 1. params.pinv_damping is not used here.
/// Linear in (exploration_scale, dp_W) together: scale 0 gives the correction alone, dp 0 the
/// exploration alone.
Eigen::Vector3d CartesianSetpointVelocity(const Eigen::Vector3d& d_hat_W,
                                          const Eigen::Vector3d& dp_W, double exploration_scale,
                                          const CartesianSetpointParams& params) noexcept;

/// The same law for a virtual configuration: u_exp and u_cor are J^# [p_d_dot's two parts, 0].
/// Arguments as for CartesianSetpointVelocity().
void CartesianSetpoint(const Jacobian6& J_WE_virtual, const Eigen::Vector3d& d_hat_W,
                       const Eigen::Vector3d& dp_W, double exploration_scale,
                       const CartesianSetpointParams& params, CartesianSetpointTerms* terms);

}  // namespace ajar::controller
