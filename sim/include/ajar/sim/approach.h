#pragma once
// The approach of an episode that starts from home (geometry/approach_planner.h on the robot's own
// models): its settings, its request for one of the world's mechanisms, and the robot's home. Shared
// by the episode, the tests and the benchmarks so that all of them plan the same approach.
#include <cstdint>

#include "ajar/geometry/approach_planner.h"
#include "ajar/geometry/collision_world.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/sim/config.h"

namespace ajar::sim {

/// The approach planner's settings: pre-grasp 10 cm back from the handle; the transit 2 cm clear
/// of the world, links 1 cm clear of each other, the grasp line 1 cm clear of all but the target
/// mechanism; 5 deg inside every joint limit; motion checks every 0.002 rad (the probe);
/// 1 s of planning time; 8 random IK seeds after the start grasp's seed and home; grasp-line IK
/// steps of 1 cm with the hand within 2 mm of the line; at most 10 simplification rounds; half the
/// URDF joint speed limits and 2 rad/s^2 (gentle: the joint impedance tracks a set-point that
/// moves slowly); the start grasp's IK settings (StartGraspIkOptions); and `seed`.
geometry::ApproachOptions StartApproachOptions(std::uint32_t seed);

/// The arm's home (n x 1) from robot.home_rad. Throws ConfigError naming the world file if the
/// world has none.
controller::VectorJ RobotHome(const WorldSpec& world);

/// The request to approach `mechanism`'s handle (closed) from q_start (n x 1): the start grasp
/// (StartGraspTarget), IK seeds StartGraspSeed then q_start, and the mechanism's object
/// "mechanism/<name>" of `model` (BuildCollisionWorld) as the target. Throws ConfigError if the
/// handle stands straight above or below the arm's base (no approach direction) or the model
/// does not hold the mechanism.
geometry::ApproachRequest StartApproachRequest(const WorldSpec& world,
                                               const geometry::KinematicChain& chain,
                                               const geometry::CollisionWorld& model,
                                               const MechanismSpec& mechanism,
                                               const controller::VectorJ& q_start);

}  // namespace ajar::sim
