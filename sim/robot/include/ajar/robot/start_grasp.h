#pragma once
// The grasp an episode starts from, shared by the episode (ajar/sim/episode.h), the approach
// planner's settings (ajar/sim/approach.h) and whatever must know beforehand whether the robot can
// hold a handle (the reach check of ajar/scenario/random_mechanism.h). It uses the robot's own
// model only: what the robot would plan, not simulator truth.
#include <cmath>
#include <optional>

#include "ajar/geometry/inverse_kinematics.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/platform.h"
#include "ajar/robot/robot_spec.h"

namespace ajar::robot {

/// The start grasp's IK keeps every joint this far inside its limits (a start outside them fires
/// huge impulses in the simulator); the approach's planning space keeps the same margin, and so
/// must robot.home_deg.
inline constexpr double kStartGraspLimitMargin_rad = 5.0 * M_PI / 180.0;

/// Grasp pose for the start: the end-effector point on the handle point p_WH, the hand's z axis
/// horizontal (in W) and pointing from the robot base towards the handle, so the hand reaches the
/// handle from the robot's side. A handle straight above or below the base leaves the direction free.
geometry::IkTarget StartGraspTarget(const RobotSpec& robot, const Eigen::Vector3d& p_WH);

/// The IK settings of the start grasp: 500 iterations, 10 um and 1 mrad tolerances, DLS damping
/// 0.05, a posture pull of 0.1 towards the seed, and 5 deg of margin inside every joint limit (a
/// start outside the limits fires huge impulses in the simulator).
geometry::IkOptions StartGraspIkOptions();

/// The IK seed for a handle at p_WH (n x 1): robot.seed_posture_rad, the arm facing the base's +x,
/// with the first joint turned by the handle's azimuth in the base frame (clamped to its limits) if
/// that joint is revolute about the base's z axis; otherwise a handle behind the robot is reached
/// by leaning back over the base. Throws std::invalid_argument if the seed posture does not have
/// one value per joint of `chain`.
controller::VectorJ StartGraspSeed(const geometry::KinematicChain& chain, const RobotSpec& robot,
                                   const Eigen::Vector3d& p_WH);

/// Solves StartGraspTarget(robot, p_WH) with StartGraspIkOptions() from `seed` (n x 1); nullopt if
/// the handle cannot be held within the tolerances and limits.
std::optional<geometry::IkResult> SolveStartGrasp(const geometry::KinematicChain& chain,
                                                  const RobotSpec& robot,
                                                  const Eigen::Vector3d& p_WH,
                                                  const controller::VectorJ& seed);

}  // namespace ajar::robot
