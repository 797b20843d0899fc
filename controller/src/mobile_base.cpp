#include "ajar/controller/mobile_base.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

#include "ajar/controller/joint_limit_quality.h"
#include "ajar/controller/linear_algebra.h"
#include "param_checks.h"

namespace ajar::controller {
namespace {

// Below this x-y gradient norm (1 per m of base translation) a link does not depend on the base's
// translation: no direction to repel it along or to protect.
constexpr double kMinFloorGradient = 1e-9;

// A quality term that still points into an active link's zone by more than this after the
// projections (m/s; rounding leaves about 1e-17) is dropped.
constexpr double kProjectionSlack_m_per_s = 1e-12;

// The unit x-y part of a base gradient (vx, vy, wz), when it has one.
bool FloorDirection(const Eigen::Vector3d& gradient, Eigen::Vector2d* direction) {
  const double norm = gradient.head<2>().norm();
  if (!(norm >= kMinFloorGradient)) return false;  // also for a NaN gradient
  *direction = gradient.head<2>() / norm;
  return true;
}

Eigen::Vector3d QualityGradient(const BaseToJoint& dq_db, const VectorJ& q,
                                const JointLimits& limits) {
  return dq_db.transpose() * JointLimitQualityGradient(q, limits);
}

std::string FirstError(std::initializer_list<std::string> errors) {
  for (const std::string& error : errors) {
    if (!error.empty()) return error;
  }
  return "";
}

std::string Prefixed(const std::string& prefix, const std::string& error) {
  return error.empty() ? error : prefix + error;
}

}  // namespace

BaseJacobian BaseMotionJacobian(const Eigen::Vector3d& p_WE, const Eigen::Vector3d& p_WP) noexcept {
  BaseJacobian J_bE = BaseJacobian::Zero();
  J_bE(0, 0) = 1;  // vx moves every platform point along x
  J_bE(1, 1) = 1;
  // wz: v = e_z x (p_WE - p_WP) = (-r_y, r_x, 0), w = e_z.
  J_bE.block<3, 1>(0, 2) = Eigen::Vector3d::UnitZ().cross(p_WE - p_WP);
  J_bE(5, 2) = 1;
  return J_bE;
}

Twist6 CompensatedArmTwist(const Twist6& twist_W_desired, const BaseJacobian& J_bE,
                           const Eigen::Vector3d& b_dot_W) noexcept {
  return twist_W_desired - J_bE * b_dot_W;
}

BaseToJoint CompensatingJointMotion(const Jacobian6& J_arm_WE, const BaseJacobian& J_bE,
                                    double pinv_damping) noexcept {
  BaseToJoint dq_db(J_arm_WE.cols(), 3);
  for (int k = 0; k < 3; ++k) {
    dq_db.col(k) = -DampedPseudoInverseTimes(J_arm_WE, Twist6(J_bE.col(k)), pinv_damping);
  }
  return dq_db;
}

Eigen::Vector3d BaseQualityGradient(const Jacobian6& J_arm_WE, const BaseJacobian& J_bE,
                                    const VectorJ& q, const JointLimits& limits,
                                    double pinv_damping) noexcept {
  return QualityGradient(CompensatingJointMotion(J_arm_WE, J_bE, pinv_damping), q, limits);
}

Eigen::Vector3d ZoneDistanceGradient(const ZoneLinkInput& link, const BaseToJoint& dq_db) noexcept {
  // The link point's motion relative to the zone: the arm's compensation, plus for yaw the
  // difference of the two points' rigid motions, e_z x p_link - e_z x p_zone.
  Eigen::Vector3d gradient = (link.n_W.transpose() * link.Jp_link * dq_db).transpose();
  gradient.z() += link.n_W.dot(Eigen::Vector3d::UnitZ().cross(link.p_link_W - link.p_zone_W));
  return gradient;
}

double QualityWeight(double quality, const BaseQualityParams& params) noexcept {
  if (params.mode == QualityMode::kAlways) return 1;
  const double weight = (params.threshold - quality) / params.band;
  if (std::isnan(weight)) return 0;  // a broken F gives no licence to move
  return std::clamp(weight, 0.0, 1.0);
}

Eigen::Vector3d RepellingVelocity(double distance_m, const Eigen::Vector3d& distance_gradient,
                                  const ZoneRepulsionParams& params) noexcept {
  Eigen::Vector2d direction;
  if (!FloorDirection(distance_gradient, &direction)) return Eigen::Vector3d::Zero();
  const double ramp = std::clamp((params.influence_m - distance_m) / params.influence_m, 0.0, 1.0);
  const Eigen::Vector2d v = (params.gain_m_per_s * ramp) * direction;
  return Eigen::Vector3d(v.x(), v.y(), 0);
}

Eigen::Vector3d ObstacleDistanceGradient(const ObstacleInput& obstacle,
                                         const Eigen::Vector3d& p_WP) noexcept {
  const Eigen::Vector3d lever = obstacle.p_platform_W - p_WP;
  return {obstacle.n_W.x(), obstacle.n_W.y(),
          obstacle.n_W.dot(Eigen::Vector3d::UnitZ().cross(lever))};
}

Eigen::Vector3d LimitBaseVelocity(const Eigen::Vector3d& quality_part,
                                  const Eigen::Vector3d& repel_part,
                                  const Eigen::Vector3d& previous_b_dot_W, double dt_s,
                                  const BaseMotionLimits& limits) noexcept {
  // Speed: the repelling part has priority.
  const double max_speed = limits.max_speed_m_per_s;
  const Eigen::Vector2d repel = repel_part.head<2>();
  const Eigen::Vector2d quality = quality_part.head<2>();
  Eigen::Vector2d v;
  const double repel_speed = repel.norm();
  if (repel_speed >= max_speed) {
    v = (max_speed / repel_speed) * repel;
  } else if ((repel + quality).norm() <= max_speed) {
    v = repel + quality;
  } else {
    // |r + alpha q| = max_speed: alpha^2 |q|^2 + 2 alpha r.q + |r|^2 - max^2 = 0, the positive root
    // (|r| < max makes the constant term negative, so exactly one root is positive).
    const double qq = quality.squaredNorm();
    const double rq = repel.dot(quality);
    const double c = repel.squaredNorm() - max_speed * max_speed;
    const double alpha = std::clamp((-rq + std::sqrt(rq * rq - qq * c)) / qq, 0.0, 1.0);
    v = repel + alpha * quality;
  }
  double wz = std::clamp(quality_part.z() + repel_part.z(), -limits.max_yaw_rate_rad_per_s,
                         limits.max_yaw_rate_rad_per_s);

  // Acceleration: the step from the previous command, x-y direction kept.
  const double dt = std::max(dt_s, 0.0);
  Eigen::Vector2d dv = v - previous_b_dot_W.head<2>();
  const double max_dv = limits.max_accel_m_per_s2 * dt;
  const double dv_norm = dv.norm();
  if (dv_norm > max_dv) dv *= max_dv / dv_norm;
  const double max_dwz = limits.max_yaw_accel_rad_per_s2 * dt;
  wz = previous_b_dot_W.z() + std::clamp(wz - previous_b_dot_W.z(), -max_dwz, max_dwz);
  const Eigen::Vector2d v_limited = previous_b_dot_W.head<2>() + dv;
  return Eigen::Vector3d(v_limited.x(), v_limited.y(), wz);
}

namespace {

// One active entry of a repelling field (a zone link, an obstacle) at distance_m with
// distance_gradient = grad_b d: its repelling velocity added to *repel; priority over the quality
// term: its yaw dropped if it would shrink d, and d's floor direction appended to the protected
// ones (directions[*count], then ++*count).
void Repel(double distance_m, const Eigen::Vector3d& distance_gradient,
           const ZoneRepulsionParams& field, Eigen::Vector3d* repel, double* quality_wz,
           Eigen::Vector2d* directions, int* count) noexcept {
  *repel += RepellingVelocity(distance_m, distance_gradient, field);
  if (*quality_wz * distance_gradient.z() < 0) *quality_wz = 0;
  Eigen::Vector2d direction;
  if (FloorDirection(distance_gradient, &direction)) directions[(*count)++] = direction;
}

}  // namespace

BaseCommand ComputeBaseCommand(const BaseLawInput& input, const BaseLawParams& params,
                               const Eigen::Vector3d& previous_b_dot_W, double dt_s) noexcept {
  BaseCommand command;
  const BaseJacobian J_bE = BaseMotionJacobian(input.p_WE, input.p_WP);
  const BaseToJoint dq_db = CompensatingJointMotion(input.J_arm_WE, J_bE, params.pinv_damping);

  // The quality term, eq. (9) ascended through the base.
  command.quality = JointLimitQuality(input.q, params.arm_limits);
  command.quality_gradient = QualityGradient(dq_db, input.q, params.arm_limits);
  command.quality_weight = QualityWeight(command.quality, params.quality);
  const Eigen::Vector3d& gradient = command.quality_gradient;
  const double w = command.quality_weight;
  Eigen::Vector2d quality_xy = (w * params.quality.gain_xy_m2_per_s) * gradient.head<2>();
  double quality_wz = w * params.quality.gain_yaw_rad2_per_s * gradient.z();

  // The critical zone: repel the active links, and remember the directions to protect.
  const int num_links = std::clamp(input.num_links, 0, kMaxZoneLinks);
  std::array<Eigen::Vector2d, kMaxZoneLinks + kMaxObstacles> protected_directions;
  int num_protected = 0;
  command.min_distance_m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < num_links; ++i) {
    const ZoneLinkInput& link = input.links[static_cast<std::size_t>(i)];
    if (std::isnan(link.distance_m)) command.finite = false;
    command.min_distance_m = std::min(command.min_distance_m, link.distance_m);
    if (!(link.distance_m < params.zone.influence_m)) continue;
    ++command.active_links;
    Repel(link.distance_m, ZoneDistanceGradient(link, dq_db), params.zone, &command.repel_W,
          &quality_wz, protected_directions.data(), &num_protected);
  }
  // The obstacles, above the zone: repel the platform from the active ones, and protect their
  // directions from the quality term and from the zone's field alike.
  const int num_obstacles =
      params.obstacles.enabled ? std::clamp(input.num_obstacles, 0, kMaxObstacles) : 0;
  const ZoneRepulsionParams obstacle_field{params.obstacles.influence_m,
                                           params.obstacles.gain_m_per_s};
  const int first_obstacle_direction = num_protected;  // the obstacles' follow the zone's
  command.min_obstacle_distance_m = std::numeric_limits<double>::infinity();
  for (int k = 0; k < num_obstacles; ++k) {
    const ObstacleInput& obstacle = input.obstacles[static_cast<std::size_t>(k)];
    if (std::isnan(obstacle.distance_m)) command.finite = false;
    command.min_obstacle_distance_m = std::min(command.min_obstacle_distance_m, obstacle.distance_m);
    if (!(obstacle.distance_m < obstacle_field.influence_m)) continue;
    ++command.active_obstacles;
    Repel(obstacle.distance_m, ObstacleDistanceGradient(obstacle, input.p_WP), obstacle_field,
          &command.obstacle_repel_W, &quality_wz, protected_directions.data(), &num_protected);
  }
  for (int j = first_obstacle_direction; j < num_protected; ++j) {
    const Eigen::Vector2d& g = protected_directions[static_cast<std::size_t>(j)];
    const double along = command.repel_W.head<2>().dot(g);
    if (along < 0) command.repel_W.head<2>() -= along * g;
  }
  for (int j = 0; j < num_protected; ++j) {
    const Eigen::Vector2d& g = protected_directions[static_cast<std::size_t>(j)];
    const double along = quality_xy.dot(g);
    if (along < 0) quality_xy -= along * g;
  }
  // A later projection can undo an earlier one when two active links pull apart; then the
  // quality term has no room left to move in.
  for (int j = 0; j < num_protected; ++j) {
    if (quality_xy.dot(protected_directions[static_cast<std::size_t>(j)]) <
        -kProjectionSlack_m_per_s) {
      quality_xy.setZero();
      break;
    }
  }
  command.quality_velocity = Eigen::Vector3d(quality_xy.x(), quality_xy.y(), quality_wz);

