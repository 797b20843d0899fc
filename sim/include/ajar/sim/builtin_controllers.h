#pragma once
// The paper's controllers as ControllerFactory's (controller_context.h): the joint law of eqs.
// (6)-(7) and the `follow` baseline (setpoint_robot_controller.h) for a torque-controlled arm, the
// Cartesian admittance law of Sec. 2.3 (mobile_robot_controller.h) for the mobile manipulator.
// Episodes make them through the same path as a user's controller.
#include "ajar/sim/config.h"
#include "ajar/sim/controller_context.h"

namespace ajar::sim {

/// The built-in law `kind` with parameter set `params` (copied into the factory). Its make()
/// throws ConfigError when the robot cannot run the law (ControllerMismatch's reasons: the joint
/// laws need a torque-controlled arm; `cartesian` a velocity-controlled arm on a platform with a
/// wrist sensor and params.mobile).
ControllerFactory BuiltinController(ControllerKind kind, const ControllerParams& params);

}  // namespace ajar::sim
