#pragma once
// Where a mobile manipulator's platform stands to grasp a handle, and the platform's way there:
// the first half of the mobile robot's approach (the paper's first robot, Sec. 2.3). The arm's
// approach is then planned from the placed base (approach_planner.h). All on the robot's own
// models (its chain, its platform, a CollisionWorld with the mechanisms closed), never on the
// simulator's truth.
//
// Planar poses are (x, y, yaw) of the platform frame P in W, m and rad (PlatformPoseFromPlanar):
// what the platform's odometry reports.
//
// The moving robot: while the base drives, the arm holds one posture (the carry posture, its
// home), so the platform's collision shapes and the arm's at that posture move as one rigid body
// (MovingBaseChecker). Its sweep radius is the largest horizontal distance of its shapes'
// bounding boxes from P's z axis: turning the base by dyaw moves no point farther than
// sweep radius x dyaw.
//
// Candidates (BasePlacementCandidates): the arm's base A (its origin projected to the floor) at a
// horizontal distance r from the handle, in the direction at azimuth psi (in W, from the handle),
// the platform turned so that the handle lies at bearing beta from A in P (beta = 0: straight
// ahead of the platform, positive to its left): for every r of reach_m, beta of bearing_rad and
// num_azimuths values of psi evenly spaced from 0. Those whose moving body keeps clearance_m from
// the world are kept, ordered by their travel from the start pose: |dxy| + sweep radius x |dyaw|
// (dyaw the shorter turn), ties by their order of generation (r, then beta, then psi).
//
// PlaceBase: in that order, each candidate gets the caller's arm check `reach` (for ajar's
// episodes sim/approach.cpp: the pre-grasp IK of approach_planner.h with the grasp line, against
// the world plus the platform's critical zone at that pose), which returns the normalised
// joint-limit margin of the arm's best pre-grasp and grasp line ([0, 1], as PreGrasp::
// limit_margin), or nullopt if the arm cannot grasp from there. A candidate's score is that margin
// minus travel_weight_per_m x travel: it prefers arms far from their limits (what eq. (9) of the
// paper keeps the moving base doing during the task) and short drives. As the travel only grows
// along the order and no margin exceeds 1, the search stops at the first candidate that could not
// beat the best score even with a margin of 1, once enough_reachable candidates have passed the
// arm check (the nearest reachable ones, of which the best wins), or after max_evaluations arm
// checks.
//
// PlanBasePath: in the coordinates (x, y, sweep radius x yaw), in metres, with the goal's yaw
// unwrapped to the start's nearer turn: the straight segment if every state at resolution_m along
// it keeps clearance_m; otherwise OMPL's RRTConnect in the box around start and goal widened by
// margin_m (x, y) and by half a turn either way (yaw), the same states and motions checked at
// resolution_m, then seeded simplification and a re-validation of the simplified path at
// resolution_m (the unsimplified one if that fails), as PlanApproach does for the arm. The path
// between waypoints is the straight segment in those coordinates: what the base's rest-to-rest
// trajectory follows.
//
// Determinism: the same inputs give the same candidates, placement and path, bit for bit, in any
// thread (the planner's random streams are seeded from BasePathOptions::seed), provided
// RRTConnect solves within its time. Queries allocate: this is set-up, not a control cycle.
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ajar/geometry/collision_world.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/platform.h"

namespace ajar::geometry {

/// The platform and the arm it carries at a fixed posture, as one body, checked against a world.
/// Keeps a reference to `world`, which must outlive it. Const queries; safe from several threads.
class MovingBaseChecker {
 public:
  /// q_carry (n x 1) is the arm's posture while the base moves. Throws std::invalid_argument for
  /// a q_carry of the wrong size or not finite, or a platform without collision shapes.
  MovingBaseChecker(const KinematicChain& chain, const PlatformModel& platform,
                    const VectorJ& q_carry, const CollisionWorld& world);

  /// Whether every shape of the moving body at planar pose pose_W is farther than clearance_m
  /// (>= 0) from every world object.
  bool IsValid(const Eigen::Vector3d& pose_W, double clearance_m) const;
  /// The smallest signed distance of the moving body at pose_W to the world, m (+inf if the
  /// world is empty).
  double Clearance(const Eigen::Vector3d& pose_W) const;
  /// The same where it is below below_m; at or above below_m (+inf, say) where it is not.
  double ClearanceBelow(const Eigen::Vector3d& pose_W, double below_m) const;
  /// The largest horizontal distance from P's z axis of the moving body's shapes' bounding
  /// boxes, m.
  double sweep_radius_m() const { return sweep_radius_m_; }
  /// The moving body's shapes, poses in P (the field X_LS is X_PS).
  const std::vector<CollisionShape>& shapes_P() const { return shapes_P_; }

