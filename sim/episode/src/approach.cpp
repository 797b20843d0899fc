#include "ajar/sim/approach.h"

#include <chrono>
#include <cmath>
#include <string>

#include "ajar/config/world_file.h"
#include "ajar/robot/start_grasp.h"

namespace ajar::sim {

using config::ApproachParams;
using config::MechanismSpec;
using config::WorldSpec;
using robot::MobileBaseSpec;
using robot::MobileControllerParams;
using robot::RobotSpec;
using robot::StartGraspIkOptions;
using robot::StartGraspSeed;
using robot::StartGraspTarget;

geometry::ApproachOptions WorldApproachOptions(const WorldSpec& world, std::uint64_t seed) {
  geometry::ApproachOptions options = StartApproachOptions(WorldApproachParams(world), seed);
  options.self_filter = world.robot.self_collision.get();
  return options;
}

std::uint32_t PlannerSeed(std::uint64_t seed) {
  return static_cast<std::uint32_t>(seed) ^ static_cast<std::uint32_t>(seed >> 32);
}

geometry::ApproachOptions StartApproachOptions(const ApproachParams& params, std::uint64_t seed) {
  geometry::ApproachOptions o;
  o.standoff_m = params.standoff_m;
  o.world_clearance_m = params.world_clearance_m;
  o.self_clearance_m = params.self_clearance_m;
  o.grasp_clearance_m = params.grasp_clearance_m;
  o.limit_margin_rad = kApproachLimitMargin_rad;
  o.motion_resolution_rad = params.motion_resolution_rad;
  o.planning_iterations = static_cast<std::uint64_t>(params.planning_iterations);
  o.planning_time_s = params.planning_time_s;
  o.num_random_ik_seeds = 4;
  o.line_step_m = 0.01;
  o.line_tolerance_m = 0.005;
  o.max_simplify_rounds = 10;
  o.speed_fraction = params.speed_fraction;
  o.max_acceleration_rad_per_s2 = params.max_acceleration_rad_per_s2;
  o.ik = StartGraspIkOptions();
  o.seed = PlannerSeed(seed);
  return o;
}

const ApproachParams& WorldApproachParams(const WorldSpec& world) {
  if (!world.params.approach)
    throw ConfigError(world.params_path + ": field 'approach': missing (an episode that starts "
                                          "from home needs it)");
  return *world.params.approach;
}

controller::VectorJ RobotHome(const WorldSpec& world) {
  if (!world.robot.home_rad)
    throw ConfigError(world.path + ": field 'robot.home_deg': missing (an episode that starts "
                                   "from home needs the robot's home configuration)");
  const std::vector<double>& home = *world.robot.home_rad;
  controller::VectorJ q(static_cast<Eigen::Index>(home.size()));
  for (std::size_t i = 0; i < home.size(); ++i) q[static_cast<Eigen::Index>(i)] = home[i];
  return q;
}

geometry::ApproachRequest StartApproachRequest(const WorldSpec& world,
                                               const geometry::KinematicChain& chain,
                                               const geometry::CollisionWorld& model,
                                               const MechanismSpec& mechanism,
                                               const controller::VectorJ& q_start) {
  return StartApproachRequest(world, world.robot, chain, model, mechanism, q_start);
}

geometry::ApproachRequest StartApproachRequest(const WorldSpec& world, const RobotSpec& robot,
                                               const geometry::KinematicChain& chain,
                                               const geometry::CollisionWorld& model,
                                               const MechanismSpec& mechanism,
                                               const controller::VectorJ& q_start) {
  geometry::ApproachRequest request;
  request.q_start = q_start;
  request.grasp = StartGraspTarget(robot, mechanism.p_WH);
  if (!request.grasp.direction_W)
    throw ConfigError(world.path + ": mechanism '" + mechanism.name +
                      "': its handle stands straight above or below the robot's base, so there "
                      "is no direction to approach it from");
  request.ik_seeds = {StartGraspSeed(chain, robot, mechanism.p_WH), q_start};
  const std::optional<int> target = model.FindObject("mechanism/" + mechanism.name);
  if (!target)
    throw ConfigError(world.path + ": mechanism '" + mechanism.name +
                      "' is not in the robot's collision model");
  request.target_object = *target;
  return request;
}

namespace {

// The mobile robot at planar pose pose_W: its RobotSpec with the arm's base there.
RobotSpec RobotAt(const RobotSpec& robot, const Eigen::Vector3d& pose_W) {
  RobotSpec r = robot;
  r.mobile_base->X_WP = geometry::PlatformPoseFromPlanar(pose_W);
  r.X_WB = r.mobile_base->X_WP * r.mobile_base->X_PA;
  return r;
}

const MobileControllerParams& WorldMobileParams(const WorldSpec& world) {
  if (!world.robot.mobile_base)
    throw ConfigError(world.path + ": field 'robot': the robot has no mobile base to place");
  if (!world.params.mobile)
    throw ConfigError(world.params_path + ": field 'mobile': missing (the approach of a mobile "
                                          "robot keeps the arm out of its critical zone, "
                                          "mobile.zone)");
  return *world.params.mobile;
}

double Milliseconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
      .count();
}

}  // namespace

