#include "simulated_robot.h"

namespace ajar::sim {

using controller::VectorJ;
using robot::CommandMode;

SimulatedRobot::SimulatedRobot(physics::BulletWorld* sim, const config::WorldSpec& world,
                               const robot::RobotSpec& spec, const geometry::KinematicChain& chain,
                               const geometry::PlatformModel* platform)
    : sim_(sim),
      platform_(platform),
      X_WB_fixed_(spec.X_WB),
      motor_limit_Nm_(world.params.faults.torque_limit_scale * chain.effort_limits()),
      applied_tau_Nm_(VectorJ::Zero(chain.num_joints())) {
  if (spec.actuation == robot::Actuation::kVelocity)
    servo_ = std::make_unique<robot::JointServo>(chain, spec.servo, world.gravity_W,
                                                 world.time_step_s);
  else
    impedance_ = std::make_unique<robot::JointImpedanceLayer>(chain, world.params, world.gravity_W,
                                                             world.time_step_s);
  // Before the first step the arm's layer holds it where it was placed (its set-point its own
  // position), so the torque sensors read that holding torque, g(q) at rest: a zero reading
  // would be a phantom push of the arm's weight on the handle.
  if (impedance_) {
    const physics::ArmReading arm = sim_->ReadArm();
    applied_tau_Nm_ = impedance_->Update(arm.q, arm.qdot, arm.q, X_WB())
                          .cwiseMax(-motor_limit_Nm_)
                          .cwiseMin(motor_limit_Nm_);
  }
}

Eigen::Isometry3d SimulatedRobot::X_WB() const {
  return platform_ != nullptr ? sim_->PlatformPose() * platform_->X_PA : X_WB_fixed_;
}

void SimulatedRobot::Step(const robot::RobotCommand& command, const VectorJ& q,
                          const VectorJ& qdot, const Eigen::Isometry3d& X_WB) {
  VectorJ tau_Nm(q.size());
  switch (command.mode) {
    case CommandMode::kJointTorque:
      tau_Nm = command.tau_Nm;
      break;
    case CommandMode::kJointSetpoint:
      tau_Nm = impedance_->Update(q, qdot, command.q_d_rad, X_WB);
      break;
    case CommandMode::kJointVelocity:
      tau_Nm = servo_->Update(q, qdot, command.qdot_rad_per_s, X_WB);
      sim_->SetBaseVelocity(command.base_velocity_W);
      break;
  }
  applied_tau_Nm_ = tau_Nm.cwiseMax(-motor_limit_Nm_).cwiseMin(motor_limit_Nm_);
  sim_->SetArmTorques(applied_tau_Nm_);
  sim_->Step();
  ++steps_;
}

}  // namespace ajar::sim
