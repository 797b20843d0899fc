// The episode's controller: which one runs (EpisodeController) and the contract it is held to
// (controller_contract.h).
#include <string>

#include "ajar/controller/config_error.h"
#include "ajar/robot/builtin_controllers.h"
#include "ajar/sim/episode.h"
#include "controller_contract.h"

namespace ajar::sim {

using config::WorldSpec;
using robot::Actuation;
using robot::CommandMode;
using robot::ControllerFactory;
using robot::ControllerKind;
using robot::RobotCommand;
using robot::RobotSpec;
using robot::RobotTakes;

const char* CommandProblem(const RobotCommand& command, Actuation actuation, int n) {
  const controller::VectorJ* joints = nullptr;
  switch (command.mode) {
    case CommandMode::kJointTorque:
      if (!RobotTakes(actuation, command.mode)) return "this robot does not take joint torques";
      if (command.tau_Nm.size() != n) return "joint torque command of the wrong size (tau_Nm)";
      joints = &command.tau_Nm;
      break;
    case CommandMode::kJointSetpoint:
      if (!RobotTakes(actuation, command.mode)) return "this robot does not take joint set-points";
      if (command.q_d_rad.size() != n) return "joint set-point command of the wrong size (q_d_rad)";
      joints = &command.q_d_rad;
      break;
    case CommandMode::kJointVelocity:
      if (!RobotTakes(actuation, command.mode)) return "this robot does not take joint velocities";
      if (command.qdot_rad_per_s.size() != n)
        return "joint velocity command of the wrong size (qdot_rad_per_s)";
      if (!command.base_velocity_W.allFinite()) return "non-finite base velocity command";
      joints = &command.qdot_rad_per_s;
      break;
    default:
      return "unknown command mode";
  }
  if (!joints->allFinite()) return "non-finite joint command";
  return nullptr;
}

std::string ControllerFailure(const char* what, const std::function<void()>& step) {
  try {
    step();
    return "";
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& error) {
    return std::string(what) + " threw: " + error.what();
  } catch (...) {
    return std::string(what) + " threw a non-standard exception";
  }
}

std::string ControllerMismatch(const WorldSpec& world, ControllerKind kind) {
  const RobotSpec& robot = world.robot;
  const bool mobile_ready = robot.actuation == Actuation::kVelocity && robot.mobile_base &&
                            !robot.ft_sensor_link.empty();
  if (kind == ControllerKind::kCartesian && !mobile_ready)
    return "controller 'cartesian' needs a velocity-controlled robot on a mobile base with a wrist "
           "force/torque sensor (model ur5_mobile)";
  if (kind != ControllerKind::kCartesian && robot.actuation != Actuation::kTorque)
    return std::string("controller '") + ToString(kind) +
           "' needs a torque-controlled robot (model lwr4); this robot takes joint velocities: use "
           "'cartesian'";
  if (kind == ControllerKind::kCartesian && !world.params.mobile)
    return "controller 'cartesian' needs the parameter file's 'mobile' section (" +
           world.params_path + ")";
  return "";
}

ControllerFactory EpisodeController(const WorldSpec& world, int mechanism_index,
                                    const EpisodeOptions& options) {
  if (options.custom_controller) {
    const ControllerFactory& custom = *options.custom_controller;
    if (options.controller)
      throw ConfigError(std::string("EpisodeOptions: both the built-in controller '") +
                        ToString(*options.controller) + "' and the custom controller '" +
                        custom.name + "' asked for: give one");
    if (custom.name.empty() || !custom.make)
      throw ConfigError("EpisodeOptions::custom_controller needs a name and a make function");
    return custom;
  }
  const ControllerKind kind =
      options.controller.value_or(robot::DefaultController(world.RobotForTask(mechanism_index)));
  if (const std::string mismatch = ControllerMismatch(world, kind); !mismatch.empty())
    throw ConfigError(world.path + ": " + mismatch);
  return robot::BuiltinController(kind, world.params);
}

}  // namespace ajar::sim
