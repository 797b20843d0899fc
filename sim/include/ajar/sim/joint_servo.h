#pragma once
// The joint servo of a velocity-controlled arm: the robot's own stiff low-level control under
// whatever commands its joint velocities (an industrial arm's "speedj"). Not the user's controller:
// the simulated robot runs it between the command and the motors, as the real one does in its
// cabinet. Law (JointServoSpec in config.h):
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

#include "ajar/geometry/kinematic_chain.h"
#include "ajar/sim/config.h"

namespace ajar::sim {

class JointServo {
 public:
  /// `chain` must outlive the servo.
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

}  // namespace ajar::sim