  // A non-finite value anywhere: brake towards rest within the limits rather than pass it on.
  Eigen::Vector3d quality_part = command.quality_velocity;
  Eigen::Vector3d repel_part = command.repel_W + command.obstacle_repel_W;
  Eigen::Vector3d previous = previous_b_dot_W;
  if (!quality_part.allFinite() || !repel_part.allFinite()) command.finite = false;
  if (!previous.allFinite()) {
    command.finite = false;
    previous.setZero();
  }
  if (!command.finite) {
    quality_part.setZero();
    repel_part.setZero();
  }
  command.b_dot_W = LimitBaseVelocity(quality_part, repel_part, previous, dt_s, params.limits);
  return command;
}

std::string ValidateBaseQualityParams(const BaseQualityParams& params) {
  std::string error = FirstError({
      internal::CheckNonNegative("gain_xy_m2_per_s", params.gain_xy_m2_per_s),
      internal::CheckNonNegative("gain_yaw_rad2_per_s", params.gain_yaw_rad2_per_s),
  });
  if (!error.empty() || params.mode != QualityMode::kNearLimits) return error;
  if (!(std::isfinite(params.threshold) && params.threshold <= 0)) {
    return "threshold must be finite and <= 0, got " + internal::FormatValue(params.threshold);
  }
  return internal::CheckPositive("band", params.band);
}

