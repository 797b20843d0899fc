#pragma once
// The robot's own low-level joint layers, which run inside the simulated robot between the
// controller's command and the motors, on the robot's encoders, at every step (as in a real arm's
// controller cabinet): a controller's loop delay does not reach them.
//
// JointImpedanceLayer: a torque-controlled arm's joint impedance (the LWR's), taking joint
// set-points q_d (CommandMode::kJointSetpoint):
//   tau = K_q (q_d - q) - D_q qdot + g(q), saturated at the effort limits
// (controller/joint_impedance.h; K_q and zeta from the parameter file's `impedance:`). The law is
// explicit in time, so each joint's K_q is bounded by its stability limit at the step
// (law_params.h's ImpedanceStiffness: a light link, a bare flange, would otherwise diverge).
//
// JointServo: the joint servo of a velocity-controlled arm: the robot's own stiff low-level control under
// whatever commands its joint velocities (an industrial arm's "speedj"). Not the user's controller:
// the simulated robot runs it between the command and the motors, as the real one does in its
// cabinet. Law (JointServoSpec in robot_spec.h):
//   q_ref += qdot_cmd dt, kept within max_tracking_error of q and inside the joint limits (where
//   it stops, so does the velocity reference);
//   tau = M(q) (w^2 (q_ref - q) + 2 zeta w (qdot_cmd - qdot)) + g(q), saturated at the effort limits.
// Closed-loop aim: q follows the integrated command like a spring-damper of bandwidth w on every
// joint (the mass matrix makes the wrist as stiff in time as the shoulder; a diagonal gain either
// leaves the wrist soft or, at 1 kHz, unstable); blocked, it pushes with at most what the bounded
// error commands.
//
// Real-time contract: Update() neither allocates nor throws.
#include <Eigen/Geometry>

#include "ajar/controller/joint_impedance.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/controller_params.h"
#include "ajar/robot/law_params.h"
#include "ajar/robot/robot_spec.h"

namespace ajar::robot {

class JointImpedanceLayer {
 public:
  /// `chain` must outlive the layer; stiffness and damping ratio from `params` (`impedance:`,
  /// law_params.h's ImpedanceLaw), the stiffness bounded by the layer's stability limit at its
  /// step `time_step_s` (ImpedanceStiffnessOf). Throws ConfigError on a law JointImpedanceParams
  /// rejects.
  JointImpedanceLayer(const geometry::KinematicChain& chain, const ControllerParams& params,
                      const Eigen::Vector3d& gravity_W, double time_step_s);
  /// Torques (n x 1, N m) for measured q, qdot, the set-point q_d (n x 1) and the arm base's pose.
  const controller::VectorJ& Update(const controller::VectorJ& q, const controller::VectorJ& qdot,
                                    const controller::VectorJ& q_d,
                                    const Eigen::Isometry3d& X_WB) noexcept;
  int saturated_joints() const { return command_.saturated_joints; }
  /// The stiffness it applies, and what it was asked for (ImpedanceStiffness::Describe says
  /// which joints the stability limit bounds).
  const ImpedanceStiffness& stiffness() const { return stiffness_; }

 private:
  const geometry::KinematicChain& chain_;
  Eigen::Vector3d gravity_W_;
  ImpedanceStiffness stiffness_;
  controller::JointImpedanceParams impedance_;
  geometry::KinematicsData data_;
  controller::VectorJ g_;
  controller::MatrixJ M_;
  controller::JointImpedanceCommand command_;
};

class JointServo {
 public:
  /// `chain` must outlive the servo. Throws ConfigError on a spec JointServoSpec::Validate()
  /// rejects.
  JointServo(const geometry::KinematicChain& chain, const JointServoSpec& spec,
             const Eigen::Vector3d& gravity_W, double time_step_s);

  /// Holds the arm where it is.
  void Reset(const controller::VectorJ& q);
  /// Torques (n x 1, N m) for measured q, qdot, the command qdot_cmd (n x 1, rad/s) and the arm
  /// base's pose X_WB now (gravity's direction in the arm's frame).
  const controller::VectorJ& Update(const controller::VectorJ& q, const controller::VectorJ& qdot,
                                    const controller::VectorJ& qdot_cmd,
                                    const Eigen::Isometry3d& X_WB) noexcept;
  const controller::VectorJ& q_ref() const { return q_ref_; }

 private:
  const geometry::KinematicChain& chain_;
  JointServoSpec spec_;
  Eigen::Vector3d gravity_W_;
  double dt_;
  double omega_rad_per_s_;
  controller::JointLimits limits_;
  controller::VectorJ effort_limit_;
  geometry::KinematicsData data_;
  controller::VectorJ q_ref_, qdot_ref_, g_, acceleration_, tau_;
  controller::MatrixJ M_;
};

}  // namespace ajar::robot
