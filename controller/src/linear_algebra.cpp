#include "ajar/controller/linear_algebra.h"

#include <Eigen/Cholesky>

namespace ajar::controller {

// All three solve a small SPD system on the task side (6 x 6 or 3 x 3, fixed size, so the LDLT
// lives on the stack) rather than the n x n joint side. LDLT (with pivoting) instead of LLT
// because with lambda = 0 and a rank-deficient J the matrix is only semi-definite: Eigen's LDLT
// then treats the zero pivots as a pseudo-inverse would, where LLT fails outright.

namespace {
Eigen::Matrix<double, 6, 6> DampedGram(const Jacobian6& J, double lambda) {
  Eigen::Matrix<double, 6, 6> JJt;
  JJt.noalias() = J * J.transpose();
  JJt.diagonal().array() += lambda * lambda;
  return JJt;
}
}  // namespace

DampedPseudoInverse6::DampedPseudoInverse6(const Jacobian6& J, double lambda) noexcept
    : J_(J), ldlt_(DampedGram(J, lambda)) {}

VectorJ DampedPseudoInverse6::Times(const Eigen::Matrix<double, 6, 1>& x) const noexcept {
  const Eigen::Matrix<double, 6, 1> y = ldlt_.solve(x);
  VectorJ result(J_.cols());
  result.noalias() = J_.transpose() * y;
  return result;
}

VectorJ DampedPseudoInverseTimes(const Jacobian6& J, const Eigen::Matrix<double, 6, 1>& x,
                                 double lambda) {
  return DampedPseudoInverse6(J, lambda).Times(x);
}

VectorJ DampedPseudoInverseTimes(const Jacobian3& J, const Eigen::Vector3d& x, double lambda) {
  Eigen::Matrix3d JJt;
  JJt.noalias() = J * J.transpose();
  JJt.diagonal().array() += lambda * lambda;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(JJt);
  const Eigen::Vector3d y = ldlt.solve(x);
  VectorJ result(J.cols());
  result.noalias() = J.transpose() * y;
  return result;
}

Eigen::Vector3d StaticForceFromTorque(const Jacobian3& J_p, const VectorJ& tau, double lambda) {
  Eigen::Matrix3d JJt;
  JJt.noalias() = J_p * J_p.transpose();
  JJt.diagonal().array() += lambda * lambda;
  Eigen::Vector3d J_tau;
  J_tau.noalias() = J_p * tau;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(JJt);
  return ldlt.solve(J_tau);
}

}  // namespace ajar::controller
