#include "ajar/controller/null_space_posture.h"

#include <Eigen/Cholesky>

namespace ajar::controller {

VectorJ NullSpacePostureVelocity(const VectorJ& q, const Jacobian3& J_p, const VectorJ& stiffness,
                                 const JointLimits& limits, const NullSpacePostureParams& params) {
  const Eigen::Index n = q.size();
  VectorJ u_null = VectorJ::Zero(n);
  if (params.gain_per_s == 0 || n == 0) return u_null;

  const VectorJ range = limits.upper - limits.lower;
  const double range_min = range.minCoeff();
  // w_i = -(q_i - qbar_i) (r_min / r_i)^2 = n r_min^2 dF/dq_i (eq. 9).
  VectorJ w(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double middle = 0.5 * (limits.upper(i) + limits.lower(i));
    const double ratio = range_min / range(i);
    w(i) = -(q(i) - middle) * ratio * ratio;
  }

  // Orthogonal projection of w onto the set-point changes that add no static hand force,
  // null(J_p K): P w = w - A^T (A A^T + lambda^2 I)^-1 A w with A = J_p K. Being an orthogonal
  // projector, P keeps w^T P w >= 0, so the term never descends eq. (9).
  Jacobian3 A = J_p * stiffness.asDiagonal();
  Eigen::Matrix3d AAt;
  AAt.noalias() = A * A.transpose();
  AAt.diagonal().array() += params.pinv_damping * params.pinv_damping;
  Eigen::Vector3d Aw;
  Aw.noalias() = A * w;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(AAt);
  const Eigen::Vector3d y = ldlt.solve(Aw);
  VectorJ projected = w;
  projected.noalias() -= A.transpose() * y;

  u_null = params.gain_per_s * projected;
  const double fastest = u_null.cwiseAbs().maxCoeff();
  if (fastest > params.max_speed_rad_per_s) u_null *= params.max_speed_rad_per_s / fastest;
  return u_null;
}

ConfigCheck NullSpacePostureParams::Validate() const {
  return FirstProblem({
      CheckNonNegative("gain_per_s", gain_per_s),
      CheckNonNegative("pinv_damping", pinv_damping),
      CheckPositive("max_speed_rad_per_s", max_speed_rad_per_s),
  });
}

}  // namespace ajar::controller
