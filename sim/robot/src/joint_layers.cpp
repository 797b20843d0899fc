#include "ajar/robot/joint_layers.h"

#include <algorithm>
#include <cmath>

#include "ajar/robot/law_params.h"

namespace ajar::robot {

JointImpedanceLayer::JointImpedanceLayer(const geometry::KinematicChain& chain,
                                         const ControllerParams& params,
                                         const Eigen::Vector3d& gravity_W, double time_step_s)
    : chain_(chain),
      gravity_W_(gravity_W),
      stiffness_(ImpedanceStiffnessOf(params.impedance, chain, time_step_s)),
      impedance_(ImpedanceLaw(params, chain, stiffness_)),
      data_(chain) {
  const int n = chain.num_joints();
  ThrowIfInvalid("JointImpedanceLayer", impedance_.Validate(n));
  g_.resize(n);
  M_.resize(n, n);
}

const controller::VectorJ& JointImpedanceLayer::Update(const controller::VectorJ& q,
                                                       const controller::VectorJ& qdot,
                                                       const controller::VectorJ& q_d,
                                                       const Eigen::Isometry3d& X_WB) noexcept {
  geometry::ForwardKinematics(chain_, X_WB, q, &data_);
  geometry::GravityTorques(chain_, data_, gravity_W_, &g_);
  geometry::MassMatrix(chain_, data_, &M_);
  controller::JointImpedance(q, qdot, q_d, g_, M_, impedance_, &command_);
  return command_.tau_Nm;
}

JointServo::JointServo(const geometry::KinematicChain& chain, const JointServoSpec& spec,
                       const Eigen::Vector3d& gravity_W, double time_step_s)
    : chain_(chain),
      spec_(spec),
      gravity_W_(gravity_W),
      dt_(time_step_s),
      omega_rad_per_s_(2 * M_PI * spec.bandwidth_hz),
      limits_(chain.limits()),
      effort_limit_(chain.effort_limits()),
      data_(chain) {
  ThrowIfInvalid("JointServo", spec.Validate());
  const int n = chain.num_joints();
  q_ref_ = controller::VectorJ::Zero(n);
  g_.resize(n);
  acceleration_.resize(n);
  qdot_ref_ = controller::VectorJ::Zero(n);
  tau_.resize(n);
  M_.resize(n, n);
}

void JointServo::Reset(const controller::VectorJ& q) { q_ref_ = q; }

const controller::VectorJ& JointServo::Update(const controller::VectorJ& q,
                                              const controller::VectorJ& qdot,
                                              const controller::VectorJ& qdot_cmd,
                                              const Eigen::Isometry3d& X_WB) noexcept {
  const double bound = spec_.max_tracking_error_rad;
  for (int i = 0; i < q.size(); ++i) {
    const double next =
        std::clamp(q_ref_[i] + qdot_cmd[i] * dt_, limits_.lower[i], limits_.upper[i]);
    q_ref_[i] = std::clamp(next, q[i] - bound, q[i] + bound);
    // At a joint limit the reference stops, and so does the damper's reference: the servo brakes
    // onto the limit instead of driving the joint into its hard stop.
    const bool at_limit = (next >= limits_.upper[i] && qdot_cmd[i] > 0) ||
                          (next <= limits_.lower[i] && qdot_cmd[i] < 0);
    qdot_ref_[i] = at_limit ? 0.0 : qdot_cmd[i];
  }
  geometry::ForwardKinematics(chain_, X_WB, q, &data_);
  geometry::GravityTorques(chain_, data_, gravity_W_, &g_);
  geometry::MassMatrix(chain_, data_, &M_);
  const double w = omega_rad_per_s_;
  acceleration_ = w * w * (q_ref_ - q) + 2 * spec_.damping_ratio * w * (qdot_ref_ - qdot);
  tau_.noalias() = M_ * acceleration_;
  tau_ += g_;
  for (int i = 0; i < tau_.size(); ++i)
    tau_[i] = std::clamp(tau_[i], -effort_limit_[i], effort_limit_[i]);
  return tau_;
}

}  // namespace ajar::robot
