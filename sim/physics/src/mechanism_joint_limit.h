#pragma once
// A mechanism's compliant end stops (private to sim/physics/src).
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>

#include "ajar/config/world_spec.h"

namespace ajar::physics::internal {

// A mechanism's end stops. Bullet's own limit adds its row only once the joint has crossed the
// limit, then pushes it back out with a position correction (ERP): a mechanism pressed into its
// stop leaves and re-enters it every ~0.15 s, and each re-entry jolts the grasp (135 N spikes on a
// 60 N limit). These rows exist while the joint is within kSpeculativeGap of a limit or would
// reach it within the step, so nothing bounces; how each stop gives differs:
// - the closed stop (lower) is rigid: the approach speed is limited to what closes the gap exactly,
//   so the mechanism lands on it and rests. It carries the mechanism's resting load (preload,
//   weight) from the first step; a compliant one would have to start pressed in, away from the
//   closed pose the grasp is planned for. A penetration (from elsewhere) is pushed out at the ERP.
// - the open stop (upper), the one a robot drives a mechanism into, is compliant: a rigid one
//   stops the mechanism and the arm holding it within one 1 ms step, and their momentum becomes an
//   impulse (70 N through the grasp for the default drawer arriving at 15 mm/s, a figure of the
//   step size rather than of the world). Real stops give a little (felt, rubber, the carcass):
//   this one is a spring of kOpenStopStiffness_N_per_m at the handle (the robot's 60 N presses it
//   0.12 mm in), damped critically for the mechanism's own inertia at the joint.
// The compliant row is the implicit spring-damper of the end-of-step penetration
// d2 = -(gap - dt u2) (u the closing speed): F = k d2 + c u2, pushing only. With A the row's
// inverse effective inertia the impulse is lambda = (u1 - k gap / (k dt + c)) / (A + gamma),
// gamma = 1 / (dt (k dt + c)): in Bullet's terms a target velocity -k gap / (k dt + c) and a
// constraint force mixing gamma (m_cfm is stored times the row's jacDiagABInv, as
// btSequentialImpulseConstraintSolver stores it). Solved at the end of the step, it is stable for
// any k; as k grows it becomes the rigid row.
class MechanismJointLimit : public btMultiBodyJointLimitConstraint {
 public:
  // The open stop's stiffness at the handle, N/m; a rotating joint's, in N m/rad, is this times the
  // handle radius squared.
  static constexpr double kOpenStopStiffness_N_per_m = 5e5;
  static constexpr double kMinLeverArm_m = 0.05;  // a handle near the axis: not a softer stop
  static constexpr btScalar kSpeculativeGap = 1e-3;  // rad or m

  MechanismJointLimit(btMultiBody* body, int link, const config::MechanismSpec& spec);

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  btScalar open_stiffness_;  // N/m or N m/rad at the joint
};

}  // namespace ajar::physics::internal
