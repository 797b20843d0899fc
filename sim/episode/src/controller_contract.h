#pragma once
// The controller contract as the episode enforces it (robot/robot_controller.h,
// robot/controller_context.h): a command that breaks it never reaches the robot, a controller
// whose set-up throws ends the episode. Internal to ajar::sim.
#include <functional>
#include <string>

#include "ajar/robot/robot_controller.h"
#include "ajar/robot/robot_spec.h"

namespace ajar::sim {

/// Why `command` breaks the controller contract for a robot of `actuation` with n joints, or
/// nullptr. Static strings only: it runs every cycle and allocates nothing.
const char* CommandProblem(const robot::RobotCommand& command, robot::Actuation actuation, int n);

/// Runs a set-up step of the controller (`what`: "make" or "Start()"); what it throws is the
/// controller's failure ("" when it did not throw). A ConfigError is thrown on: the robot cannot
/// run this controller at all, unusable input rather than a failed episode.
std::string ControllerFailure(const char* what, const std::function<void()>& step);

}  // namespace ajar::sim
