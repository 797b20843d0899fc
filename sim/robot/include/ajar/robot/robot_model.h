#pragma once
// The robot's own model of itself from its description (robot_spec.h): the kinematic chain, the
// platform of a mobile robot and the wrist sensor's payload, read from its URDF by geometry/. The
// world file's reader (ajar/config/world_file.h) checks the same when it reads the file, naming
// the file and the line; these name the field only.
#include <optional>
#include <string>
#include <vector>

#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/platform.h"
#include "ajar/robot/robot_spec.h"

namespace ajar::robot {

/// Whether `robot` fits its chain: nothing, or the problem at RobotSpec's field
/// ("seed_posture_rad", "home_rad"): seed_posture needs one angle per joint, and home (if any)
/// too, each inside its joint's limits by kStartGraspLimitMargin_rad (the approach plans there).
ConfigCheck ValidateRobotForChain(const RobotSpec& robot, const geometry::KinematicChain& chain);

/// The robot's chain as its URDF and tool describe it: from base_link to ee_link, or to the tool's
/// grasp link. Throws geometry::ModelError (naming the robot's or the tool's file) for a model it
/// cannot use; not checked against the seed and home (LoadRobotChain is).
geometry::KinematicChain ReadRobotChain(const RobotSpec& robot);

/// The link names of the robot's URDF and of its tool's: the links its SRDF may name. Throws
/// geometry::ModelError for a URDF it cannot read.
std::vector<std::string> RobotLinkNames(const RobotSpec& robot);

/// The robot's chain (ReadRobotChain), checked against its seed and home. Throws
/// geometry::ModelError for a URDF it cannot use, ConfigError with ValidateRobotForChain's problem
/// ("field 'robot.home_deg': ...").
geometry::KinematicChain LoadRobotChain(const RobotSpec& robot);

/// The platform of a mobile robot (robot.mobile_base set), from its URDF. Throws
/// geometry::ModelError for a URDF it cannot use, ConfigError for a robot without a mobile base.
geometry::PlatformModel LoadRobotPlatform(const RobotSpec& robot);

/// The wrist sensor's frame and the payload beyond it, for a robot with robot.ft_sensor_link;
/// throws ConfigError if that link is not rigidly part of the chain's last link.
geometry::Payload LoadWristSensor(const RobotSpec& robot, const geometry::KinematicChain& chain);

}  // namespace ajar::robot
