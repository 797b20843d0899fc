#include "ajar/robot/robot_model.h"

#include <cmath>
#include <string>
#include <vector>

#include "ajar/controller/config_error.h"
#include "ajar/geometry/self_collision.h"
#include "ajar/robot/start_grasp.h"

namespace ajar::robot {

ConfigCheck ValidateRobotForChain(const RobotSpec& robot, const geometry::KinematicChain& chain) {
  const int n = chain.num_joints();
  const auto angles = [&](const char* field, std::size_t count) {
    const std::string expected = std::to_string(n) + " angles for " + robot.urdf_path;
    return ConfigProblem{field, std::to_string(count) + " angles", expected,
                         "expected " + expected + ", got " + std::to_string(count)};
  };
  if (static_cast<int>(robot.seed_posture_rad.size()) != n)
    return angles("seed_posture_rad", robot.seed_posture_rad.size());
  if (!robot.home_rad) return std::nullopt;
  const std::vector<double>& home = *robot.home_rad;
  if (static_cast<int>(home.size()) != n) return angles("home_rad", home.size());
  const double margin = kStartGraspLimitMargin_rad;
  const auto deg = [](double rad) { return std::to_string(rad * 180.0 / M_PI); };
  for (int i = 0; i < n; ++i) {
    const geometry::ChainJoint& joint = chain.joints()[static_cast<std::size_t>(i)];
    const double q = home[static_cast<std::size_t>(i)];
    if (q < joint.lower + margin || q > joint.upper - margin) {
      const std::string inside = "inside its limits [" + deg(joint.lower) + ", " +
                                 deg(joint.upper) + "] deg by the planner's margin of " +
                                 deg(margin) + " deg";
      return ConfigProblem{"home_rad[" + std::to_string(i) + "]", deg(q) + " deg", inside,
                           "joint " + std::to_string(i + 1) + " ('" + joint.name + "') at " +
                               deg(q) + " deg is not " + inside};
    }
  }
  return std::nullopt;
}

ConfigCheck JointServoSpec::Validate() const {
  return FirstProblem({
      CheckPositive("bandwidth_hz", bandwidth_hz),
      CheckPositive("damping_ratio", damping_ratio),
      CheckPositive("max_tracking_error_rad", max_tracking_error_rad),
  });
}

geometry::KinematicChain ReadRobotChain(const RobotSpec& robot) {
  if (!robot.tool)
    return geometry::KinematicChain::FromUrdfFile(robot.urdf_path, robot.base_link, robot.ee_link);
  return geometry::KinematicChain::FromUrdfFileWithTool(robot.urdf_path, robot.base_link,
                                                        robot.tool->mount_link, robot.tool->mount);
}

std::vector<std::string> RobotLinkNames(const RobotSpec& robot) {
  std::vector<std::string> links = geometry::UrdfLinkNames(robot.urdf_path);
  if (robot.tool) {
    const std::vector<std::string> tool = geometry::UrdfLinkNames(robot.tool->mount.urdf_path);
    links.insert(links.end(), tool.begin(), tool.end());
  }
  return links;
}

geometry::KinematicChain LoadRobotChain(const RobotSpec& robot) {
  geometry::KinematicChain chain = ReadRobotChain(robot);
  // The world file writes angles with their unit; a description made in code names it _deg.
  if (ConfigCheck problem = ValidateRobotForChain(robot, chain)) {
    problem->field = "robot." + problem->field.replace(problem->field.find("_rad"), 4, "_deg");
    throw ConfigError("", 0, *problem);
  }
  return chain;
}

geometry::PlatformModel LoadRobotPlatform(const RobotSpec& robot) {
  if (!robot.mobile_base) throw ConfigError("field 'robot': the robot has no mobile base");
  return geometry::ReadPlatform(robot.urdf_path, robot.mobile_base->platform_link, robot.base_link);
}

geometry::Payload LoadWristSensor(const RobotSpec& robot, const geometry::KinematicChain& chain) {
  const std::string& link = robot.ft_sensor_link;
  const std::optional<geometry::Payload> payload = chain.PayloadBeyond(link);
  if (!payload || payload->link_index != chain.num_joints())
    throw ConfigError("field 'robot': the wrist sensor link '" + link + "' of " + robot.urdf_path +
                      " is not rigidly part of the chain's last link");
  return *payload;
}

}  // namespace ajar::robot
