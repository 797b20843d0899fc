#pragma once
// Planning the approach to a handle: a pre-grasp configuration by inverse kinematics, a
// collision-free joint path to it from the arm's start by OMPL (RRTConnect), and the straight-line
// grasp from the pre-grasp to the grasp. All on the robot's own models (its KinematicChain and a
// CollisionWorld, e.g. sim::BuildCollisionWorld's, mechanisms at their closed pose): what the robot
// would plan, not the simulator's truth.
//
// The steps of PlanApproach:
// 1. Pre-grasp IK (PreGraspIk): the hand's point E at p_WG - standoff_m * d (d = the grasp
//    target's direction_W, the approach axis), E's axis_E along d, as at the grasp; solved from
//    the caller's seeds, then num_random_ik_seeds seeds drawn uniformly inside the limits from
//    the request's seed. A solution counts when it keeps the planning clearances and the grasp
//    line from it exists: the grasp's IK solution from the pre-grasp, reached by the straight
//    joint segment (one motion); or, if that segment fails, IK steps of at most line_step_m along
//    the line, each from the previous solution, and the segments between them. Every segment is
//    densely checked with the target object ignored (grasp_clearance_m) and the hand within
//    line_tolerance_m of the Cartesian line at every checked state. Of the solutions that count the one farthest from the joint limits wins: the
//    largest minimum, over the line's configurations and the joints, of the distance to the
//    nearer limit divided by half the joint's range; minima within 1e-3 of each other are a tie,
//    settled by the joints' next-smallest margins in turn (leximin: each joint's margin its
//    minimum over the line), then by the earlier seed. The tie is the rule rather than the
//    exception: the binding joint is often one the grasp itself fixes (the LWR's elbow, set by
//    the shoulder-to-wrist distance), equal in every redundant solution up to the IK's rounding,
//    and that rounding alone picked a wrist-twisted posture whose joint damping wound the hand
//    force up to 188 N (the seed posture's: 26 N) and lost the kitchen's cupboard_left door.
// 2. The transit from q_start to the pre-grasp: the straight joint-space segment if it checks
//    valid; otherwise OMPL's RRTConnect in a RealVectorStateSpace over the joints (the limits
//    minus limit_margin_rad), states checked by ArmCollisionChecker with world_clearance_m and
//    self_clearance_m (nothing ignored: the target mechanism is an obstacle until the grasp
//    line), motions by OMPL's DiscreteMotionValidator at motion_resolution_rad (the validity
//    checking resolution is that step over the space's maximum extent; the probe: 1 % of
//    the extent let 23 of 50 simplified paths collide, 0.002 rad 1 of 50), within
//    planning_time_s. Only an exact solution counts.
// 3. Simplification: OMPL's PathSimplifier, reduceVertices then shortcutPath, repeated until a
//    round changes nothing (at most max_simplify_rounds), with its random generator seeded.
//    No B-spline smoothing: every state it adds would be a stop in the rest-to-rest timing.
// 4. Re-validation: every segment of the simplified path is checked again by
//    ArmCollisionChecker::CheckSegment at motion_resolution_rad (the same states the motion
//    validator counts, in order), which also gives the path's clearance; if the simplified path
//    fails, the unsimplified one is used if it passes, else no path.
// 5. Timing under speed_fraction x the URDF velocity limits and max_acceleration_rad_per_s2 on
//    every joint: JointTrajectory::RestToRest for the transit (it stops at each of its few
//    waypoints, where the path turns), JointTrajectory::Continuous for the grasp line (one
//    motion through its IK steps).
//
// Determinism: the same chain, world, request and options give the same plan bit for bit, also
// while other plans run in other threads, provided RRTConnect solves before its time limit (a plan
// cut short by the clock depends on the machine's speed). OMPL seeds each ompl::RNG from one
// process-wide generator in the order the instances are made, which differs between threads, so
// every generator the plan uses is re-seeded from options.seed: the state sampler's (through the
// state space's sampler allocator), the planner's and the simplifier's (their protected rng_).
// OMPL's console output is switched off (once, process-wide): results are reported here.
//
// Cost: the kitchen approaches plan in milliseconds (bench/micro_benchmarks.cpp,
// BM_PlanKitchenApproach). Planning allocates; it is for set-up, not for a control cycle.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ajar/geometry/arm_collision_checker.h"
#include "ajar/geometry/collision_world.h"
#include "ajar/geometry/inverse_kinematics.h"
#include "ajar/geometry/joint_trajectory.h"
#include "ajar/geometry/kinematic_chain.h"

