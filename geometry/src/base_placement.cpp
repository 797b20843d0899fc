#include "ajar/geometry/base_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "ompl_paths.h"
#include "shape_bounds.h"

namespace ajar::geometry {
namespace {

// The base path's random stream (internal::StreamSeed; PlanRealVectorPath's are 2 to 4 of it).
constexpr std::uint64_t kBasePath = 5;

// Room left for FCL's distance tolerances (1e-6 m and below) when a bound skips a clearance query.
constexpr double kClearanceSlack_m = 1e-3;

std::string Format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void CheckPose(const Eigen::Vector3d& pose_W, const char* what) {
  if (!pose_W.allFinite())
    throw std::invalid_argument(std::string("base placement: ") + what + " is not finite");
}

// The planning coordinates of a planar pose: x, y and the sweep radius times yaw, all metres.
VectorJ ToPlanning(const Eigen::Vector3d& pose_W, double radius_m) {
  VectorJ c(3);
  c << pose_W.x(), pose_W.y(), radius_m * pose_W.z();
  return c;
}
Eigen::Vector3d FromPlanning(const VectorJ& c, double radius_m) {
  return {c[0], c[1], c[2] / radius_m};
}

// The states of the straight segment a -> b (planning coordinates) at `resolution`, both ends
// included; false at the first that fails `valid`.
template <typename Valid>
bool SegmentValid(const VectorJ& a, const VectorJ& b, double resolution, Valid&& valid) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / resolution)));
  for (int k = 0; k <= steps; ++k)
    if (!valid(VectorJ(a + (static_cast<double>(k) / steps) * (b - a)))) return false;
  return true;
}

}  // namespace

double ArmReachBound(const KinematicChain& chain) {
  double bound = chain.X_LE().translation().norm();
  const std::vector<ChainJoint>& joints = chain.joints();
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (i > 0) bound += joints[i].X_PJ.translation().norm();
    if (joints[i].type == JointType::kPrismatic)
      bound += std::max(std::abs(joints[i].lower), std::abs(joints[i].upper));
  }
  return bound;
}

double WrapAngle(double angle_rad) {
  double a = std::remainder(angle_rad, 2 * M_PI);  // in [-pi, pi]
  if (a <= -M_PI) a += 2 * M_PI;
  return a;
}

MovingBaseChecker::MovingBaseChecker(const KinematicChain& chain, const PlatformModel& platform,
                                     const VectorJ& q_carry, const CollisionWorld& world)
    : world_(world) {
  if (q_carry.size() != chain.num_joints() || !q_carry.allFinite())
    throw std::invalid_argument("MovingBaseChecker: q_carry must have " +
                                std::to_string(chain.num_joints()) + " finite entries, got " +
                                std::to_string(q_carry.size()));
  if (platform.shapes.empty())
    throw std::invalid_argument("MovingBaseChecker: the platform '" + platform.name +
                                "' has no collision shape");
  shapes_P_ = platform.shapes;
  KinematicsData data(chain);
  ForwardKinematics(chain, platform.X_PA, q_carry, &data);  // the arm's links in P
  for (const LinkShape& link : ArmCollisionShapes(chain, data)) {
    CollisionShape shape = link.shape;
    shape.X_LS = link.X_WS;  // "W" is P here
    shapes_P_.push_back(shape);
  }
  for (const CollisionShape& shape : shapes_P_) {
    const Eigen::AlignedBox3d box = internal::BoundingBox(shape, shape.X_LS);
    for (const double x : {box.min().x(), box.max().x()})
      for (const double y : {box.min().y(), box.max().y()})
        sweep_radius_m_ = std::max(sweep_radius_m_, std::hypot(x, y));
  }
}

bool MovingBaseChecker::IsValid(const Eigen::Vector3d& pose_W, double clearance_m) const {
  const Eigen::Isometry3d X_WP = PlatformPoseFromPlanar(pose_W);
  for (const CollisionShape& shape : shapes_P_)
    if (world_.Collides(shape, X_WP * shape.X_LS, clearance_m)) return false;
  return true;
}

double MovingBaseChecker::Clearance(const Eigen::Vector3d& pose_W) const {
  return ClearanceBelow(pose_W, std::numeric_limits<double>::infinity());
}

double MovingBaseChecker::ClearanceBelow(const Eigen::Vector3d& pose_W, double below_m) const {
  const Eigen::Isometry3d X_WP = PlatformPoseFromPlanar(pose_W);
  double clearance = std::numeric_limits<double>::infinity();
  for (const CollisionShape& shape : shapes_P_)
    if (const auto d = world_.SignedDistanceBelow(shape, X_WP * shape.X_LS, below_m))
      clearance = std::min(clearance, d->distance_m);
  return clearance;
}

