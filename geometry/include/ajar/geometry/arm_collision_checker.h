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
// CheckSegment's motion bound (with the prefilter): from one state of a segment to the next no
// point of a link shape moves farther than its levers for that segment allow (SegmentMotionLevers,
// never above ShapeMotionLevers'), so a pair's distance at one state, less the motion since,
// bounds it from below at the next states, and the pair is not solved again until that bound
// could matter (with 1e-4 m kept in hand for GJK's tolerance). It
// checks the states against the clearances first, then looks for the smallest world distance
// from the last checked state back, where an approach's distance mostly is smallest; where two
// candidate distances tie to rounding it walks the states in order once more, as defined. The
// answers are the ones without it; along the kitchen's approach segments it leaves a fraction of
// the GJK solves (bench/micro_benchmarks.cpp, BM_PlanKitchenApproach).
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
  /// The arm of `same_arm` (its chain, shapes, self pairs and prefilter setting) at another
  /// base X_WB in another world: what the constructors above build, without choosing the self
  /// pairs again (a GJK distance per pair at the reference posture; the pairs' distances do not
  /// depend on the base, but for rounding at the margin). Objects are checked from every link
  /// (CheckObjectFromLink applies to this checker's world only). same_arm's chain must outlive
  /// this checker.
  ArmCollisionChecker(const ArmCollisionChecker& same_arm, const Eigen::Isometry3d& X_WB,
                      const CollisionWorld& world);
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

/// State k (0 .. steps) of the straight segment q_a -> q_b in `steps` equal steps: the states
/// CheckSegment checks, q_a + (k / steps) (q_b - q_a).
VectorJ SegmentState(const VectorJ& q_a, const VectorJ& q_b, int k, int steps);

/// The radius of a sphere about the shape's frame origin S that holds the whole shape (kind and
/// size; X_LS not used), m: the half diagonal of a box, sqrt(r^2 + (length/2)^2) for a cylinder,
/// a sphere's radius, a hull's farthest vertex.
double BoundingRadius(const CollisionShape& shape);

/// Per joint j, how far at most any point of `shape` (at its X_LS on link link_index, 0 .. n)
/// moves per unit of joint j's motion, whatever the configuration: for a revolute joint a bound
/// on the point's distance from the joint's origin (the link offsets |X_PJ| out to the shape's
/// link, plus |X_LS| and BoundingRadius; a prismatic joint between adds its largest |q|), 1 for
/// a prismatic joint, 0 for the joints from link_index on. So along a straight joint-space move
/// by dq no point of the shape travels farther than sum_j levers_j |dq_j| (m), which is how far
/// CheckSegment lets a pair's distance drop from one state to the next. Throws
/// std::invalid_argument for a link the chain does not have.
VectorJ ShapeMotionLevers(const KinematicChain& chain, int link_index, const CollisionShape& shape);

/// ShapeMotionLevers of a ball of radius_m about p_LS on link link_index (a point: radius 0), as
/// of a shape with that origin and BoundingRadius. Throws std::invalid_argument likewise.
VectorJ BallMotionLevers(const KinematicChain& chain, int link_index,
                         const Eigen::Vector3d& p_LS, double radius_m);

/// BallMotionLevers (ShapeMotionLevers for a shape) made to hold along one straight joint-space
/// segment only, from q_a by dq_abs = |q_b - q_a| (at_q_a: ForwardKinematics at q_a): for a
/// revolute joint j, the ball's centre's distance from joint j's axis at q_a, plus radius_m and
/// how far the joints after j can carry the centre over the segment, where that is less than
/// levers_j. The joints before j and joint j itself keep that distance, so the bound holds at
/// every state of the segment; where the arm is folded, or the segment short, it is well below
/// the stretched-out arm's levers. CheckSegment's motion bound uses it.
VectorJ SegmentMotionLevers(const KinematicChain& chain, const KinematicsData& at_q_a,
                            int link_index, const Eigen::Vector3d& p_LS, double radius_m,
                            const VectorJ& levers, const VectorJ& dq_abs);

}  // namespace ajar::geometry
