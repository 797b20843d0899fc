#pragma once
// The approach of an episode that starts from home (geometry/approach_planner.h on the robot's own
// models): its settings, its request for one of the world's mechanisms, and the robot's home. Shared
// by the episode, the tests and the benchmarks so that all of them plan the same approach.
#include <cmath>
#include <cstdint>
#include <string>

#include "ajar/config/world_spec.h"
#include "ajar/geometry/approach_planner.h"
#include "ajar/geometry/base_placement.h"
#include "ajar/geometry/base_zone.h"
#include "ajar/geometry/collision_world.h"
#include "ajar/geometry/kinematic_chain.h"

namespace ajar::sim {

/// The planning space stays this far inside every joint limit: the start grasp's IK margin
/// (StartGraspIkOptions), so that a pre-grasp lies inside it; robot.home_deg must keep it too.
inline constexpr double kApproachLimitMargin_rad = 5.0 * M_PI / 180.0;

/// The approach planner's settings: the parameter file's `approach:` section (standoff,
/// clearances, motion-check resolution, planning time, speed and acceleration) and ajar's own
/// choices for the rest: kApproachLimitMargin_rad; 4 random IK seeds after the start grasp's seed
/// and home; grasp-line IK steps of 1 cm with the hand within 5 mm of the line (the straight joint
/// segment from pre-grasp to grasp stays that close on the kitchen's handles, so the line is one
/// motion); at most 10 simplification rounds; the start grasp's IK settings; and
/// PlannerSeed(seed).
geometry::ApproachOptions StartApproachOptions(const config::ApproachParams& params,
                                               std::uint64_t seed);

/// The planners' 32-bit seed from the episode's 64-bit `seed`: its low half xor its high half, so
/// every bit counts (seeds that differ in one half only plan apart) and a seed below 2^32 is kept
/// as it is.
std::uint32_t PlannerSeed(std::uint64_t seed);

/// The world's parameter file's `approach:` section. Throws ConfigError naming the parameter file
/// if it has none (an episode from home needs it).
const config::ApproachParams& WorldApproachParams(const config::WorldSpec& world);

/// StartApproachOptions of the world's `approach:` section, with its robot's self-collision
/// filter (robot.self_collision, which `world` keeps alive). Throws as WorldApproachParams.
geometry::ApproachOptions WorldApproachOptions(const config::WorldSpec& world,
                                               std::uint64_t seed);

/// The arm's home (n x 1) from robot.home_rad. Throws ConfigError naming the world file if the
/// world has none.
controller::VectorJ RobotHome(const config::WorldSpec& world);

/// The request to approach `mechanism`'s handle (closed) from q_start (n x 1): the start grasp
/// (StartGraspTarget), IK seeds StartGraspSeed then q_start, and the mechanism's object
/// "mechanism/<name>" of `model` (BuildCollisionWorld) as the target. Throws ConfigError if the
/// handle stands straight above or below the arm's base (no approach direction) or the model
/// does not hold the mechanism.
geometry::ApproachRequest StartApproachRequest(const config::WorldSpec& world,
                                               const geometry::KinematicChain& chain,
                                               const geometry::CollisionWorld& model,
                                               const config::MechanismSpec& mechanism,
                                               const controller::VectorJ& q_start);

/// The same with the arm's base where `robot` says (robot.X_WB; a mobile robot's placed base).
geometry::ApproachRequest StartApproachRequest(const config::WorldSpec& world,
                                               const robot::RobotSpec& robot,
                                               const geometry::KinematicChain& chain,
                                               const geometry::CollisionWorld& model,
                                               const config::MechanismSpec& mechanism,
                                               const controller::VectorJ& q_start);

// The mobile manipulator's approach: the base is placed first (geometry/base_placement.h), drives
// there, and the arm's approach is planned from where it stopped. The arm plans against the
// robot's model of the world plus the critical zone around its platform (the parameter file's
// mobile.zone, geometry/base_zone.h) at the base's pose, checked from the zone's first_link on:
// the hand-over must not start with the arm in the zone the set-point controller keeps it out of.

/// ajar's placement search for ur5_mobile-like robots: the arm's base 0.5, 0.6, 0.7 or 0.8 m from
/// the handle (a UR5 reaches 0.85 m), the handle straight ahead or 20 or 40 deg to either side,
/// approached from 24 directions (every 15 deg); the platform and the arm at home 5 cm clear of
/// the world; 0.1 of limit margin is worth 1 m of travel; at most 60 arm checks.
geometry::BasePlacementOptions StartBasePlacementOptions();

/// The base's path: 5 cm clear of the world, checked every 1 cm, planned in a box 1 m beyond
/// start and goal, within the approach's planning_time_s, the approach's simplification rounds,
/// seeded by PlannerSeed(seed).
geometry::BasePathOptions StartBasePathOptions(const config::ApproachParams& params,
                                               std::uint64_t seed);

/// Where the base goes and how: the placement, the path there timed rest to rest, and the time
/// planning took.
struct BasePlan {
  geometry::ApproachStatus status = geometry::ApproachStatus::kNoPath;  ///< kSolved, kNoIk, kNoPath
  std::string detail;  ///< why not, when not solved
  geometry::BaseCandidate placement;  ///< kSolved only
  /// Planar pose (x, y, yaw; m, rad) in W over time, from the start (kSolved only). Per axis
  /// under speed_fraction of the base's limits, x and y each 1/sqrt(2) of the speed and
  /// acceleration bounds so that their sum stays within them on any heading.
  geometry::JointTrajectory trajectory;
  double clearance_m = 0;  ///< the path's smallest distance to the world (kSolved only)
  double plan_time_ms = 0;
};

/// The robot's critical zone at planar pose pose_W added to a copy of `model` as the object
/// "robot/critical_zone"; *zone_object is set to its index.
geometry::CollisionWorld WorldWithZone(const geometry::CollisionWorld& model,
                                       const geometry::BaseZone& zone,
                                       const Eigen::Vector3d& pose_W, int* zone_object);

/// The request of StartApproachRequest for a mobile robot whose platform stands at pose_W in
/// `model_with_zone` (WorldWithZone's), the zone carried from zone_params.first_link on.
geometry::ApproachRequest MobileApproachRequest(const config::WorldSpec& world,
                                                const geometry::KinematicChain& chain,
                                                const geometry::CollisionWorld& model_with_zone,
                                                int zone_object,
                                                const config::MechanismSpec& mechanism,
                                                const Eigen::Vector3d& pose_W,
                                                const controller::VectorJ& q_start);

/// Places the base of the world's mobile robot (its platform at robot.base_pose, its arm at
/// q_home) for `mechanism` and plans its path there. Throws ConfigError if the robot has no
/// mobile base or the parameter file no mobile section (the zone).
BasePlan PlanBase(const config::WorldSpec& world, const geometry::KinematicChain& chain,
                  const geometry::PlatformModel& platform, const geometry::CollisionWorld& model,
                  const config::MechanismSpec& mechanism, const controller::VectorJ& q_home,
                  std::uint64_t seed);

/// The arm's approach of a mobile robot whose platform stands at pose_W with the arm at q_start.
geometry::ApproachPlan PlanMobileArm(const config::WorldSpec& world,
                                     const geometry::KinematicChain& chain,
                                     const geometry::PlatformModel& platform,
                                     const geometry::CollisionWorld& model,
                                     const config::MechanismSpec& mechanism,
                                     const Eigen::Vector3d& pose_W,
                                     const controller::VectorJ& q_start, std::uint64_t seed);

/// The planar pose (x, y, yaw) of a platform frame on the floor.
Eigen::Vector3d PlanarPose(const Eigen::Isometry3d& X_WP);

}  // namespace ajar::sim
