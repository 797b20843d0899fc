#include "ajar/controller/joint_impedance.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "param_checks.h"

namespace ajar::controller {

void JointImpedance(const VectorJ& q, const VectorJ& qdot, const VectorJ& q_d, const VectorJ& g,
                    const MatrixJ& M, const JointImpedanceParams& params,
                    JointImpedanceCommand* command) {
  const Eigen::Index n = q.size();
  const VectorJ& K = params.stiffness_Nm_per_rad;

  // m_ii = 1 / (M^-1)_ii: the inertia joint i feels when the other joints move freely. LLT on a
  // MatrixJ keeps its factor inline (fixed maximum size), so this allocates nothing.
  // With M = L L^T, M^-1 = L^-T L^-1 and (M^-1)_ii is the squared norm of column i of L^-1: one
  // triangular solve for all joints.
  const Eigen::LLT<MatrixJ> llt(M);
  const bool factored = llt.info() == Eigen::Success;
  MatrixJ L_inv = MatrixJ::Identity(n, n);
  if (factored) llt.matrixL().solveInPlace(L_inv);
  command->damping_Nms.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    // A mass matrix that is not SPD is a model error; it must not stop the loop. Fall back to the
    // diagonal M_ii (over-damps coupled joints, but stays bounded) rather than throw.
    double inertia = std::max(M(i, i), 0.0);
    if (factored) {
      const double inv_ii = L_inv.col(i).squaredNorm();
      if (inv_ii > 0 && std::isfinite(inv_ii)) inertia = 1.0 / inv_ii;
    }
    command->damping_Nms(i) = 2.0 * params.damping_ratio * std::sqrt(K(i) * inertia);
  }

  command->tau_Nm = K.cwiseProduct(q_d - q) - command->damping_Nms.cwiseProduct(qdot) + g;
  command->saturated_joints = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double limit = params.torque_limit_Nm(i);
    double& tau = command->tau_Nm(i);
    if (tau > limit) {
      tau = limit;
      ++command->saturated_joints;
    } else if (tau < -limit) {
      tau = -limit;
      ++command->saturated_joints;
    }
  }
}

ConfigCheck JointImpedanceParams::Validate(int num_joints) const {
  if (num_joints < 1 || num_joints > kMaxJoints) {
    return ConfigProblem{"num_joints", std::to_string(num_joints),
                         "1 to " + std::to_string(kMaxJoints), ""};
  }
  return FirstProblem({
      internal::CheckPositiveVector("stiffness_Nm_per_rad", stiffness_Nm_per_rad, num_joints),
      CheckPositive("damping_ratio", damping_ratio),
      internal::CheckPositiveVector("torque_limit_Nm", torque_limit_Nm, num_joints),
  });
}

}  // namespace ajar::controller