ConfigCheck BasePlacementOptions::Validate() const {
  if (reach_m.empty())
    return ConfigProblem{"reach_m", "an empty list", "at least one distance", ""};
  for (std::size_t i = 0; i < reach_m.size(); ++i)
    if (ConfigCheck problem = CheckPositive("reach_m[" + std::to_string(i) + "]", reach_m[i]))
      return problem;
  if (bearing_rad.empty())
    return ConfigProblem{"bearing_rad", "an empty list", "at least one bearing", ""};
  for (std::size_t i = 0; i < bearing_rad.size(); ++i)
    if (!std::isfinite(bearing_rad[i]))
      return ConfigProblem{"bearing_rad[" + std::to_string(i) + "]", FormatValue(bearing_rad[i]),
                           "a finite bearing", ""};
  return FirstProblem({
      CheckAtLeast("num_azimuths", num_azimuths, 1),
      CheckPositive("clearance_m", clearance_m),
      CheckNonNegative("travel_weight_per_m", travel_weight_per_m),
      CheckAtLeast("max_evaluations", max_evaluations, 1),
      CheckAtLeast("enough_reachable", enough_reachable, 1),
  });
}

std::vector<BaseCandidate> BasePlacementCandidates(const MovingBaseChecker& checker,
                                                   const Eigen::Isometry3d& X_PA,
                                                   const Eigen::Vector3d& p_WH,
                                                   const Eigen::Vector3d& start_pose_W,
                                                   const BasePlacementOptions& options) {
  ThrowIfInvalid("BasePlacementOptions", options.Validate());
  CheckPose(start_pose_W, "the start pose");
  if (!p_WH.allFinite()) throw std::invalid_argument("base placement: the handle is not finite");
  const Eigen::Vector2d p_PA = X_PA.translation().head<2>();
  std::vector<BaseCandidate> candidates;
  for (const double reach : options.reach_m) {
    for (const double bearing : options.bearing_rad) {
      for (int k = 0; k < options.num_azimuths; ++k) {
        const double azimuth = 2 * M_PI * k / options.num_azimuths;
        const Eigen::Vector2d p_WA =
            p_WH.head<2>() + reach * Eigen::Vector2d(std::cos(azimuth), std::sin(azimuth));
        // A looks at the handle along azimuth + pi; the handle is at `bearing` in P.
        const double yaw = WrapAngle(azimuth + M_PI - bearing);
        const Eigen::Vector2d p_WP = p_WA - Eigen::Rotation2Dd(yaw) * p_PA;
        BaseCandidate c;
        c.pose_W = {p_WP.x(), p_WP.y(), yaw};
        if (!checker.IsValid(c.pose_W, options.clearance_m)) continue;
        c.travel_m = (p_WP - start_pose_W.head<2>()).norm() +
                     checker.sweep_radius_m() * std::abs(WrapAngle(yaw - start_pose_W.z()));
        candidates.push_back(c);
      }
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const BaseCandidate& a, const BaseCandidate& b) {
                     return a.travel_m < b.travel_m;
                   });
  return candidates;
}

std::vector<BaseCandidate> PlaceBase(const MovingBaseChecker& checker,
                                     const Eigen::Isometry3d& X_PA, const Eigen::Vector3d& p_WH,
                                     const Eigen::Vector3d& start_pose_W,
                                     const BasePlacementOptions& options, const ReachCheck& reach) {
  const std::vector<BaseCandidate> candidates =
      BasePlacementCandidates(checker, X_PA, p_WH, start_pose_W, options);
  std::vector<BaseCandidate> reachable;
  double best = -std::numeric_limits<double>::infinity();
  int evaluations = 0;
  for (const BaseCandidate& candidate : candidates) {
    // No later candidate travels less, and none has a margin above 1.
    if (1.0 - options.travel_weight_per_m * candidate.travel_m <= best) break;
    if (evaluations++ == options.max_evaluations) break;
    const std::optional<double> margin = reach(candidate.pose_W);
    if (!margin) continue;
    BaseCandidate c = candidate;
    c.limit_margin = *margin;
    c.score = *margin - options.travel_weight_per_m * c.travel_m;
    best = std::max(best, c.score);
    reachable.push_back(c);
    if (static_cast<int>(reachable.size()) == options.enough_reachable) break;
  }
  std::stable_sort(
      reachable.begin(), reachable.end(),
      [](const BaseCandidate& a, const BaseCandidate& b) { return a.score > b.score; });
  return reachable;
}

ConfigCheck BasePathOptions::Validate() const {
  return FirstProblem({
      CheckPositive("clearance_m", clearance_m),
      CheckPositive("resolution_m", resolution_m),
      CheckPositive("margin_m", margin_m),
      CheckPositive("planning_time_s", planning_time_s),
      CheckPositive("planning_iterations", static_cast<double>(planning_iterations)),
      CheckAtLeast("max_simplify_rounds", max_simplify_rounds, 1),
  });
}

