#pragma once
// Joint impedance law (Sec. 1.2 of Lutscher & Cheng):
//   tau = K_q (q_d - q) - D_q qdot + g(q),   saturated at +-tau_max per joint.
// Damping: D_ii = 2 zeta sqrt(K_ii m_ii) with m_ii = 1 / (M^-1)_ii, the inertia joint i sees when
// the others move freely. (The diagonal M_ii instead over-damps a joint whose inertia couples
// strongly, and made a joint blow up near J2 = 0 in a study.) Closed-loop aim: each joint behaves
// like a spring-damper about q_d with damping ratio ~zeta, gravity compensated by the model.
//
// Real-time contract: Compute() neither allocates, blocks nor throws.
#include "ajar/controller/config_error.h"
#include "ajar/controller/types.h"

namespace ajar::controller {

struct JointImpedanceParams {
  VectorJ stiffness_Nm_per_rad;  ///< diag(K_q) (n x 1, > 0)
  double damping_ratio = 0;      ///< zeta (> 0)
  VectorJ torque_limit_Nm;       ///< tau_max (n x 1, > 0)
  /// Nothing when usable for an arm of `num_joints` (1 to kMaxJoints) joints, else the first
  /// problem.
  ConfigCheck Validate(int num_joints) const;
};

struct JointImpedanceCommand {
  VectorJ tau_Nm;          ///< joint torques to apply (n x 1), saturated
  VectorJ damping_Nms;     ///< diag(D_q) used this cycle (n x 1)
  int saturated_joints = 0;  ///< how many joints hit tau_max this cycle
};

/// M: the model's joint-space mass matrix at q (n x n, SPD); g: gravity-holding torques g(q).
void JointImpedance(const VectorJ& q, const VectorJ& qdot, const VectorJ& q_d, const VectorJ& g,
                    const MatrixJ& M, const JointImpedanceParams& params,
                    JointImpedanceCommand* command);

}  // namespace ajar::controller
