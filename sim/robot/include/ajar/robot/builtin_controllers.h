#pragma once
// The paper's controllers as ControllerFactory's (controller_context.h): the joint law of eqs.
// (6)-(7) and the `follow` baseline (setpoint_robot_controller.h) for a torque-controlled arm, the
// Cartesian admittance law of Sec. 2.3 (mobile_robot_controller.h) for the mobile manipulator.
// Episodes make them through the same path as a user's controller.
#include "ajar/robot/controller_context.h"
#include "ajar/robot/controller_params.h"
#include "ajar/robot/robot_spec.h"

namespace ajar::robot {

/// The built-in law `kind` with parameter set `params` (copied into the factory). Its make()
/// throws ConfigError when the robot cannot run the law (ControllerMismatch's reasons: the joint
/// laws need a torque-controlled arm; `cartesian` a velocity-controlled arm on a platform with a
/// wrist sensor and params.mobile).
ControllerFactory BuiltinController(ControllerKind kind, const ControllerParams& params);

/// The law a robot runs when none is asked for: `joint` for a torque-controlled arm, `cartesian`
/// for a velocity-controlled one (the admittance-controlled mobile manipulator).
ControllerKind DefaultController(const RobotSpec& robot);

}  // namespace ajar::robot
