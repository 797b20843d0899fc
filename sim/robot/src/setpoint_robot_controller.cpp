#include "ajar/robot/setpoint_robot_controller.h"

#include "ajar/robot/law_params.h"

namespace ajar::robot {

SetpointRobotController::SetpointRobotController(ControllerKind kind,
                                                 const ControllerParams& params,
                                                 const geometry::KinematicChain& chain,
                                                 const Eigen::Isometry3d& X_WB,
                                                 const Eigen::Vector3d& gravity_W,
                                                 double control_period_s)
    : kind_(kind),
      chain_(chain),
      X_WB_(X_WB),
      gravity_W_(gravity_W),
      dt_(control_period_s),
      limit_margin_rad_(params.setpoint_limit_margin_rad),
      limits_(chain.limits()),
      estimator_(params.estimator),
      search_(StartupSearchLaw(params, kind)),
      give_up_(GiveUpLaw(params)),
      // The stiffness the robot's impedance layer applies (bounded at the layer's rate, the
      // control period here), so the laws' force belief K_q (q_d - q) is the layer's.
      stiffness_Nm_per_rad_(
          ImpedanceStiffnessOf(params.impedance, chain, control_period_s).applied_Nm_per_rad),
      joint_law_(JointLaw(params), stiffness_Nm_per_rad_, limits_),
      follow_law_(FollowLaw(params), stiffness_Nm_per_rad_, limits_),
      data_(chain),
      data_d_(chain) {
  const int n = chain.num_joints();
  J_.resize(6, n);
  J_d_.resize(6, n);
  J_point_.resize(6, n);
  q_d_.resize(n);
  tau_ext_ = VectorJ::Zero(n);
  w_clear_ = VectorJ::Zero(n);
  // The forearm: the joints n-2, n-3, n-4 (the LWR's wrist, mid-forearm and elbow), never the
  // shoulder's first joint, which the held hand cannot move.
  if (kind == ControllerKind::kJoint && params.joint.clearance_gain_per_s > 0) {
    for (int k = n - 2; k >= 1 && num_forearm_points_ < kForearmPoints; --k) {
      forearm_[num_forearm_points_].J_EP.resize(3, n);
      ++num_forearm_points_;
    }
  }
}

void SetpointRobotController::Start(const RobotState& state, const TaskHint& hint) {
  if (kind_ == ControllerKind::kJoint && joint_law_.params().measured_torque &&
      !state.has_joint_torque)
    throw ConfigError("joint.measured_torque: the robot has no joint torque sensors");
  estimator_.Reset(hint.initial_direction_W);
  search_.Reset(hint.initial_direction_W);
  q_d_ = state.q;  // no deflection: no force at the start
  command_.exploration_scale = 1;  // nothing has stalled yet
  geometry::ForwardKinematics(chain_, X_WB_, state.q, &data_);
  p_WE_start_ = data_.X_WE.translation();
  give_up_.Reset(p_WE_start_);
  telemetry_ = ControllerTelemetry{};
  telemetry_.q_d = q_d_;
  telemetry_.d_hat_W = hint.initial_direction_W.normalized();
}

void SetpointRobotController::Update(const RobotState& state, RobotCommand* command) noexcept {
  geometry::ForwardKinematics(chain_, X_WB_, state.q, &data_);
  geometry::EndEffectorJacobian(chain_, data_, &J_);
  const Eigen::Vector3d v_WE = J_.topRows<3>() * state.qdot;
  const controller::ConstraintEstimate& estimate = estimator_.Update(v_WE);
  // command_ still holds the previous cycle's force-limit scale. The hand's net displacement, not
  // its path length: a hand that jitters against a stop has gone nowhere.
  const double hand_displacement_m = (data_.X_WE.translation() - p_WE_start_).norm();
  const Eigen::Vector3d& explore_W =
      search_.Update(estimate, command_.exploration_scale, hand_displacement_m, dt_);

  if (kind_ == ControllerKind::kJoint) {
    if (joint_law_.params().measured_torque) {
      geometry::GravityTorques(chain_, data_, gravity_W_, &tau_ext_);
      tau_ext_ = state.tau_J_Nm - tau_ext_;
    }
    if (num_forearm_points_ > 0) {
      // Forearm point k sits on link k, the parent of joint k (n - 2 - i for the i-th point).
      const int n = chain_.num_joints();
      for (int i = 0; i < num_forearm_points_; ++i) {
        const int k = n - 2 - i;
        geometry::PointJacobian(chain_, data_, k, data_.p_WJ[k], &J_point_);
        forearm_[i].p_EP_W = data_.p_WJ[k] - data_.X_WE.translation();
        forearm_[i].J_EP = J_point_.topRows<3>() - J_.topRows<3>();
      }
      w_clear_ = controller::ForearmClearanceGradient(
          forearm_, num_forearm_points_, explore_W,
          joint_law_.params().null_space.clearance_free_angle_rad, n);
    }
    joint_law_.Compute(state.q, q_d_, J_, explore_W, tau_ext_, &command_, w_clear_, v_WE.norm());
  } else {
    geometry::ForwardKinematics(chain_, X_WB_, q_d_, &data_d_);
    geometry::EndEffectorJacobian(chain_, data_d_, &J_d_);
    follow_law_.Compute(state.q, q_d_, J_, J_d_, data_.X_WE.translation(),
                        data_d_.X_WE.translation(), explore_W, &command_);
  }
  controller::IntegrateSetpoint(command_.u, dt_, limits_, limit_margin_rad_, &q_d_);
  command->mode = CommandMode::kJointSetpoint;
  command->q_d_rad = q_d_;
  // Pinned: some joint's set-point on its bound (IntegrateSetpoint keeps it there).
  const double margin = limit_margin_rad_ + 1e-9;
  const bool pinned = ((q_d_ - limits_.lower).minCoeff() <= margin) ||
                      ((limits_.upper - q_d_).minCoeff() <= margin);
  telemetry_.verdict =
      give_up_.Update(command_.exploration_scale, data_.X_WE.translation(), pinned, dt_);

  telemetry_.q_d = q_d_;
  telemetry_.d_hat_W = estimate.d_hat_W;
  telemetry_.estimate_valid = estimate.valid();
  telemetry_.explore_W = explore_W;
  telemetry_.searching = search_.phase() == controller::SearchPhase::kSearching;
  telemetry_.f_hat_WE = command_.f_hat_WE;
  telemetry_.exploration_scale = command_.exploration_scale;
}

}  // namespace ajar::robot
