#pragma once
// Where the parameter file's sections (controller_params.h) become the control laws' structs
// (controller/): the one place a section's value reaches a law. A value the file gives once
// reaches every law that needs it:
//   pinv_damping   -> the joint law's force estimate, the null-space projector, the follow
//                     baseline's and the mobile manipulator's J^#, the base law's compensation;
//   force_limit, null_space -> both set-point laws (the mobile manipulator has its own
//                     mobile.force_limit; it shares null_space, with unit stiffness);
//   startup_search.stall_scale -> the stall monitor too (give_up): the force "at its limit"
//                     means the same to both;
//   impedance      -> the joint impedance layer, K_q on every joint; the set-point laws' K_q.
// ValidateControllerParams() checks the structs the laws are made of, as their constructors will,
// and names a problem by the file's field: the file reader calls it once, so that nothing it
// accepts fails first in an episode.
#include <optional>
#include <string>

#include "ajar/controller/follow_setpoint.h"
#include "ajar/controller/joint_impedance.h"
#include "ajar/controller/joint_setpoint.h"
#include "ajar/controller/stall_monitor.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/controller_params.h"
#include "ajar/robot/robot_spec.h"

namespace ajar::robot {

/// Eqs. (6)-(7): `joint`, with pinv_damping, force_limit and null_space.
controller::JointSetpointParams JointLaw(const ControllerParams& params);
/// The baseline: `follow`, with pinv_damping, force_limit and null_space.
controller::FollowSetpointParams FollowLaw(const ControllerParams& params);
/// The posture term: `null_space` with pinv_damping.
controller::NullSpacePostureParams NullSpaceLaw(const ControllerParams& params);
/// The start-up search `startup_search` of `kind`'s law: the joint law's (and the mobile
/// manipulator's) as the file has it; the baseline follows the paper without one (disabled).
controller::DirectionSearchParams StartupSearchLaw(const ControllerParams& params,
                                                   ControllerKind kind);
/// The stall monitor: `give_up`, with startup_search.stall_scale.
controller::StallMonitorParams GiveUpLaw(const ControllerParams& params);

/// The stiffness K_q a joint impedance applies, explicit in time, at a time step dt: the spring-
/// damper of a joint of inertia m stays stable only while h = sqrt(K / m) dt is below
/// h_lim(zeta) = 2 (sqrt(zeta^2 + 1) - zeta): the step of m x'' = -K x - D x', D = 2 zeta sqrt(K m),
/// as the simulator integrates it (semi-implicit Euler) has the characteristic polynomial
/// z^2 - (2 - 2 zeta h - h^2) z + (1 - 2 zeta h), whose roots leave the unit circle at
/// 4 - 4 zeta h - h^2 = 0 (the other condition, zeta h < 1, is then met); 1.04 at the shipped
/// zeta 0.7. A light link (a bare
/// flange of 1e-3 kg m^2 about its axis) passes it at 1 kHz from about 1000 N m/rad and then
/// diverges in a few steps. So each joint's K is bounded by
///   K_max = (kImpedanceStabilityShare h_lim / dt)^2 m_min,
/// m_min the smallest inertia the joint sees, 1 / (M^-1)_ii, over the zero configuration and
/// kImpedanceInertiaSamples seeded random ones within the limits. The bound is reported
/// (Describe), never applied silently.
struct ImpedanceStiffness {
  controller::VectorJ requested_Nm_per_rad;  ///< the parameter file's K_q (n x 1)
  controller::VectorJ limit_Nm_per_rad;      ///< K_max of each joint (n x 1)
  controller::VectorJ applied_Nm_per_rad;    ///< min(requested, limit) (n x 1)
  controller::VectorJ min_inertia_kg_m2;     ///< m_min of each joint (n x 1)
  /// Whether some joint's requested stiffness is above its limit.
  bool bounded() const;
  /// "" when nothing is bounded; else one line naming each bounded joint of `chain`: "joint
  /// stiffness bounded by the stability limit at 1000 Hz: iiwa_joint_7 2000 -> 608 N m/rad
  /// (1.00e-03 kg m^2)".
  std::string Describe(const geometry::KinematicChain& chain, double time_step_s) const;
};

/// Share of the stability limit h_lim that K_max uses (margin for the coupling between joints
/// and the grasp, which the per-joint analysis leaves out).
inline constexpr double kImpedanceStabilityShare = 0.75;
/// Random configurations the smallest joint inertia is looked for in (besides zero).
inline constexpr int kImpedanceInertiaSamples = 128;

/// The stability limit h_lim(zeta) of ImpedanceStiffness (zeta > 0).
double ImpedanceStabilityLimit(double damping_ratio);

/// ImpedanceStiffness of `chain` under `impedance` at `time_step_s` (> 0).
ImpedanceStiffness ImpedanceStiffnessOf(const ImpedanceParams& impedance,
                                        const geometry::KinematicChain& chain,
                                        double time_step_s);

/// The joint impedance layer of `chain`: `impedance`'s damping ratio, the stiffness `stiffness`
/// applies (ImpedanceStiffnessOf: bounded by the layer's stability limit), the model's effort
/// limits.
controller::JointImpedanceParams ImpedanceLaw(const ControllerParams& params,
                                              const geometry::KinematicChain& chain,
                                              const ImpedanceStiffness& stiffness);

/// The mobile manipulator's eqs. (4)-(5): `mobile.cartesian` with pinv_damping.
controller::CartesianSetpointParams MobileCartesianLaw(const MobileControllerParams& mobile,
                                                       double pinv_damping);
/// The platform's motion limits (the base law's) from its drives (the world file's
/// robot.mobile_base).
controller::BaseMotionLimits BaseMotionLimitsOf(const MobileBaseSpec& base);
/// The base law: `mobile.base` with pinv_damping, the platform's drive limits (the robot's) and
/// the arm's joint limits (its model's).
controller::BaseLawParams BaseLaw(const MobileControllerParams& mobile, double pinv_damping,
                                  const MobileBaseSpec& base,
                                  const controller::JointLimits& arm_limits);

/// The mobile section's own checks, and eq. (3)'s explicit integration at `control_period_s`
/// (when given): it is stable only below AdmittanceStableStepLimit(). Fields are paths within
/// `mobile` ("admittance", "tracking.max_error_m").
ConfigCheck ValidateMobileParams(const MobileControllerParams& mobile,
                                 std::optional<double> control_period_s);

/// Every law `params` make (for any robot: the robot's own limits are checked where they are
/// read), checked as their constructors check them, and the mobile section (ValidateMobileParams,
/// at `control_period_s` when given). A problem's field is the file's ("joint.kappa_d_N_per_s",
/// "pinv_damping", "mobile.admittance"), in the struct's units (rad where the file may say deg).
ConfigCheck ValidateControllerParams(const ControllerParams& params,
                                     std::optional<double> control_period_s = std::nullopt);

}  // namespace ajar::robot
