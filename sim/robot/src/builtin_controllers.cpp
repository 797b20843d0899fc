#include "ajar/robot/builtin_controllers.h"

#include "ajar/controller/config_error.h"
#include "ajar/robot/mobile_robot_controller.h"
#include "ajar/robot/setpoint_robot_controller.h"

namespace ajar::robot {

const char* ToString(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::kJoint: return "joint";
    case ControllerKind::kFollow: return "follow";
    case ControllerKind::kCartesian: return "cartesian";
  }
  return "?";
}

std::optional<ControllerKind> ControllerKindFromString(const std::string& name) {
  if (name == "joint") return ControllerKind::kJoint;
  if (name == "follow") return ControllerKind::kFollow;
  if (name == "cartesian") return ControllerKind::kCartesian;
  return std::nullopt;
}

ControllerKind DefaultController(const RobotSpec& robot) {
  return robot.actuation == Actuation::kVelocity ? ControllerKind::kCartesian
                                                 : ControllerKind::kJoint;
}

ControllerFactory BuiltinController(ControllerKind kind, const ControllerParams& params) {
  ControllerFactory factory;
  factory.name = ToString(kind);
  switch (kind) {
    case ControllerKind::kJoint:
    case ControllerKind::kFollow:
      factory.force_limit_N = params.force_limit.limit_N;
      break;
    case ControllerKind::kCartesian:
      if (params.mobile) factory.force_limit_N = params.mobile->force_limit.limit_N;
      break;
  }
  factory.make = [kind,
                  params](const ControllerContext& context) -> std::unique_ptr<RobotController> {
    if (kind == ControllerKind::kCartesian) {
      if (context.platform == nullptr || context.mobile_base == nullptr ||
          context.wrist_sensor == nullptr)
        throw ConfigError("controller 'cartesian' needs a robot on a mobile base with a wrist "
                          "force/torque sensor");
      return std::make_unique<MobileRobotController>(params, context.chain, *context.platform,
                                                     *context.mobile_base, *context.wrist_sensor,
                                                     context.gravity_W, context.control_period_s,
                                                     context.world_model);
    }
    if (context.actuation != Actuation::kTorque)
      throw ConfigError(std::string("controller '") + ToString(kind) +
                        "' needs a torque-controlled robot");
    return std::make_unique<SetpointRobotController>(kind, params, context.chain, context.X_WB,
                                                     context.gravity_W, context.control_period_s);
  };
  return factory;
}

}  // namespace ajar::robot
