#pragma once
// The paper's baseline (Sec. 3.2), "following the constrained trajectory", after Jain & Kemp's
// equilibrium point control: the Cartesian set-point p_d = FK(q_d) moves along the estimate by
// eqs. (4)-(5), and the joint set-point follows it by instantaneous inverse kinematics (1).
// On a joint-impedance arm the resulting hand force K_q (q_d - q) mapped through J is not parallel
// to the Cartesian offset p_d - p; the paper reports that this fails on a heavy vertical drawer.
// The same force limit and null-space posture as the joint law apply, so the two compare fairly.
//
// Real-time contract: Compute() neither allocates, blocks nor throws.
#include "ajar/controller/cartesian_setpoint.h"
#include "ajar/controller/force_limit.h"
#include "ajar/controller/joint_setpoint.h"
#include "ajar/controller/null_space_posture.h"

namespace ajar::controller {

struct FollowSetpointParams {
  CartesianSetpointParams cartesian;
  ForceLimitParams force_limit;
  NullSpacePostureParams null_space;
  /// Nothing when usable, else the first problem, its field prefixed with the part's name.
  ConfigCheck Validate() const;
};

class FollowSetpointController {
 public:
  /// stiffness: diag(K_q) (n x 1, N m/rad, > 0). Throws ConfigError on params Validate()
  /// rejects, or a stiffness or limits that do not describe an arm of 1 to kMaxJoints joints.
  /// The force estimate f_hat uses cartesian.pinv_damping as its lambda.
  FollowSetpointController(const FollowSetpointParams& params, const VectorJ& stiffness,
                           const JointLimits& limits);

  /// J_WE: Jacobian at the measured q; J_WE_d, p_WE_d: Jacobian and hand position at q_d;
  /// p_WE: measured hand position. d_hat_W: unit estimate.
  void Compute(const VectorJ& q, const VectorJ& q_d, const Jacobian6& J_WE,
               const Jacobian6& J_WE_d, const Eigen::Vector3d& p_WE,
               const Eigen::Vector3d& p_WE_d, const Eigen::Vector3d& d_hat_W,
               SetpointCommand* command) const;

 private:
  FollowSetpointParams params_;
  VectorJ stiffness_;
  JointLimits limits_;
};

}  // namespace ajar::controller
