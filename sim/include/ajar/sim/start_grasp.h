#pragma once
// The grasp an episode starts from, shared by the episode (sim/src/episode.cpp) and by whatever must
// know beforehand whether the robot can hold a handle (the reach check of random_mechanism.h). It
// uses the robot's own model only: what the robot would plan, not simulator truth.
#include <optional>

#include "ajar/geometry/inverse_kinematics.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/platform.h"
#include "ajar/sim/config.h"

namespace ajar::sim {

/// The platform of a mobile robot (robot.mobile_base set), from its URDF. Throws
/// geometry::ModelError for a URDF it cannot use.
geometry::PlatformModel LoadRobotPlatform(const WorldSpec& world);

/// The wrist sensor's frame and the payload beyond it, for a robot with robot.ft_sensor_link;
/// throws ConfigError if that link is not rigidly part of the chain's last link.
geometry::Payload LoadWristSensor(const WorldSpec& world, const geometry::KinematicChain& chain);

/// The robot's own model of itself, from the world's robot entry. Throws geometry::ModelError for
/// a URDF it cannot use, ConfigError when robot.seed_posture does not have one angle per joint.
geometry::KinematicChain LoadRobotChain(const WorldSpec& world);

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

}  // namespace ajar::sim
