#pragma once
// The paper's controller on a joint-impedance arm (Sec. 3.2), one control cycle:
//   encoders q, qdot -> model: X_WE(q), J(q), g(q), M(q)
//   -> estimator (Sec. 2.1) on v_WE = J_p qdot; before any motion, the start-up direction search
//      (direction_search.h, joint law only) may sweep the guess
//   -> set-point law: eqs. (6)-(7) (`joint`; with joint.measured_torque on the joint torque
//      sensors' tau_J - g(q), with joint.forearm_clearance turning the forearm towards d_hat)
//      or the baseline (`follow`); q_d += u dt
//   -> q_d to the robot's joint impedance layer, tau = K_q (q_d - q) - D_q qdot + g(q), which runs
//      inside the robot (sim/joint_layers.h), as the LWR's does: the controller sets its set-point
// It uses only the robot's own model (geometry/) and the laws (controller/): no simulator.
#include <memory>

#include "ajar/controller/constraint_estimator.h"
#include "ajar/controller/direction_search.h"
#include "ajar/controller/follow_setpoint.h"
#include "ajar/controller/joint_setpoint.h"
#include "ajar/controller/null_space_posture.h"
#include "ajar/controller/stall_monitor.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/controller_params.h"
#include "ajar/robot/robot_controller.h"

namespace ajar::robot {

class SetpointRobotController final : public RobotController {
 public:
  /// `chain` must outlive the controller. X_WB: where the robot believes its base is; gravity_W
  /// (m/s^2, in W) for the model's gravity torques. The laws' parameters are made from `params`
  /// by law_params.h; throws ConfigError on parameters their constructors reject.
  SetpointRobotController(ControllerKind kind, const ControllerParams& params,
                          const geometry::KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                          const Eigen::Vector3d& gravity_W, double control_period_s);

  /// Throws ConfigError when joint.measured_torque is asked for and `state` has no joint torques.

  void Start(const RobotState& state, const TaskHint& hint) override;
  void Update(const RobotState& state, RobotCommand* command) noexcept override;
  const ControllerTelemetry& telemetry() const override { return telemetry_; }

 private:
  ControllerKind kind_;
  const geometry::KinematicChain& chain_;
  Eigen::Isometry3d X_WB_;
  Eigen::Vector3d gravity_W_;
  double dt_;
  double limit_margin_rad_;  // setpoint_limit_margin_rad
  controller::JointLimits limits_;
  controller::ConstraintEstimator estimator_;
  controller::DirectionSearch search_;
  controller::StallMonitor give_up_;
  // K_q as the robot's impedance layer applies it (bounded at the control period), computed once
  // for both laws.
  controller::VectorJ stiffness_Nm_per_rad_;
  controller::JointSetpointController joint_law_;
  controller::FollowSetpointController follow_law_;
  // Workspaces, allocated once.
  geometry::KinematicsData data_;    // at q
  geometry::KinematicsData data_d_;  // at q_d (the baseline's virtual arm)
  controller::Jacobian6 J_, J_d_;
  VectorJ q_d_;
  VectorJ tau_ext_;  // measured joint torques less the model's gravity torques (measured_torque)
  // The forearm points of the joint law's clearance objective (joint.forearm_clearance): the
  // origins of the joints before the last (kForearmPoints of them, the wrist first).
  static constexpr int kForearmPoints = 3;
  int num_forearm_points_ = 0;
  controller::ForearmPoint forearm_[kForearmPoints];
  controller::Jacobian6 J_point_;
  VectorJ w_clear_;
  Eigen::Vector3d p_WE_start_ = Eigen::Vector3d::Zero();  // hand position at Start(), model
  controller::SetpointCommand command_;
  ControllerTelemetry telemetry_;
};

}  // namespace ajar::robot
