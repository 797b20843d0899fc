#pragma once
// The parameters of the robot's controllers, as plain structs shaped like the parameter file
// (worlds/README.md; every section but `approach:` and `faults:`): each section once, as the file
// has it. They are read from files by ajar::config (world_file.h); the robot side takes them as
// they are and reads no file. The control laws' own structs (controller/) are made from them in
// one place, law_params.h, which also checks them. Units SI, frames as in
// ajar/controller/types.h.
#include <optional>
#include <string>

#include "ajar/controller/admittance.h"
#include "ajar/controller/constraint_estimator.h"
#include "ajar/controller/direction_search.h"
#include "ajar/controller/force_limit.h"
#include "ajar/controller/mobile_base.h"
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

/// `impedance:`, the torque-controlled arm's joint impedance (joint_layers.h).
struct ImpedanceParams {
  double stiffness_Nm_per_rad = 0;  ///< K_q, the same on every joint (> 0)
  double damping_ratio = 0;         ///< zeta of the impedance law (> 0)
};

/// `null_space:`, the posture term of the set-point laws (controller/null_space_posture.h).
struct NullSpaceParams {
  double gain_per_s = 0;           ///< k_null (>= 0)
  double max_speed_rad_per_s = 0;  ///< the term's largest joint speed (> 0)
};

/// `give_up:`, when the robot gives up (ajar's addition, controller/stall_monitor.h): the hand not
/// moving for time_s with the force at its limit (`blocked`) or the set-point at a joint limit
/// (`at-limit`).
struct GiveUpParams {
  double time_s = 0;    ///< (> 0)
  double travel_m = 0;  ///< a hand displacement beyond this is motion (> 0)
};

/// `joint:`, the gains of eqs. (6)-(7).
struct JointLawParams {
  double kappa_d_N_per_s = 0;  ///< kappa_d (> 0)
  double k_cor_per_s = 0;      ///< k_cor (>= 0)
  /// ajar's addition (controller/joint_setpoint.h); absent from the file: off (eqs. (6)-(7)).
  bool measured_torque = false;
  /// `joint.forearm_clearance`, ajar's addition: the forearm clearance objective the joint law adds
  /// to its null-space posture term (controller/null_space_posture.h). Absent from the file: a
  /// gain of 0, off.
  double clearance_gain_per_s = 0;       ///< k_clear (>= 0)
  double clearance_free_angle_rad = 0;   ///< theta_0 ([0, pi))
  double clearance_turn_radius_m = 0;    ///< r_turn of its speed bound (> 0 with the section)
};

/// `follow:` and `mobile.cartesian:`, the gains of eqs. (4)-(5).
struct CartesianLawParams {
  double nu_d_m_per_s = 0;  ///< nu_d (> 0)
  double k_cor_per_s = 0;   ///< k_cor (>= 0)
};

/// `mobile.tracking:`: the arm tracks the admittance frame C with C's velocity plus gain_per_s
/// times the hand's position error to C, within a Cartesian speed and rate.
struct TrackingParams {
  double gain_per_s = 0;           ///< (>= 0)
  double max_error_m = 0;          ///< C is kept this close to the hand (> 0)
  double max_speed_m_per_s = 0;    ///< the hand's commanded speed, at most (> 0)
  double max_rate_rad_per_s = 0;   ///< the hand's commanded angular rate, at most (> 0)
  ConfigCheck Validate() const;    ///< nothing when usable, else the first problem
};

/// `mobile.base:`, the base law of Sec. 2.3 (controller/mobile_base.h) without what the robot
/// brings (its drives' limits, its arm's joint limits).
struct BaseParams {
  bool enabled = false;  ///< false: the base holds still (the arm alone)
  controller::BaseQualityParams workspace;      ///< eq. (9)'s ascent
  controller::ZoneRepulsionParams repulsion;    ///< the critical zone's field
  controller::ObstacleRepulsionParams obstacles;  ///< absent from the file: disabled
};

/// `mobile:`, the mobile manipulator's controller (Sec. 2.3 and 3.1): admittance from the wrist
/// force/torque sensor around a Cartesian set-point moved by eqs. (4)-(5), and the base law.
struct MobileControllerParams {
  controller::AdmittanceParams admittance;  ///< eq. (3)
  CartesianLawParams cartesian;             ///< eqs. (4)-(5) on p_d
  controller::ForceLimitParams force_limit;  ///< on f_hat = K_p (p_d - p), or the measured force
  /// ajar's addition (not in the paper); absent from the file: off. The force limit acts on the
  /// hand force the wrist sensor measures (the hand's weight removed) instead of the static force
  /// K_p (p_d - p) the set-point commands: the two differ whenever the hand is not at rest in C,
  /// a joint at its limit or the base dragging the hand, for instance.
  bool measured_force = false;
  TrackingParams tracking;
  BaseParams base;
  geometry::BaseZoneParams zone;  ///< the critical zone around the platform
};

/// A controller parameter file (worlds/params/*.yaml), its sections as the file has them. One set
/// serves every world.
struct ControllerParams {
  double pinv_damping = 0;               ///< lambda of every damped pseudo-inverse (>= 0)
  double setpoint_limit_margin_rad = 0;  ///< q_d stays this far inside the joint limits
  controller::ConstraintEstimatorParams estimator;  ///< Sec. 2.1
  ImpedanceParams impedance;
  controller::ForceLimitParams force_limit;  ///< both set-point laws'
  NullSpaceParams null_space;                ///< both set-point laws'
  /// Start-up search of the joint law (ajar's addition; the baseline follows the paper without it).
  controller::DirectionSearchParams startup_search;
  GiveUpParams give_up;
  JointLawParams joint;        ///< eqs. (6)-(7)
  CartesianLawParams follow;   ///< the baseline
  /// The mobile manipulator's section (`mobile:`); required by a world whose robot has a base.
  std::optional<MobileControllerParams> mobile;
};

}  // namespace ajar::robot
