#pragma once
// Whether an arm configuration keeps its clearance from the world and from itself: the state
// validity check of the approach planner (approach_planner.h), on the robot's own models (its
// KinematicChain and a CollisionWorld), never on the simulator's truth.
//
// What is checked at a configuration q:
// - world: every collision shape of every link (ArmCollisionShapes, the base's too) against every
//   shape of the CollisionWorld except those of one ignored object (the target mechanism in the
//   grasp phase); valid when each pair is farther apart than world_clearance_m;
// - self: the shapes of link pairs (i, j) with j >= i + 2, farther apart than self_clearance_m.
//   Adjacent links (j = i + 1) share a joint and their shapes meet there by construction, so they
//   are never checked, nor are the pairs the robot's SelfCollisionFilter leaves out (self_collision.h:
//   default, always, SRDF). Of the others, the pairs that come within self_clearance_m at the chain's
//   reference posture (q = 0, clamped into the limits: the links stacked as the URDF builds them)
//   are left out too, because no configuration could separate what the model joins; self_pairs()
//   lists the pairs that are checked. On the LWR of worlds/robots/lwr4.urdf at a 0.01 m self
//   clearance no non-adjacent pair is that close, so all 28 pairs with j >= i + 2 are checked
//   (tests/geometry/arm_collision_checker_test.cpp).
//
// Distances come from FCL 0.7's GJK (GJKSolver_indep::shapeDistance) on shapes built once in the
// constructor: no allocation per query. A pair that touches or overlaps has distance 0 here (its
// depth is not computed: a valid state never has one).
//
// The bounding-box prefilter: a pair is solved by GJK only when the distance between the two
// shapes' axis-aligned boxes in W (a lower bound on theirs) is within the clearance asked for
// (IsValid) or below the smallest distance found so far (Distances). In the kitchen it is what
// makes a check cost about a microsecond instead of tens (bench/micro_benchmarks.cpp,
// BM_ArmValidityCheck); the option to turn it off exists for that comparison.
//
// Frames: W world, B the arm's base (X_WB), L a link, S a shape. Units SI.
// Not thread-safe: a check writes the checker's workspace. Use one checker per thread; build it
// from a chain and a world that outlive it (it keeps references to both).
#include <Eigen/Geometry>
#include <memory>
#include <utility>
#include <vector>

#include "ajar/geometry/collision_world.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/self_collision.h"

namespace ajar::geometry {

/// The margins one check asks for.
struct ClearanceQuery {
  double world_clearance_m = 0;  ///< >= 0: arm vs world pairs must be farther apart than this
  double self_clearance_m = 0;   ///< >= 0: checked link pairs must be farther apart than this
  int ignored_object = -1;       ///< a CollisionWorld object left out (-1: none)
};

/// The smallest distances at a configuration, m, each at most the bound it was asked with.
struct ArmDistances {
  double world_m = 0;  ///< arm vs world (0 when a pair touches or overlaps)
  double self_m = 0;   ///< between checked link pairs (likewise)
};

/// The result of checking a straight joint-space segment state by state.
struct SegmentCheck {
  bool valid = false;
  /// The smallest arm-world distance over the checked states (up to the first invalid one), m.
  double min_world_distance_m = 0;
  int states_checked = 0;
};

class ArmCollisionChecker {
 public:
  /// Builds the FCL shapes of the chain's links and of every shape of `world` (for self-pair
  /// selection at the reference posture, `self_clearance_m` (>= 0) is the margin). The arm's base
  /// is at X_WB. Throws std::invalid_argument for a negative or non-finite self_clearance_m.
  ArmCollisionChecker(const KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                      const CollisionWorld& world, double self_clearance_m,
                      bool aabb_prefilter = true);
  /// The same with the robot's self-collision filter (the constructor above: adjacent pairs only).
  ArmCollisionChecker(const KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                      const CollisionWorld& world, double self_clearance_m,
                      const SelfCollisionFilter& filter, bool aabb_prefilter = true);
  ~ArmCollisionChecker();
  ArmCollisionChecker(ArmCollisionChecker&&) noexcept;
  ArmCollisionChecker& operator=(ArmCollisionChecker&&) noexcept;
  ArmCollisionChecker(const ArmCollisionChecker&) = delete;
  ArmCollisionChecker& operator=(const ArmCollisionChecker&) = delete;

  int num_joints() const;
  /// The link pairs (i < j, link indices 0..num_joints) whose shapes are checked against each other.
  const std::vector<std::pair<int, int>>& self_pairs() const;

  /// From now on the world object `object_index` is checked only against the shapes of links
  /// first_link and beyond (KinematicChain::links() index): for what the robot carries, such as
  /// the critical zone around a mobile platform, which the base link and shoulder stand in.
  /// Throws std::invalid_argument for an object the world does not have or a negative link.
  void CheckObjectFromLink(int object_index, int first_link);

  /// Whether q (num_joints x 1) keeps the query's clearances. Stops at the first pair that does
  /// not. Allocates nothing.
  bool IsValid(const VectorJ& q, const ClearanceQuery& query);

  /// The smallest world and self distances at q, each capped at its bound (pairs whose boxes are
  /// at least that far apart are skipped, so following a path's minimum state by state is cheap).
  /// query's clearances are not used here, only its ignored object. Allocates nothing.
  ArmDistances Distances(const VectorJ& q, const ClearanceQuery& query,
                         const ArmDistances& bounds);

  /// Checks the straight joint-space segment from q_a to q_b at ceil(|q_b - q_a|_2 / resolution_rad)
  /// + 1 evenly spaced states (both ends included), in order, stopping at the first invalid one;
  /// also returns the smallest arm-world distance over the checked states (the self pairs are
  /// only checked against their clearance: a bent arm's link boxes overlap often, and solving
  /// each such pair every state would cost most of a plan). Throws std::invalid_argument
  /// for a resolution that is not positive and finite.
  SegmentCheck CheckSegment(const VectorJ& q_a, const VectorJ& q_b, double resolution_rad,
                            const ClearanceQuery& query);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The number of equal steps CheckSegment divides a segment of joint-space length distance_rad
/// into: ceil(distance_rad / resolution_rad), at least 1.
int SegmentSteps(double distance_rad, double resolution_rad);

}  // namespace ajar::geometry
