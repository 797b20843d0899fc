#pragma once
// A user's own controller, built only against the installed ajar package: a Cartesian pull
// along the task's initial guess, through the robot's joint set-point interface.
//
// Each cycle the hand's set-point p_d moves along the guessed direction u (TaskHint) at
// speed_m_per_s, but never more than max_lead_m ahead of the measured hand position along u (so
// the impedance layer's pull stays bounded when the mechanism does not follow); the joint
// set-point q_d follows p_d by damped least squares on the position Jacobian at q_d,
//   q_d += J_p^T (J_p J_p^T + lambda^2 I)^-1 (p_d - p_E(q_d)),
// within the joint limits. It never learns where the mechanism goes: a straight pull opens a
// drawer, whose handle moves along u, and stalls on a door, whose handle leaves the line.
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/controller_context.h"
#include "ajar/robot/robot_controller.h"

namespace pull_example {

struct PullParams {
  double speed_m_per_s = 0.08;  ///< how fast p_d moves along the guess
  double max_lead_m = 0.03;     ///< p_d at most this far ahead of the hand along the guess, m
  double damping_m = 0.05;      ///< lambda of the damped least squares, m
};

class PullController final : public ajar::robot::RobotController {
 public:
  /// Throws std::invalid_argument for a robot that does not take joint set-points.
  explicit PullController(const ajar::robot::ControllerContext& context, PullParams params = {});

  void Start(const ajar::robot::RobotState& state, const ajar::robot::TaskHint& hint) override;
  void Update(const ajar::robot::RobotState& state, ajar::robot::RobotCommand* command) noexcept override;
  const ajar::robot::ControllerTelemetry& telemetry() const override { return telemetry_; }

 private:
  PullParams params_;
  const ajar::geometry::KinematicChain& chain_;
  Eigen::Isometry3d X_WB_;
  double dt_s_;
  ajar::controller::JointLimits limits_;
  // Workspaces, allocated once.
  ajar::geometry::KinematicsData data_;
  ajar::controller::Jacobian6 J_;
  Eigen::Vector3d u_W_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d p_d_W_ = Eigen::Vector3d::Zero();
  ajar::controller::VectorJ q_d_;
  ajar::robot::ControllerTelemetry telemetry_;
};

}  // namespace pull_example
