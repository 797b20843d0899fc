#include "ajar/controller/cartesian_setpoint.h"

#include "ajar/controller/linear_algebra.h"
#include "param_checks.h"

namespace ajar::controller {

void CartesianSetpoint(const Jacobian6& J_WE_virtual, const Eigen::Vector3d& d_hat_W,
                       const Eigen::Vector3d& dp_W, double exploration_scale,
                       const CartesianSetpointParams& params, CartesianSetpointTerms* terms) {
  // The angular rows ask for zero rotation of the virtual hand: the 6D J^# keeps the virtual
  // orientation where it is while the virtual point moves.
  Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();

  // Eq. (4): u_exp = J^# [s nu_d d_hat_p, 0].
  twist.head<3>() = (exploration_scale * params.nu_d_m_per_s) * d_hat_W;
  terms->u_exp = DampedPseudoInverseTimes(J_WE_virtual, twist, params.pinv_damping);

  // Eq. (5): u_cor = -k_cor J^# [(I - d d^T) dp, 0].
  twist.head<3>() = dp_W - d_hat_W.dot(dp_W) * d_hat_W;
  terms->u_cor =
      -params.k_cor_per_s * DampedPseudoInverseTimes(J_WE_virtual, twist, params.pinv_damping);
}

std::string ValidateCartesianSetpointParams(const CartesianSetpointParams& params) {
  for (const std::string& error : {
           internal::CheckPositive("nu_d_m_per_s", params.nu_d_m_per_s),
           internal::CheckNonNegative("k_cor_per_s", params.k_cor_per_s),
           internal::CheckNonNegative("pinv_damping", params.pinv_damping),
       }) {
    if (!error.empty()) return error;
  }
  return "";
}

}  // namespace ajar::controller