geometry::BasePlacementOptions StartBasePlacementOptions() {
  geometry::BasePlacementOptions o;
  o.reach_m = {0.5, 0.6, 0.7};
  const double deg = M_PI / 180.0;
  o.bearing_rad = {0.0, 20 * deg, -20 * deg, 40 * deg, -40 * deg};
  o.num_azimuths = 24;
  o.clearance_m = 0.05;
  o.travel_weight_per_m = 0.1;
  o.max_evaluations = 60;
  o.enough_reachable = 5;
  return o;
}

geometry::BasePathOptions StartBasePathOptions(const ApproachParams& params, std::uint64_t seed) {
  geometry::BasePathOptions o;
  o.clearance_m = 0.05;
  o.resolution_m = 0.01;
  o.margin_m = 1.0;
  o.planning_iterations = static_cast<std::uint64_t>(params.planning_iterations);
  o.planning_time_s = params.planning_time_s;
  o.max_simplify_rounds = 10;
  o.seed = PlannerSeed(seed);
  return o;
}

Eigen::Vector3d PlanarPose(const Eigen::Isometry3d& X_WP) {
  const Eigen::Matrix3d& R = X_WP.linear();
  return {X_WP.translation().x(), X_WP.translation().y(), std::atan2(R(1, 0), R(0, 0))};
}

geometry::CollisionWorld WorldWithZone(const geometry::CollisionWorld& model,
                                       const geometry::BaseZone& zone,
                                       const Eigen::Vector3d& pose_W, int* zone_object) {
  geometry::CollisionWorld copy = model.Clone();
  const Eigen::Isometry3d X_WP = geometry::PlatformPoseFromPlanar(pose_W);
  for (const geometry::CollisionShape& zone_P : zone.zone_shapes_P()) {
    const int shape = copy.AddShape("robot/critical_zone", zone_P, X_WP * zone_P.X_LS);
    *zone_object = copy.shape(shape).object_index;
  }
  return copy;
}

geometry::ApproachRequest MobileApproachRequest(const WorldSpec& world,
                                                const geometry::KinematicChain& chain,
                                                const geometry::CollisionWorld& model_with_zone,
                                                int zone_object, const MechanismSpec& mechanism,
                                                const Eigen::Vector3d& pose_W,
                                                const controller::VectorJ& q_start) {
  geometry::ApproachRequest request = StartApproachRequest(
      world, RobotAt(world.robot, pose_W), chain, model_with_zone, mechanism, q_start);
  request.carried_objects = {{zone_object, WorldMobileParams(world).zone.first_link}};
  return request;
}

