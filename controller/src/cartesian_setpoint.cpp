#include "ajar/controller/cartesian_setpoint.h"

#include "ajar/controller/linear_algebra.h"

namespace ajar::controller {

Eigen::Vector3d CartesianSetpointVelocity(const Eigen::Vector3d& d_hat_W,
                                          const Eigen::Vector3d& dp_W, double exploration_scale,
                                          const CartesianSetpointParams& params) noexcept {
  // Eq. (4)'s bracket: s nu_d d_hat_p. Eq. (5)'s: -k_cor (I - d d^T) dp.
  const Eigen::Vector3d dp_perp_W = dp_W - d_hat_W.dot(dp_W) * d_hat_W;
  return (exploration_scale * params.nu_d_m_per_s) * d_hat_W - params.k_cor_per_s * dp_perp_W;
}

void CartesianSetpoint(const Jacobian6& J_WE_virtual, const Eigen::Vector3d& d_hat_W,
                       const Eigen::Vector3d& dp_W, double exploration_scale,
                       const CartesianSetpointParams& params, CartesianSetpointTerms* terms) {
  // The angular rows ask for zero rotation of the virtual hand: the 6D J^# keeps the virtual
  // orientation where it is while the virtual point moves. The law is linear in (s, dp): its
  // exploration part is the velocity with dp = 0, its correction part the velocity with s = 0.
  Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
  twist.head<3>() =
      CartesianSetpointVelocity(d_hat_W, Eigen::Vector3d::Zero(), exploration_scale, params);
  terms->u_exp = DampedPseudoInverseTimes(J_WE_virtual, twist, params.pinv_damping);
  twist.head<3>() = CartesianSetpointVelocity(d_hat_W, dp_W, 0.0, params);
  terms->u_cor = DampedPseudoInverseTimes(J_WE_virtual, twist, params.pinv_damping);
}

ConfigCheck CartesianSetpointParams::Validate() const {
  return FirstProblem({
      CheckPositive("nu_d_m_per_s", nu_d_m_per_s),
      CheckNonNegative("k_cor_per_s", k_cor_per_s),
      CheckNonNegative("pinv_damping", pinv_damping),
  });
}

}  // namespace ajar::controller