 private:
  const CollisionWorld& world_;
  std::vector<CollisionShape> shapes_P_;
  double sweep_radius_m_ = 0;
};

/// The settings of the placement search; none has a default (BasePlacementOptions::Validate()).
struct BasePlacementOptions {
  std::vector<double> reach_m;      ///< horizontal distances from A to the handle, each > 0
  std::vector<double> bearing_rad;  ///< the handle's bearings in P, each finite
  int num_azimuths = 0;             ///< directions around the handle, >= 1
  double clearance_m = 0;           ///< the moving body vs the world, > 0
  double travel_weight_per_m = 0;   ///< the score's price of travel, >= 0, finite
  int max_evaluations = 0;          ///< arm checks at most, >= 1
  int enough_reachable = 0;         ///< the search stops once this many passed the arm check, >= 1
  ConfigCheck Validate() const;     ///< nothing when usable, else the first problem
};

/// A base pose considered for the grasp.
struct BaseCandidate {
  Eigen::Vector3d pose_W = Eigen::Vector3d::Zero();  ///< x, y (m), yaw (rad), yaw in (-pi, pi]
  double travel_m = 0;      ///< from the start pose, as defined above
  double limit_margin = 0;  ///< of the arm check (PlaceBase's results only)
  double score = 0;         ///< limit_margin - travel_weight_per_m * travel_m (likewise)
};

/// The arm's check at a candidate planar pose: the normalised joint-limit margin of its grasp, or
/// nullopt if the arm cannot grasp from there.
using ReachCheck = std::function<std::optional<double>(const Eigen::Vector3d& pose_W)>;

/// The candidates around the handle p_WH that keep their clearance, by travel from start_pose_W
/// (see the header comment). X_PA: the arm's base on the platform. Throws std::invalid_argument
/// for options BasePlacementOptions::Validate() rejects or non-finite poses.
std::vector<BaseCandidate> BasePlacementCandidates(const MovingBaseChecker& checker,
                                                   const Eigen::Isometry3d& X_PA,
                                                   const Eigen::Vector3d& p_WH,
                                                   const Eigen::Vector3d& start_pose_W,
                                                   const BasePlacementOptions& options);

/// The candidates the arm can grasp from, best score first (ties: the earlier candidate); empty
/// if none of those checked can. Throws as BasePlacementCandidates does.
std::vector<BaseCandidate> PlaceBase(const MovingBaseChecker& checker,
                                     const Eigen::Isometry3d& X_PA, const Eigen::Vector3d& p_WH,
                                     const Eigen::Vector3d& start_pose_W,
                                     const BasePlacementOptions& options, const ReachCheck& reach);

/// The settings of the base's path; none has a default (BasePathOptions::Validate()).
struct BasePathOptions {
  double clearance_m = 0;      ///< the moving body vs the world along the path, > 0
  double resolution_m = 0;     ///< between checked states, in the metric above, > 0
  double margin_m = 0;         ///< the planning box beyond start and goal in x and y, > 0
  std::uint64_t planning_iterations = 0;  ///< RRTConnect's iterations, >= 1
  double planning_time_s = 0;  ///< the wall-clock safety net, > 0 (BasePath::timed_out)
  int max_simplify_rounds = 0; ///< > 0
  std::uint32_t seed = 0;
  ConfigCheck Validate() const;  ///< nothing when usable, else the first problem
};

struct BasePath {
  bool found = false;
  std::string detail;  ///< why not, when not found
  /// Planar poses from the start to the goal (at least two when found); each yaw unwrapped from
  /// the one before, so a straight segment between two is the turn the base makes.
  std::vector<Eigen::Vector3d> waypoints_W;
  double clearance_m = 0;  ///< the smallest distance over the checked states, m
  bool straight = false;   ///< the straight segment was free (OMPL not needed)
  bool timed_out = false;  ///< not found: the planner reached planning_time_s first
};

/// The platform's path from start_pose_W to goal_pose_W (see the header comment). Not found if
/// the start or the goal does not keep the clearance, or no path passes within the time. Throws
/// std::invalid_argument for bad options or non-finite poses.
BasePath PlanBasePath(const MovingBaseChecker& checker, const Eigen::Vector3d& start_pose_W,
                      const Eigen::Vector3d& goal_pose_W, const BasePathOptions& options);

/// An upper bound on the distance from the first joint's origin to the end-effector point E in
/// any configuration of `chain`, m: the lengths of the fixed offsets between the joints beyond
/// the first and of E's in the last link, plus the largest travel of each prismatic joint. A
/// handle farther than this from the first joint cannot be reached (a cheap test before IK).
double ArmReachBound(const KinematicChain& chain);

/// The planar pose's yaw wrapped into (-pi, pi].
double WrapAngle(double angle_rad);

}  // namespace ajar::geometry