BasePath PlanBasePath(const MovingBaseChecker& checker, const Eigen::Vector3d& start_pose_W,
                      const Eigen::Vector3d& goal_pose_W, const BasePathOptions& options) {
  ThrowIfInvalid("BasePathOptions", options.Validate());
  CheckPose(start_pose_W, "the start pose");
  CheckPose(goal_pose_W, "the goal pose");
  BasePath path;
  const double radius = std::max(checker.sweep_radius_m(), 1e-3);
  Eigen::Vector3d goal = goal_pose_W;
  goal.z() = start_pose_W.z() + WrapAngle(goal_pose_W.z() - start_pose_W.z());
  const VectorJ a = ToPlanning(start_pose_W, radius), b = ToPlanning(goal, radius);
  const auto valid = [&](const VectorJ& c) {
    return checker.IsValid(FromPlanning(c, radius), options.clearance_m);
  };
  if (!valid(a)) {
    path.detail = "the platform's start is within " + Format(options.clearance_m) +
                  " m of the world";
    return path;
  }
  if (!valid(b)) {
    path.detail = "the placed base is within " + Format(options.clearance_m) + " m of the world";
    return path;
  }
  std::vector<VectorJ> waypoints;
  const auto path_valid = [&](const std::vector<VectorJ>& p) {
    for (std::size_t k = 0; k + 1 < p.size(); ++k)
      if (!SegmentValid(p[k], p[k + 1], options.resolution_m, valid)) return false;
    return true;
  };
  if (SegmentValid(a, b, options.resolution_m, valid)) {
    waypoints = {a, b};
    path.straight = true;
  } else {
    controller::JointLimits box;
    box.lower = a.cwiseMin(b);
    box.upper = a.cwiseMax(b);
    box.lower.head<2>().array() -= options.margin_m;
    box.upper.head<2>().array() += options.margin_m;
    box.lower[2] -= M_PI * radius;
    box.upper[2] += M_PI * radius;
    const internal::OmplPaths found = internal::PlanRealVectorPath(
        box, valid, a, b, options.resolution_m, options.planning_iterations,
        options.planning_time_s, options.max_simplify_rounds,
        internal::StreamSeed(options.seed, kBasePath));
    if (found.planned.empty()) {
      path.timed_out = found.timed_out;
      path.detail = found.timed_out
                        ? "RRTConnect reached its safety net of " +
                              Format(options.planning_time_s) + " s planning the base's path"
                        : "RRTConnect found no path for the base in " +
                              std::to_string(options.planning_iterations) + " iterations";
      return path;
    }
    if (path_valid(found.simplified)) {
      waypoints = found.simplified;
    } else if (path_valid(found.planned)) {
      waypoints = found.planned;
    } else {
      path.detail = "the base's planned path failed re-validation at " +
                    Format(options.resolution_m) + " m";
      return path;
    }
  }
  path.found = true;
  // The path's clearance, the smallest over its states at resolution_m, is computed exactly only
  // where it could be the smallest. From one state to the next no point of the body moves more
  // than |d xy| + |d yaw| sweep_radius_m, nor does its signed distance to the world change more:
  // a state whose clearance is bounded that way above the smallest found so far cannot be the
  // smallest, and at the others only the world's shapes whose boxes come that near are solved
  // (ClearanceBelow). kClearanceSlack_m leaves room for FCL's tolerances. The same number as at
  // every state, for a fraction of the distance queries.
  path.clearance_m = std::numeric_limits<double>::infinity();
  double lower_bound_m = -std::numeric_limits<double>::infinity();  // at the state before
  Eigen::Vector3d before_W = Eigen::Vector3d::Zero();
  const auto visit = [&](const Eigen::Vector3d& pose_W) {
    lower_bound_m -= (pose_W.head<2>() - before_W.head<2>()).norm() +
                     std::abs(pose_W.z() - before_W.z()) * checker.sweep_radius_m();
    before_W = pose_W;
    const double below_m = path.clearance_m + kClearanceSlack_m;
    if (lower_bound_m > below_m) return;
    const double clearance_m = checker.ClearanceBelow(pose_W, below_m);
    path.clearance_m = std::min(path.clearance_m, clearance_m);
    lower_bound_m = std::min(clearance_m, below_m);  // at or above below_m where not solved
  };
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    path.waypoints_W.push_back(FromPlanning(waypoints[k], radius));
    if (k + 1 == waypoints.size()) break;
    const VectorJ& p = waypoints[k];
    const VectorJ& q = waypoints[k + 1];
    const int steps =
        std::max(1, static_cast<int>(std::ceil((q - p).norm() / options.resolution_m)));
    for (int s = 0; s <= steps; ++s)
      visit(FromPlanning(VectorJ(p + (static_cast<double>(s) / steps) * (q - p)), radius));
  }
  return path;
}

}  // namespace ajar::geometry