BasePlan PlanBase(const WorldSpec& world, const geometry::KinematicChain& chain,
                  const geometry::PlatformModel& platform, const geometry::CollisionWorld& model,
                  const MechanismSpec& mechanism, const controller::VectorJ& q_home,
                  std::uint64_t seed) {
  const auto started = std::chrono::steady_clock::now();
  const MobileControllerParams& mobile = WorldMobileParams(world);
  const ApproachParams& params = WorldApproachParams(world);
  // The placement's arm check tries the caller's IK seeds only (the start grasp's seed at that
  // base, and home): the arm's plan from the chosen base adds the random ones.
  geometry::ApproachOptions arm_options = WorldApproachOptions(world, seed);
  arm_options.num_random_ik_seeds = 0;
  const double reach_bound_m = geometry::ArmReachBound(chain);
  const geometry::BaseZone zone(chain, platform, mobile.zone);
  const geometry::MovingBaseChecker moving(chain, platform, q_home, model);
  const Eigen::Vector3d start_W = PlanarPose(world.robot.mobile_base->X_WP);

  // The arm's shapes and self pairs, chosen once for every candidate's checker.
  const geometry::CollisionWorld no_world;
  const geometry::ArmCollisionChecker arm(
      chain, Eigen::Isometry3d::Identity(), no_world, arm_options.self_clearance_m,
      arm_options.self_filter ? *arm_options.self_filter : geometry::SelfCollisionFilter());

  // The arm's check at a candidate: a pre-grasp with its grasp line, clear of the world and of
  // the zone, and the home posture (where the transit starts) clear of the zone too.
  const geometry::ReachCheck reach = [&](const Eigen::Vector3d& pose_W) -> std::optional<double> {
    const Eigen::Isometry3d X_WB = geometry::PlatformPoseFromPlanar(pose_W) * platform.X_PA;
    if ((mechanism.p_WH - X_WB * chain.joints().front().X_PJ.translation()).norm() > reach_bound_m)
      return std::nullopt;
    int zone_object = -1;
    const geometry::CollisionWorld here = WorldWithZone(model, zone, pose_W, &zone_object);
    const geometry::ApproachRequest request =
        MobileApproachRequest(world, chain, here, zone_object, mechanism, pose_W, q_home);
    geometry::ArmCollisionChecker checker(arm, X_WB, here);
    checker.CheckObjectFromLink(zone_object, mobile.zone.first_link);
    if (!checker.IsValid(q_home, {arm_options.world_clearance_m, arm_options.self_clearance_m, -1}))
      return std::nullopt;
    const std::optional<geometry::PreGrasp> pregrasp =
        geometry::PreGraspIk(chain, X_WB, &checker, request, arm_options);
    if (!pregrasp) return std::nullopt;
    return pregrasp->limit_margin;
  };
  BasePlan plan;
  const std::vector<geometry::BaseCandidate> placements = geometry::PlaceBase(
      moving, platform.X_PA, mechanism.p_WH, start_W, StartBasePlacementOptions(), reach);
  if (placements.empty()) {
    plan.status = geometry::ApproachStatus::kNoIk;
    plan.detail = "no base pose from which the arm reaches the handle";
    plan.plan_time_ms = Milliseconds(started);
    return plan;
  }
  // The best placement the base can drive to; a few runners-up if it cannot.
  constexpr std::size_t kMaxPathTries = 3;
  const geometry::BasePathOptions path_options = StartBasePathOptions(params, seed);
  for (std::size_t k = 0; k < std::min(kMaxPathTries, placements.size()); ++k) {
    const geometry::BasePath path =
        geometry::PlanBasePath(moving, start_W, placements[k].pose_W, path_options);
    if (!path.found) {
      plan.detail = path.detail;
      if (path.timed_out) plan.status = geometry::ApproachStatus::kPlanTimeout;
      continue;
    }
    const MobileBaseSpec& base = *world.robot.mobile_base;
    const double f = params.speed_fraction;
    controller::VectorJ speed(3), acceleration(3);
    speed << f * base.max_speed_m_per_s / M_SQRT2, f * base.max_speed_m_per_s / M_SQRT2,
        f * base.max_yaw_rate_rad_per_s;
    acceleration << base.max_accel_m_per_s2 / M_SQRT2, base.max_accel_m_per_s2 / M_SQRT2,
        base.max_yaw_accel_rad_per_s2;
    std::vector<controller::VectorJ> waypoints;
    for (const Eigen::Vector3d& pose : path.waypoints_W) waypoints.emplace_back(pose);
    plan.trajectory = geometry::JointTrajectory::RestToRest(waypoints, speed, acceleration);
    plan.placement = placements[k];
    plan.clearance_m = path.clearance_m;
    plan.status = geometry::ApproachStatus::kSolved;
    plan.detail.clear();
    break;
  }
  plan.plan_time_ms = Milliseconds(started);
  return plan;
}

geometry::ApproachPlan PlanMobileArm(const WorldSpec& world, const geometry::KinematicChain& chain,
                                     const geometry::PlatformModel& platform,
                                     const geometry::CollisionWorld& model,
                                     const MechanismSpec& mechanism, const Eigen::Vector3d& pose_W,
                                     const controller::VectorJ& q_start, std::uint64_t seed) {
  const geometry::BaseZone zone(chain, platform, WorldMobileParams(world).zone);
  int zone_object = -1;
  const geometry::CollisionWorld here = WorldWithZone(model, zone, pose_W, &zone_object);
  return geometry::PlanApproach(
      chain, geometry::PlatformPoseFromPlanar(pose_W) * platform.X_PA, here,
      MobileApproachRequest(world, chain, here, zone_object, mechanism, pose_W, q_start),
      WorldApproachOptions(world, seed));
}

}  // namespace ajar::sim
