#pragma once
// The robot's body in the simulator below its controller: its low-level joint layer
// (robot/joint_layers.h: a torque-controlled arm's joint impedance, a velocity-controlled arm's
// servo), its motors (saturated at params.faults.torque_limit_scale of the model's effort limits)
// and its platform's drives, stepped with the physics. The approach's motions and the control loop
// step the robot through the same Step(). Internal to ajar::sim.
//
// Real-time contract: Step() allocates nothing.
#include <Eigen/Geometry>
#include <memory>

#include "ajar/config/world_spec.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/platform.h"
#include "ajar/physics/bullet_world.h"
#include "ajar/robot/joint_layers.h"
#include "ajar/robot/robot_controller.h"

namespace ajar::sim {

class SimulatedRobot {
 public:
  /// The robot of `world` as `spec` describes it (spec.actuation, spec.servo, spec.X_WB), in
  /// `sim`, which holds its arm already; its models `chain` and `platform` (nullptr: a stationary
  /// arm). All must outlive it.
  SimulatedRobot(physics::BulletWorld* sim, const config::WorldSpec& world,
                 const robot::RobotSpec& spec, const geometry::KinematicChain& chain,
                 const geometry::PlatformModel* platform);

  /// The arm base B in W now (truth: a mobile robot's moves with its platform).
  Eigen::Isometry3d X_WB() const;

  /// One physics step under `command`, whose mode the robot takes (RobotTakes): its low-level
  /// layer turns it into motor torques on the robot's own encoders (q, qdot: n x 1, the true
  /// state) with the arm base at X_WB, the motors deliver what they can, a velocity command's
  /// base_velocity_W goes to the platform's drives (a torque or set-point command leaves them at
  /// their last target), and the world steps.
  void Step(const robot::RobotCommand& command, const controller::VectorJ& q,
            const controller::VectorJ& qdot, const Eigen::Isometry3d& X_WB);

  /// The torques the motors applied over the last step (n x 1, N m): what a torque-controlled
  /// arm's joint torque sensors read (RobotState::tau_J_Nm). Before the first step, those with
  /// which its layer holds the arm where `sim` has it at construction (zero for a
  /// velocity-controlled arm).
  const controller::VectorJ& applied_torques_Nm() const { return applied_tau_Nm_; }
  /// A velocity-controlled arm's servo; nullptr for a torque-controlled arm.
  robot::JointServo* servo() { return servo_.get(); }
  /// A torque-controlled arm's joint impedance; nullptr for a velocity-controlled arm.
  const robot::JointImpedanceLayer* impedance() const { return impedance_.get(); }
  bool has_platform() const { return platform_ != nullptr; }
  /// Physics steps so far.
  long steps() const { return steps_; }

 private:
  physics::BulletWorld* sim_;
  const geometry::PlatformModel* platform_;
  Eigen::Isometry3d X_WB_fixed_;  // a stationary arm's base
  std::unique_ptr<robot::JointServo> servo_;               // a velocity-controlled arm's
  std::unique_ptr<robot::JointImpedanceLayer> impedance_;  // a torque-controlled arm's
  controller::VectorJ motor_limit_Nm_;                     // (n x 1)
  controller::VectorJ applied_tau_Nm_;                     // (n x 1)
  long steps_ = 0;
};

}  // namespace ajar::sim
