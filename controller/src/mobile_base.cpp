#include "ajar/controller/mobile_base.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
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
  return CompensatingJointMotion(DampedPseudoInverse6(J_arm_WE, pinv_damping), J_bE);
}

BaseToJoint CompensatingJointMotion(const DampedPseudoInverse6& J_arm_pinv,
                                    const BaseJacobian& J_bE) noexcept {
  BaseToJoint dq_db(J_arm_pinv.cols(), 3);
  for (int k = 0; k < 3; ++k) dq_db.col(k) = -J_arm_pinv.Times(Twist6(J_bE.col(k)));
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

// Neither the zone's field (*zone_xy) may push towards the obstacles' protected directions
// (directions[first_obstacle..count)) nor the quality term (*quality_xy) towards any of them: the
// parts along them are removed.
void Protect(const Eigen::Vector2d* directions, int count, int first_obstacle,
             Eigen::Vector2d* zone_xy, Eigen::Vector2d* quality_xy) noexcept {
  for (int j = first_obstacle; j < count; ++j) {
    const double along = zone_xy->dot(directions[j]);
    if (along < 0) *zone_xy -= along * directions[j];
  }
  for (int j = 0; j < count; ++j) {
    const double along = quality_xy->dot(directions[j]);
    if (along < 0) *quality_xy -= along * directions[j];
  }
  // A later projection can undo an earlier one when two active links pull apart; then the
  // quality term has no room left to move in.
  for (int j = 0; j < count; ++j) {
    if (quality_xy->dot(directions[j]) < -kProjectionSlack_m_per_s) {
      quality_xy->setZero();
      return;
    }
  }
}

}  // namespace

BaseCommand ComputeBaseCommand(const BaseLawInput& input, const BaseLawParams& params,
                               const Eigen::Vector3d& previous_b_dot_W, double dt_s) noexcept {
  return ComputeBaseCommand(input, DampedPseudoInverse6(input.J_arm_WE, params.pinv_damping),
                            params, previous_b_dot_W, dt_s);
}

BaseCommand ComputeBaseCommand(const BaseLawInput& input, const DampedPseudoInverse6& J_arm_pinv,
                               const BaseLawParams& params,
                               const Eigen::Vector3d& previous_b_dot_W, double dt_s) noexcept {
  BaseCommand command;
  const BaseJacobian J_bE = BaseMotionJacobian(input.p_WE, input.p_WP);
  const BaseToJoint dq_db = CompensatingJointMotion(J_arm_pinv, J_bE);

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
    if (!params.zone.Active(link.distance_m)) continue;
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
    command.min_obstacle_distance_m =
        std::min(command.min_obstacle_distance_m, obstacle.distance_m);
    if (!obstacle_field.Active(obstacle.distance_m)) continue;
    ++command.active_obstacles;
    Repel(obstacle.distance_m, ObstacleDistanceGradient(obstacle, input.p_WP), obstacle_field,
          &command.obstacle_repel_W, &quality_wz, protected_directions.data(), &num_protected);
  }
  Eigen::Vector2d zone_xy = command.repel_W.head<2>();
  Protect(protected_directions.data(), num_protected, first_obstacle_direction, &zone_xy,
          &quality_xy);
  command.repel_W.head<2>() = zone_xy;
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

ConfigCheck BaseQualityParams::Validate() const {
  if (ConfigCheck problem = FirstProblem({
          CheckNonNegative("gain_xy_m2_per_s", gain_xy_m2_per_s),
          CheckNonNegative("gain_yaw_rad2_per_s", gain_yaw_rad2_per_s),
      }))
    return problem;
  if (mode != QualityMode::kNearLimits) return std::nullopt;
  if (!(std::isfinite(threshold) && threshold <= 0))
    return ConfigProblem{"threshold", FormatValue(threshold), "a finite value <= 0", ""};
  return CheckPositive("band", band);
}

ConfigCheck ZoneRepulsionParams::Validate() const {
  return FirstProblem({
      CheckPositive("influence_m", influence_m),
      CheckNonNegative("gain_m_per_s", gain_m_per_s),
  });
}

ConfigCheck ObstacleRepulsionParams::Validate() const {
  if (!enabled) return std::nullopt;
  return FirstProblem({
      CheckPositive("influence_m", influence_m),
      CheckNonNegative("gain_m_per_s", gain_m_per_s),
  });
}

ConfigCheck BaseMotionLimits::Validate() const {
  return FirstProblem({
      CheckPositive("max_speed_m_per_s", max_speed_m_per_s),
      CheckPositive("max_yaw_rate_rad_per_s", max_yaw_rate_rad_per_s),
      CheckPositive("max_accel_m_per_s2", max_accel_m_per_s2),
      CheckPositive("max_yaw_accel_rad_per_s2", max_yaw_accel_rad_per_s2),
  });
}

ConfigCheck BaseLawParams::Validate() const {
  const Eigen::Index n = arm_limits.lower.size();
  const ConfigCheck arm =
      n < 1 || n > kMaxJoints
          ? ConfigCheck(ConfigProblem{"arm_limits.lower", std::to_string(n) + " entries",
                                      "1 to " + std::to_string(kMaxJoints) + " entries", ""})
          : internal::CheckLimits("arm_limits", arm_limits, n);
  return FirstProblem({
      Within("quality", quality.Validate()),
      Within("zone", zone.Validate()),
      Within("obstacles", obstacles.Validate()),
      Within("limits", limits.Validate()),
      arm,
      CheckNonNegative("pinv_damping", pinv_damping),
  });
}

}  // namespace ajar::controller
