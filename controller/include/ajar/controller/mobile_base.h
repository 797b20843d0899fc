#pragma once
// The moving base of Lutscher & Cheng, Sec. 2.3, for an omnidirectional platform P carrying the
// arm. The floor is W's x-y plane; the base velocity is b_dot = (vx, vy, wz) in W (m/s, m/s,
// rad/s): the velocity of P's origin p_WP and the yaw rate about the vertical through it.
//
// Eq. (8), master-slave compensation: the arm is commanded v_arm - v_base, so that the platform's
// motion does not move the hand. With yaw the platform's share at the hand is not b_dot itself but
// the rigid motion of the hand point, which includes the lever arm p_WE - p_WP:
//   twist_WE = J_arm q_dot + J_bE b_dot,  J_bE = [e_x e_y e_z x (p_WE - p_WP); 0 0 e_z]   (6 x 3)
// (BaseMotionJacobian; without yaw it is eq. (8) as printed).
//
// The platform law has two tasks, the first with priority:
//  1. Collision avoidance: a repelling velocity field keeps the arm's links out of a critical zone
//     around the platform. The distances come from outside (geometry/ computes them with FCL).
//  2. Eq. (9)'s joint-limit quality F(q), ascended by the base with the hand held still. A global
//     evaluation would need global IK; the paper's "local evaluation at F(q + dq), dq from a
//     sufficiently small dp by instantaneous inverse kinematics (1)" is its gradient: a base
//     displacement db with the hand fixed in W forces the arm to move by
//       dq = -J_arm^# J_bE db          (CompensatingJointMotion, n x 3)
//     so  grad_b F = (dq/db)^T grad_q F = -(J_arm^# J_bE)^T grad_q F   (BaseQualityGradient).
//     Two behaviours (the paper's 1) and 2)): kAlways ascends F all the time, so the base keeps the
//     arm near its optimal configuration; kNearLimits starts only when F falls below a threshold,
//     with a weight ramping 0 -> 1 over a band.
// The command is the superposition of both, limited in speed and acceleration.
//
// J_arm (6 x n) is the geometric Jacobian of E in W for the arm joints only (the arm's base-frame
// Jacobian rotated into W). The arm's own null-space motion is not used here: the minimum-norm
// J_arm^# decides how the arm follows the base.
//
// Real-time contract: every function here but the Validate() ones is noexcept, and none
// allocates. Preconditions (not checked per cycle): sizes agree (q, limits: n; J_arm: 6 x n;
// every Jp_link: 3 x n), 1 <= n <= kMaxJoints.
#include <array>

#include "ajar/controller/config_error.h"
#include "ajar/controller/linear_algebra.h"
#include "ajar/controller/types.h"

