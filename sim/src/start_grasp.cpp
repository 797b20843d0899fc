#include "ajar/sim/start_grasp.h"

#include "ajar/sim/approach.h"
#include "ajar/sim/world_file.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ajar::sim {
namespace {

// robot.home: one angle per joint, each inside its limits by the approach planner's margin (the
// planning space; kApproachLimitMargin_rad).
void CheckHome(const WorldSpec& world, const geometry::KinematicChain& chain) {
  const std::vector<double>& home = *world.robot.home_rad;
  const int n = chain.num_joints();
  const std::string field = world.path + ": field 'robot.home_deg': ";
  if (static_cast<int>(home.size()) != n)
    throw ConfigError(field + "expected " + std::to_string(n) + " angles for " +
                      world.robot.urdf_path + ", got " + std::to_string(home.size()));
  const double margin = kApproachLimitMargin_rad;
  const auto deg = [](double rad) { return std::to_string(rad * 180.0 / M_PI); };
  for (int i = 0; i < n; ++i) {
    const geometry::ChainJoint& joint = chain.joints()[static_cast<std::size_t>(i)];
    const double q = home[static_cast<std::size_t>(i)];
    if (q < joint.lower + margin || q > joint.upper - margin)
      throw ConfigError(field + "joint " + std::to_string(i + 1) + " ('" + joint.name + "') at " +
                        deg(q) + " deg is not inside its limits [" + deg(joint.lower) + ", " +
                        deg(joint.upper) + "] deg by the planner's margin of " + deg(margin) +
                        " deg");
  }
}

}  // namespace

geometry::KinematicChain LoadRobotChain(const WorldSpec& world) {
  geometry::KinematicChain chain = geometry::KinematicChain::FromUrdfFile(
      world.robot.urdf_path, world.robot.base_link, world.robot.ee_link);
  const int n = chain.num_joints();
  if (static_cast<int>(world.robot.seed_posture_rad.size()) != n)
    throw ConfigError(world.path + ": field 'robot.seed_posture': expected " + std::to_string(n) +
                      " angles for " + world.robot.urdf_path + ", got " +
                      std::to_string(world.robot.seed_posture_rad.size()));
  if (world.robot.home_rad) CheckHome(world, chain);
  return chain;
}

geometry::PlatformModel LoadRobotPlatform(const WorldSpec& world) {
  if (!world.robot.mobile_base)
    throw ConfigError(world.path + ": field 'robot': the robot has no mobile base");
  return geometry::ReadPlatform(world.robot.urdf_path, world.robot.mobile_base->platform_link,
                                world.robot.base_link);
}

geometry::Payload LoadWristSensor(const WorldSpec& world, const geometry::KinematicChain& chain) {
  const std::string& link = world.robot.ft_sensor_link;
  const std::optional<geometry::Payload> payload = chain.PayloadBeyond(link);
  if (!payload || payload->link_index != chain.num_joints())
    throw ConfigError(world.path + ": field 'robot': the wrist sensor link '" + link + "' of " +
                      world.robot.urdf_path + " is not rigidly part of the chain's last link");
  return *payload;
}

geometry::IkTarget StartGraspTarget(const RobotSpec& robot, const Eigen::Vector3d& p_WH) {
  geometry::IkTarget target;
  target.p_WE = p_WH;
  Eigen::Vector3d away = p_WH - robot.X_WB.translation();
  away.z() = 0;
  if (away.norm() > 1e-6) target.direction_W = away.normalized();
  target.axis_E = Eigen::Vector3d::UnitZ();
  return target;
}

geometry::IkOptions StartGraspIkOptions() {
  geometry::IkOptions ik;
  ik.max_iterations = 500;
  ik.position_tolerance_m = 1e-5;
  ik.direction_tolerance_rad = 1e-3;
  ik.damping = 0.05;
  ik.limit_margin_rad = 5.0 * M_PI / 180.0;  // a start outside the limits fires huge impulses
  ik.posture_gain = 0.1;
  return ik;
}

controller::VectorJ StartGraspSeed(const geometry::KinematicChain& chain, const RobotSpec& robot,
                                   const Eigen::Vector3d& p_WH) {
  const int n = chain.num_joints();
  if (static_cast<int>(robot.seed_posture_rad.size()) != n)
    throw std::invalid_argument("StartGraspSeed: expected " + std::to_string(n) +
                                " seed angles, got " + std::to_string(robot.seed_posture_rad.size()));
  controller::VectorJ seed(n);
  for (int i = 0; i < n; ++i) seed[i] = robot.seed_posture_rad[i];
  const geometry::ChainJoint& first = chain.joints()[0];
  if (first.type == geometry::JointType::kRevolute) {
    const Eigen::Vector3d p_BH = robot.X_WB.inverse() * p_WH;
    const Eigen::Vector3d axis_B = first.X_PJ.linear() * first.axis_J;
    if (axis_B.isApprox(Eigen::Vector3d::UnitZ()) && p_BH.head<2>().norm() > 1e-6) {
      const double azimuth = std::atan2(p_BH.y(), p_BH.x());
      seed[0] = std::clamp(seed[0] + azimuth, first.lower, first.upper);
    }
  }
  return seed;
}

std::optional<geometry::IkResult> SolveStartGrasp(const geometry::KinematicChain& chain,
                                                  const RobotSpec& robot,
                                                  const Eigen::Vector3d& p_WH,
                                                  const controller::VectorJ& seed) {
  return geometry::SolveIk(chain, robot.X_WB, StartGraspTarget(robot, p_WH), seed,
                           StartGraspIkOptions());
}

}  // namespace ajar::sim
