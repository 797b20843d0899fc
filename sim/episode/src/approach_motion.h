#pragma once
// The approach of a start from home executed in the simulator (its plans: ajar/sim/approach.h), on
// the robot's own encoders and odometry through the robot's one step (simulated_robot.h): the arm
// under its low-level layer (a torque-controlled arm's joint impedance at the set-point; a
// velocity-controlled arm's stiff servo, its reference moved onto the set-point step by step), the
// platform's drives under the base trajectory's velocity plus a pose feedback. Internal to
// ajar::sim.
#include <string>

#include "ajar/geometry/approach_planner.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/physics/bullet_world.h"
#include "ajar/robot/robot_controller.h"
#include "episode_metrics.h"
#include "simulated_robot.h"

namespace ajar::sim {

/// A mobile robot's base, at the end of its drive, settles this long before the arm plans.
inline constexpr double kBaseSettle_s = 0.5;

/// The approach's motions. A motion stops at the first contact of the robot (recorded in the
/// metrics) and returns false.
class ApproachMotion {
 public:
  /// All must outlive the motion.
  ApproachMotion(physics::BulletWorld* sim, SimulatedRobot* robot, EpisodeMetrics* metrics);

  /// Follows `trajectory` (joint space) and then holds its end for hold_s; the base stands.
  bool Arm(const geometry::JointTrajectory& trajectory, double hold_s);
  /// Drives the base along `trajectory` (planar poses x, y, yaw in W) and holds its end for
  /// hold_s; the arm holds its posture.
  bool Base(const geometry::JointTrajectory& trajectory, double hold_s);

 private:
  template <typename SetPoint>
  bool Run(double duration_s, SetPoint&& set_point);

  physics::BulletWorld* sim_;
  SimulatedRobot* robot_;
  EpisodeMetrics* metrics_;
  robot::RobotCommand command_;  // the low-level layer's set-point: q_d or the servo's velocity
  controller::VectorJ q_d_, qd_d_;
};

/// Executes a planned arm approach with the arm's base at X_WB: the transit, the hand opened
/// around the handle of mechanism `mechanism_index`, the grasp line, the grasp closed when the
/// hand is within 5 mm of the handle, a settle. "" when the hand holds the handle, else the
/// episode's reason ("approach-collision", "approach-missed").
std::string ExecuteApproach(physics::BulletWorld* sim, const geometry::KinematicChain& chain,
                            const geometry::ApproachPlan& plan, ApproachMotion* motion,
                            const Eigen::Isometry3d& X_WB, int mechanism_index);

}  // namespace ajar::sim