namespace ajar::controller {

/// The twist [v; w] (in W) of a point rigidly fixed to the platform per unit base velocity (6 x 3).
using BaseJacobian = Eigen::Matrix<double, 6, 3>;
/// A twist [v; w] in W, m/s and rad/s.
using Twist6 = Eigen::Matrix<double, 6, 1>;
/// Joint motion per base displacement, dq/db (n x 3; columns per m, per m, per rad), stored inline.
using BaseToJoint = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kMaxJoints, 3>;

// ---------------------------------------------------------------------------------------------
// Eq. (8): compensation.

/// J_bE for the point p_WE (m, in W) and the platform origin p_WP (m, in W): columns
/// [e_x; 0], [e_y; 0], [e_z x (p_WE - p_WP); e_z]. Only the x-y part of the lever arm matters.
BaseJacobian BaseMotionJacobian(const Eigen::Vector3d& p_WE, const Eigen::Vector3d& p_WP) noexcept;

/// The arm's share of a desired hand twist (in W) while the platform moves at b_dot_W:
/// twist_W_desired - J_bE b_dot_W. Map it through J_arm^# for the joint velocities.
Twist6 CompensatedArmTwist(const Twist6& twist_W_desired, const BaseJacobian& J_bE,
                           const Eigen::Vector3d& b_dot_W) noexcept;

// ---------------------------------------------------------------------------------------------
// Eq. (9): the local gradient with respect to base motion.

/// dq/db = -J_arm^# J_bE (n x 3): how the arm moves, to first order, to hold the hand still in W
/// (position and orientation) while the base moves by db. J^# is the damped pseudo-inverse of
/// linear_algebra.h with lambda = pinv_damping (>= 0).
BaseToJoint CompensatingJointMotion(const Jacobian6& J_arm_WE, const BaseJacobian& J_bE,
                                    double pinv_damping) noexcept;
/// The same with J_arm^# already factored (DampedPseudoInverse6 of J_arm_WE and pinv_damping).
BaseToJoint CompensatingJointMotion(const DampedPseudoInverse6& J_arm_pinv,
                                    const BaseJacobian& J_bE) noexcept;

/// grad_b F = (dq/db)^T grad_q F (1/m, 1/m, 1/rad): the change of eq. (9)'s F per base
/// displacement (dx, dy, dyaw) with the hand held still. q, limits: (n x 1).
Eigen::Vector3d BaseQualityGradient(const Jacobian6& J_arm_WE, const BaseJacobian& J_bE,
                                    const VectorJ& q, const JointLimits& limits,
                                    double pinv_damping) noexcept;

// ---------------------------------------------------------------------------------------------
// Collision avoidance: the critical zone around the platform.

/// Largest number of arm links checked against the critical zone.
inline constexpr int kMaxZoneLinks = 8;

/// One checked link, from the caller's distance query (geometry/): the link's closest point to the
/// zone and the zone's closest point to the link.
struct ZoneLinkInput {
  double distance_m = 0;  ///< signed distance d_i, m: > 0 clear of the zone, < 0 inside it
  /// Unit normal, in W: the direction in which the link point must move (relative to the zone)
  /// to increase d_i. Separated: normalized(p_link - p_zone);
  /// penetrating: normalized(p_zone - p_link).
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitX();
  Eigen::Vector3d p_link_W = Eigen::Vector3d::Zero();  ///< witness point on the link, m, in W
  Eigen::Vector3d p_zone_W = Eigen::Vector3d::Zero();  ///< witness point on the zone, m, in W
  /// (3 x n) translational Jacobian of p_link for the arm joints, in W. Read only for a link
  /// the zone's field has active (ZoneRepulsionParams::Active): a caller may leave it unset there.
  Jacobian3 Jp_link;
};

/// grad_b d_i (1, 1, m/rad): the change of d_i per base displacement with the hand held still,
///   dd_i = n^T (Jp_link dq/db db + [0 0 e_z x (p_link - p_zone)] db).
/// The zone moves with the platform. A translation of the base carries the zone and (before the
/// arm compensates) the link equally, so only the arm's compensating motion and the yaw's
/// rigid-motion difference of the two witness points can change d_i; the latter is zero whenever
/// n is parallel to p_link - p_zone (a rigid motion keeps distances), as for witness points of a
/// distance query. So in practice the whole effect is the arm's compensation.
Eigen::Vector3d ZoneDistanceGradient(const ZoneLinkInput& link, const BaseToJoint& dq_db) noexcept;

// ---------------------------------------------------------------------------------------------
// Collision avoidance: the platform against the static world (an addition to the paper, whose
// base moved in an open room). In a kitchen the quality term and the zone's field drive the
// platform backwards as a door or drawer comes towards it, into whatever stands behind.

/// Largest number of obstacles the platform is kept from at once (the nearest ones).
inline constexpr int kMaxObstacles = 8;

/// One nearby obstacle, from the caller's distance query on the robot's map (geometry/): the
/// platform's closest point to it.
struct ObstacleInput {
  double distance_m = 0;  ///< >= 0, m (0: touching or overlapping)
  /// Unit, in W: the direction in which the platform point must move to increase the distance
  /// (from the obstacle towards the platform).
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitX();
  Eigen::Vector3d p_platform_W = Eigen::Vector3d::Zero();  ///< witness point on the platform, m
};

/// grad_b d (1, 1, m/rad): the change of the obstacle's distance per base displacement. The
/// platform moves rigidly and the obstacle stands still: (n_x, n_y, n . (e_z x (p_platform -
/// p_WP))).
Eigen::Vector3d ObstacleDistanceGradient(const ObstacleInput& obstacle,
                                         const Eigen::Vector3d& p_WP) noexcept;

struct ObstacleRepulsionParams {
  bool enabled = false;     ///< false: the platform avoids nothing (the paper's open room)
  double influence_m = 0;   ///< obstacles nearer than this are active (> 0 when enabled)
  double gain_m_per_s = 0;  ///< repelling speed at contact (>= 0)
  ConfigCheck Validate() const;  ///< nothing when usable (or disabled), else the first problem
};

// ---------------------------------------------------------------------------------------------
// The base law.

enum class QualityMode {
  kAlways,      ///< w = 1: stay always near the optimal configuration (the paper's behaviour 1)
  kNearLimits,  ///< w ramps 0 -> 1 as F falls below a threshold (the paper's behaviour 2)
};

struct BaseQualityParams {
  QualityMode mode = QualityMode::kAlways;
  double gain_xy_m2_per_s = 0;     ///< v_xy = w gain_xy grad_xy F (grad in 1/m) (>= 0)
  double gain_yaw_rad2_per_s = 0;  ///< wz = w gain_yaw grad_yaw F (grad in 1/rad) (>= 0)
  /// kNearLimits only: F at which the term starts (<= 0; F is 0 at mid-range, -1/8 with every joint
  /// at a limit) and the F-width over which w ramps to 1 (> 0). w = 1 at F = threshold - band.
  double threshold = 0;
  double band = 0;
  /// Nothing when usable, else the first problem; threshold and band are checked for kNearLimits
  /// only.
  ConfigCheck Validate() const;
};

struct ZoneRepulsionParams {
  double influence_m = 0;   ///< links with d_i < influence_m are active (> 0)
  double gain_m_per_s = 0;  ///< repelling speed of a link at or inside the zone (>= 0)
  /// Whether something at distance_m is in the field, d < influence_m (false for a NaN): the one
  /// rule for the law and for a caller that prepares only the active links' inputs.
  bool Active(double distance_m) const noexcept { return distance_m < influence_m; }
  ConfigCheck Validate() const;  ///< nothing when usable, else the first problem
};

/// The platform's limits, each finite and > 0. The repelling field reacts no faster than
/// max_accel allows: influence_m should cover the stopping distance max_speed^2 / (2 max_accel).
struct BaseMotionLimits {
  double max_speed_m_per_s = 0;         ///< |(vx, vy)|
  double max_yaw_rate_rad_per_s = 0;    ///< |wz|
  double max_accel_m_per_s2 = 0;        ///< |(vx, vy) - previous| / dt
  double max_yaw_accel_rad_per_s2 = 0;  ///< |wz - previous| / dt
  ConfigCheck Validate() const;  ///< nothing when usable, else the first problem
};

struct BaseLawParams {
  BaseQualityParams quality;
  ZoneRepulsionParams zone;
  ObstacleRepulsionParams obstacles;
  BaseMotionLimits limits;
  JointLimits arm_limits;   ///< the limits eq. (9) is taken over, (n x 1) each
  double pinv_damping = 0;  ///< lambda of J_arm^# in the compensation (>= 0)
  /// Nothing when usable, else the first problem, a part's field prefixed with the part's name
  /// ("quality.band"); arm_limits: 1..kMaxJoints entries, finite, lower < upper.
  ConfigCheck Validate() const;
};

/// One cycle's robot state, from the robot's own model.
struct BaseLawInput {
  VectorJ q;                                       ///< arm joint positions (n x 1)
  Jacobian6 J_arm_WE;                              ///< (6 x n) E's Jacobian in W, arm joints
  Eigen::Vector3d p_WE = Eigen::Vector3d::Zero();  ///< the hand (grasp) point, m, in W
  Eigen::Vector3d p_WP = Eigen::Vector3d::Zero();  ///< the platform origin, m, in W
  std::array<ZoneLinkInput, kMaxZoneLinks> links;  ///< links[0, num_links) are used
  int num_links = 0;                               ///< 0..kMaxZoneLinks (clamped into it)
  std::array<ObstacleInput, kMaxObstacles> obstacles;  ///< obstacles[0, num_obstacles) are used
  int num_obstacles = 0;                               ///< 0..kMaxObstacles (clamped into it)
};

/// The command and its parts, for traces and tests.
struct BaseCommand {
  Eigen::Vector3d b_dot_W = Eigen::Vector3d::Zero();  ///< (vx, vy, wz): m/s, m/s, rad/s, in W
  double quality = 0;                                 ///< F(q), eq. (9)
  Eigen::Vector3d quality_gradient = Eigen::Vector3d::Zero();  ///< grad_b F (1/m, 1/m, 1/rad)
  double quality_weight = 0;                                   ///< w in [0, 1]
  /// The quality term after the priority projection, before the limits.
  Eigen::Vector3d quality_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d repel_W = Eigen::Vector3d::Zero();  ///< sum of v_rep_i: (vx, vy, 0), m/s
  int active_links = 0;                               ///< links with d_i < influence_m
  double min_distance_m = 0;                          ///< smallest d_i; +infinity without links
  /// The obstacles' repelling velocity (vx, vy, 0), m/s, and how many were active; the smallest
  /// obstacle distance (+infinity without obstacles or with the field off).
  Eigen::Vector3d obstacle_repel_W = Eigen::Vector3d::Zero();
  int active_obstacles = 0;
  double min_obstacle_distance_m = 0;
  /// False when a non-finite value reached the command: the target was then zero (the base
  /// brakes within its acceleration limit).
  bool finite = true;
};

/// w(F): 1 for kAlways; for kNearLimits clamp((threshold - F) / band, 0, 1), and 0 for a NaN F.
double QualityWeight(double quality, const BaseQualityParams& params) noexcept;

/// The repelling velocity of one link, (vx, vy, 0) in m/s:
///   gain * clamp((influence - d_i) / influence, 0, 1) * g_i
/// with g_i the unit x-y part of grad_b d_i: full speed at the zone's border and inside, nothing
/// beyond influence_m, linear between. Zero when |x-y part of grad_b d_i| < 1e-9 (the base cannot
/// move that link by translating).
Eigen::Vector3d RepellingVelocity(double distance_m, const Eigen::Vector3d& distance_gradient,
                                  const ZoneRepulsionParams& params) noexcept;

/// The limits on a target made of a quality part and a repelling part ((vx, vy, wz) each; the
/// repelling part has wz = 0), in this order:
///  - x-y speed: the quality part is scaled down first, by the largest alpha in [0, 1] with
///    |repel + alpha quality| <= max_speed; a repelling part alone faster than that is scaled to
///    max_speed (and the quality part dropped);
///  - |wz| <= max_yaw_rate;
///  - the step from previous_b_dot_W: x-y change of norm <= max_accel dt (direction kept),
///    |wz change| <= max_yaw_accel dt.
Eigen::Vector3d LimitBaseVelocity(const Eigen::Vector3d& quality_part,
                                  const Eigen::Vector3d& repel_part,
                                  const Eigen::Vector3d& previous_b_dot_W, double dt_s,
                                  const BaseMotionLimits& limits) noexcept;

/// One cycle of the base law:
///  1. F, grad_b F, v_q = w(F) (gain_xy grad_x, gain_xy grad_y, gain_yaw grad_yaw);
///  2. priority: for every active link (d_i < influence_m) the quality term may not shrink d_i:
///     where v_q,xy . g_i < 0 its component along g_i is removed (links in turn; if two active
///     links still disagree after that, the x-y quality part is dropped), and a yaw rate that would
///     shrink d_i through grad_yaw d_i is dropped;
///  3. plus the sum of RepellingVelocity() over the links;
///  4. with the obstacle field on, above both: for every active obstacle (d_k < its influence)
///     neither the quality term nor the zone's repelling sum may shrink d_k (the same projection
///     along ObstacleDistanceGradient's floor direction, yaw likewise for the quality term; the
///     x-y quality part is dropped if a protected direction is still violated), plus the sum of
///     the obstacles' RepellingVelocity() with the obstacle field's influence and gain: the
///     platform touching furniture is a collision, the arm in the zone only a margin lost;
///  5. LimitBaseVelocity() against previous_b_dot_W over dt_s, the repelling sums as its
///     repelling part.
BaseCommand ComputeBaseCommand(const BaseLawInput& input, const BaseLawParams& params,
                               const Eigen::Vector3d& previous_b_dot_W, double dt_s) noexcept;
/// The same with input.J_arm_WE's damped pseudo-inverse (params.pinv_damping) factored by the
/// caller, who maps the arm's own twist through it too: one factorisation a cycle, the command
/// bit for bit the one above.
BaseCommand ComputeBaseCommand(const BaseLawInput& input, const DampedPseudoInverse6& J_arm_pinv,
                               const BaseLawParams& params,
                               const Eigen::Vector3d& previous_b_dot_W, double dt_s) noexcept;

}  // namespace ajar::controller
