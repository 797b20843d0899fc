#pragma once
// The approach of an episode that starts from home (geometry/approach_planner.h on the robot's own
// models): its settings, its request for one of the world's mechanisms, and the robot's home. Shared
// by the episode, the tests and the benchmarks so that all of them plan the same approach.
#include <cmath>
#include <cstdint>

#include "ajar/geometry/approach_planner.h"
#include "ajar/geometry/collision_world.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/sim/config.h"

namespace ajar::sim {

/// The planning space stays this far inside every joint limit: the start grasp's IK margin
/// (StartGraspIkOptions), so that a pre-grasp lies inside it; robot.home_deg must keep it too.
inline constexpr double kApproachLimitMargin_rad = 5.0 * M_PI / 180.0;

/// The approach planner's settings: the parameter file's `approach:` section (standoff,
/// clearances, motion-check resolution, planning time, speed and acceleration) and ajar's own
/// choices for the rest: kApproachLimitMargin_rad; 4 random IK seeds after the start grasp's seed
/// and home; grasp-line IK steps of 1 cm with the hand within 5 mm of the line (the straight joint
/// segment from pre-grasp to grasp stays that close on the kitchen's handles, so the line is one
/// motion); at most 10 simplification rounds; the start grasp's IK settings; and the planner's
/// 32-bit seed from the episode's 64-bit `seed`: its low half xor its high half, so every bit
/// counts (seeds that differ in one half only plan apart) and a seed below 2^32 is kept as it is.
geometry::ApproachOptions StartApproachOptions(const ApproachParams& params, std::uint64_t seed);

/// The world's parameter file's `approach:` section. Throws ConfigError naming the parameter file
/// if it has none (an episode from home needs it).
const ApproachParams& WorldApproachParams(const WorldSpec& world);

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