std::string ValidateZoneRepulsionParams(const ZoneRepulsionParams& params) {
  return FirstError({
      internal::CheckPositive("influence_m", params.influence_m),
      internal::CheckNonNegative("gain_m_per_s", params.gain_m_per_s),
  });
}

std::string ValidateObstacleRepulsionParams(const ObstacleRepulsionParams& params) {
  if (!params.enabled) return "";
  return FirstError({
      internal::CheckPositive("influence_m", params.influence_m),
      internal::CheckNonNegative("gain_m_per_s", params.gain_m_per_s),
  });
}

std::string ValidateBaseMotionLimits(const BaseMotionLimits& limits) {
  return FirstError({
      internal::CheckPositive("max_speed_m_per_s", limits.max_speed_m_per_s),
      internal::CheckPositive("max_yaw_rate_rad_per_s", limits.max_yaw_rate_rad_per_s),
      internal::CheckPositive("max_accel_m_per_s2", limits.max_accel_m_per_s2),
      internal::CheckPositive("max_yaw_accel_rad_per_s2", limits.max_yaw_accel_rad_per_s2),
  });
}

std::string ValidateBaseLawParams(const BaseLawParams& params) {
  const Eigen::Index n = params.arm_limits.lower.size();
  std::string arm_error;
  if (n < 1 || n > kMaxJoints) {
    arm_error = "arm_limits.lower has " + std::to_string(n) + " entries, expected 1 to " +
                std::to_string(kMaxJoints);
  } else {
    // The set-point laws' arm check, with a unit stiffness that always passes: only its limit
    // checks can speak. They name the fields "limits.lower", "limits.upper"; here they are
    // arm_limits.
    arm_error = internal::CheckArm(VectorJ::Ones(n), params.arm_limits);
    for (std::size_t at = arm_error.find("limits."); at != std::string::npos;
         at = arm_error.find("limits.", at + 11)) {
      arm_error.insert(at, "arm_");
    }
  }
  return FirstError({
      Prefixed("quality.", ValidateBaseQualityParams(params.quality)),
      Prefixed("zone.", ValidateZoneRepulsionParams(params.zone)),
      Prefixed("obstacles.", ValidateObstacleRepulsionParams(params.obstacles)),
      Prefixed("limits.", ValidateBaseMotionLimits(params.limits)),
      arm_error,
      internal::CheckNonNegative("pinv_damping", params.pinv_damping),
  });
}

}  // namespace ajar::controller
