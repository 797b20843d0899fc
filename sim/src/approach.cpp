#include "ajar/sim/approach.h"

#include <cmath>
#include <string>

#include "ajar/sim/start_grasp.h"
#include "ajar/sim/world_file.h"

namespace ajar::sim {

geometry::ApproachOptions StartApproachOptions(const ApproachParams& params, std::uint64_t seed) {
  geometry::ApproachOptions o;
  o.standoff_m = params.standoff_m;
  o.world_clearance_m = params.world_clearance_m;
  o.self_clearance_m = params.self_clearance_m;
  o.grasp_clearance_m = params.grasp_clearance_m;
  o.limit_margin_rad = kApproachLimitMargin_rad;
  o.motion_resolution_rad = params.motion_resolution_rad;
  o.planning_time_s = params.planning_time_s;
  o.num_random_ik_seeds = 4;
  o.line_step_m = 0.01;
  o.line_tolerance_m = 0.005;
  o.max_simplify_rounds = 10;
  o.speed_fraction = params.speed_fraction;
  o.max_acceleration_rad_per_s2 = params.max_acceleration_rad_per_s2;
  o.ik = StartGraspIkOptions();
  o.seed = static_cast<std::uint32_t>(seed) ^ static_cast<std::uint32_t>(seed >> 32);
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
  geometry::ApproachRequest request;
  request.q_start = q_start;
  request.grasp = StartGraspTarget(world.robot, mechanism.p_WH);
  if (!request.grasp.direction_W)
    throw ConfigError(world.path + ": mechanism '" + mechanism.name +
                      "': its handle stands straight above or below the robot's base, so there "
                      "is no direction to approach it from");
  request.ik_seeds = {StartGraspSeed(chain, world.robot, mechanism.p_WH), q_start};
  const std::optional<int> target = model.FindObject("mechanism/" + mechanism.name);
  if (!target)
    throw ConfigError(world.path + ": mechanism '" + mechanism.name +
                      "' is not in the robot's collision model");
  request.target_object = *target;
  return request;
}

}  // namespace ajar::sim
