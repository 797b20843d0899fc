#pragma once
// The parameters of the robot's controllers, as plain structs: the built-in set-point laws of the
// paper and the robot's joint impedance (a parameter file's sections but `approach:` and `faults:`,
// worlds/README.md). They are read from files by ajar::config (world_file.h); the robot side takes
// them as they are and reads no file. Units SI, frames as in ajar/controller/types.h.
#include <optional>
#include <string>

#include "ajar/controller/admittance.h"
#include "ajar/controller/cartesian_setpoint.h"
#include "ajar/controller/constraint_estimator.h"
#include "ajar/controller/direction_search.h"
#include "ajar/controller/follow_setpoint.h"
#include "ajar/controller/joint_setpoint.h"
#include "ajar/controller/mobile_base.h"
#include "ajar/controller/stall_monitor.h"
#include "ajar/geometry/base_zone.h"

namespace ajar::robot {

/// Which set-point law drives the arm.
enum class ControllerKind {
  kJoint,   ///< eqs. (6)-(7), the paper's joint-compliance law
  kFollow,  ///< the baseline: Cartesian set-point along the estimate, q_d by IK (Jain & Kemp)
  kCartesian,  ///< eqs. (4)-(5) on an admittance-controlled arm's p_d (the mobile manipulator)
};
const char* ToString(ControllerKind kind);
std::optional<ControllerKind> ControllerKindFromString(const std::string& name);

/// The mobile manipulator's controller (Sec. 2.3 and 3.1): admittance from the wrist force/torque
/// sensor around a Cartesian set-point moved by eqs. (4)-(5), and the base law of Sec. 2.3.
struct MobileControllerParams {
  controller::AdmittanceParams admittance;             ///< eq. (3)
  controller::CartesianSetpointParams cartesian;       ///< eqs. (4)-(5) on p_d
  controller::ForceLimitParams force_limit;            ///< on f_hat = K_p (p_d - p)
  /// The arm tracks the admittance frame C: its translational command is C's velocity plus this
  /// gain times the hand's position error to C (1/s).
  double tracking_gain_per_s = 0;
  double max_tracking_error_m = 0;  ///< C is kept this close to the hand (> 0)
  double max_speed_m_per_s = 0;     ///< the hand's commanded speed, at most (> 0)
  double max_rate_rad_per_s = 0;    ///< the hand's commanded angular rate, at most (> 0)
  bool base_enabled = false;  ///< false: the base holds still (the arm alone)
  controller::BaseLawParams base;                      ///< Sec. 2.3: eq. (9) gradient + zone field
  geometry::BaseZoneParams zone;                       ///< the critical zone around the platform
};

/// The controller parameter set (worlds/params/*.yaml). One set serves every world.
struct ControllerParams {
  controller::ConstraintEstimatorParams estimator;
  controller::JointSetpointParams joint;    ///< eqs. (6)-(7)
  controller::FollowSetpointParams follow;  ///< baseline
  double stiffness_Nm_per_rad = 0;          ///< K_q, the same on every joint
  double damping_ratio = 0;                 ///< zeta of the impedance law
  double setpoint_limit_margin_rad = 0;     ///< q_d stays this far inside the joint limits
  /// Start-up search of the joint law (ajar's addition; the baseline follows the paper without it).
  controller::DirectionSearchParams startup_search;
  /// When the robot gives up (ajar's addition): the hand not moving for give_up.time_s with the
  /// force at its limit (`blocked`) or the set-point at a joint limit (`at-limit`). Its
  /// stall_scale is startup_search's.
  controller::StallMonitorParams give_up;
  /// The mobile manipulator's section (`mobile:`); required by a world whose robot has a base.
  std::optional<MobileControllerParams> mobile;
};

}  // namespace ajar::robot
