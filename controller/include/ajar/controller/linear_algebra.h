#pragma once
// Small allocation-free linear-algebra helpers the control laws share.
#include <Eigen/Cholesky>

#include "ajar/controller/types.h"

namespace ajar::controller {

/// J^# x with the damped pseudo-inverse J^# = J^T (J J^T + lambda^2 I)^-1, for a 6 x n Jacobian.
/// lambda (>= 0) keeps the result bounded near singularities; lambda = 0 is the Moore-Penrose
/// pseudo-inverse of a full-row-rank J.
VectorJ DampedPseudoInverseTimes(const Jacobian6& J, const Eigen::Matrix<double, 6, 1>& x,
                                 double lambda);

/// The same pseudo-inverse applied to several vectors: J J^T + lambda^2 I is factored once. Holds
/// a reference to J, which must outlive it and stay unchanged.
class DampedPseudoInverse6 {
 public:
  DampedPseudoInverse6(const Jacobian6& J, double lambda) noexcept;
  /// J^# x, bit for bit what DampedPseudoInverseTimes(J, x, lambda) returns.
  VectorJ Times(const Eigen::Matrix<double, 6, 1>& x) const noexcept;
  Eigen::Index cols() const noexcept { return J_.cols(); }  ///< n: the joints

 private:
  const Jacobian6& J_;
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt_;
};

/// The same for a 3 x n translational Jacobian.
VectorJ DampedPseudoInverseTimes(const Jacobian3& J, const Eigen::Vector3d& x, double lambda);

/// The static force f_WE (N, in W) that a joint torque tau (N m) exerts at the end-effector point
/// through the translational Jacobian J_p: the least-squares solution of J_p^T f = tau,
/// f = (J_p J_p^T + lambda^2 I)^-1 J_p tau. With a point grasp (free rotation) this is the whole
/// static hand force.
Eigen::Vector3d StaticForceFromTorque(const Jacobian3& J_p, const VectorJ& tau, double lambda);

}  // namespace ajar::controller