namespace ajar::geometry {

/// Every setting of an approach plan; none has a default (ApproachOptions::Validate()).
struct ApproachOptions {
  double standoff_m = 0;          ///< pre-grasp: E this far back from the grasp along d, > 0
  double world_clearance_m = 0;   ///< transit: arm vs every world object, > 0
  double self_clearance_m = 0;    ///< transit and grasp line: between checked link pairs, >= 0
  double grasp_clearance_m = 0;   ///< grasp line: arm vs every object but the target, > 0
  double limit_margin_rad = 0;    ///< the planning space stays this far inside the limits, >= 0
  double motion_resolution_rad = 0;  ///< joint-space (2-norm) step between checked states, > 0
  /// RRTConnect's iterations: past them no path (kNoPath), the same on every machine; >= 1.
  std::uint64_t planning_iterations = 0;
  double planning_time_s = 0;     ///< the wall-clock safety net, > 0: past it kPlanTimeout
  int num_random_ik_seeds = 0;    ///< pre-grasp IK seeds drawn after the caller's, >= 0
  double line_step_m = 0;         ///< Cartesian step of the grasp line's IK, > 0
  double line_tolerance_m = 0;    ///< E's largest distance from the grasp line, > 0
  int max_simplify_rounds = 0;    ///< > 0
  double speed_fraction = 0;      ///< of each joint's URDF velocity limit, in (0, 1]
  double max_acceleration_rad_per_s2 = 0;  ///< every joint, > 0
  /// For the pre-grasp and the grasp line; its limit_margin_rad must be >= limit_margin_rad so
  /// that the pre-grasp lies inside the planning space.
  IkOptions ik;
  std::uint32_t seed = 0;  ///< seeds the random IK seeds, OMPL's sampler, planner and simplifier
  /// The robot's self-collision filter (self_collision.h), which must outlive the plan; nullptr:
  /// adjacent pairs only.
  const SelfCollisionFilter* self_filter = nullptr;
  ConfigCheck Validate() const;  ///< nothing when usable, else the first problem
};

/// A world object that moves with the robot, and the first link checked against it.
struct CarriedObject {
  int object_index = -1;
  int first_link = 0;
};

/// What to approach.
struct ApproachRequest {
  VectorJ q_start;  ///< the arm's configuration now (n x 1)
  /// The grasp: E's point on the handle and E's axis_E along direction_W, which must be set: it is
  /// the approach axis d, along which the hand moves in the grasp line.
  IkTarget grasp;
  std::vector<VectorJ> ik_seeds;  ///< pre-grasp IK seeds tried first, in order (each n x 1)
  /// The CollisionWorld object the hand grasps (the target mechanism), ignored on the grasp line
  /// and only there; -1 if none.
  int target_object = -1;
  /// World objects the robot carries (the critical zone around a mobile platform), each checked
  /// only against links first_link and beyond (ArmCollisionChecker::CheckObjectFromLink).
  /// PlanApproach applies them to its checker; a caller of PreGraspIk applies them to its own.
  std::vector<CarriedObject> carried_objects;
};

/// The pre-grasp and the straight grasp line from it.
struct PreGrasp {
  VectorJ q_pregrasp;               ///< (n x 1)
  /// q_pregrasp, then the grasp (or each IK step along the line, the last at the grasp).
  std::vector<VectorJ> grasp_line;
  /// The minimum normalised joint-limit margin over the line's configurations, in [0, 1] (the
  /// first key of the choice: step 1 above).
  double limit_margin = 0;
  int seed_index = -1;  ///< the winning seed: caller's first, then the random ones
  /// The smallest arm-world distance on the grasp line, target ignored, m.
  double grasp_clearance_m = 0;
};

/// The pre-grasp of step 1 above, or nullopt if no seed gives one. `checker` must be built on the
/// same chain, base pose and world. Throws std::invalid_argument for bad options or request.
std::optional<PreGrasp> PreGraspIk(const KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                                   ArmCollisionChecker* checker, const ApproachRequest& request,
                                   const ApproachOptions& options);

enum class ApproachStatus {
  kSolved,
  kStartInvalid,  ///< q_start outside the planning space or within a clearance
  kNoIk,          ///< no pre-grasp with a grasp line
  kNoPath,        ///< no transit within planning_iterations (or none that passed re-validation)
  kPlanTimeout,   ///< the planner reached planning_time_s (the safety net) before its iterations
};

/// "solved", "start-invalid", "no-ik", "no-path", "plan-timeout".
const char* ApproachStatusName(ApproachStatus status);

struct ApproachPlan {
  ApproachStatus status = ApproachStatus::kNoPath;
  std::string detail;  ///< why, when not solved
  std::optional<PreGrasp> pregrasp;  ///< set unless kStartInvalid or kNoIk
  JointTrajectory transit;  ///< q_start to the pre-grasp, timed (kSolved only)
  JointTrajectory grasp;    ///< the grasp line, timed (kSolved only)
  /// The smallest arm-world distance over the transit's checked states, m (kSolved only).
  double path_clearance_m = 0;
  double plan_time_ms = 0;  ///< wall time of the whole PlanApproach call
  bool straight_transit = false;  ///< the straight joint segment was valid (OMPL not needed)
  int planned_waypoints = 0;      ///< of the planner's path before simplification (0 if straight)
};

/// Plans the approach (steps 1-5 above). Throws std::invalid_argument for options that
/// ApproachOptions::Validate() rejects or a request of the wrong size, non-finite, or without a
/// direction; every planning outcome is a status.
ApproachPlan PlanApproach(const KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                          const CollisionWorld& world, const ApproachRequest& request,
                          const ApproachOptions& options);

}  // namespace ajar::geometry
