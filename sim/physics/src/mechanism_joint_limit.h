#pragma once
// A mechanism's compliant end stops (private to sim/physics/src).
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>

#include "ajar/config/world_spec.h"

namespace ajar::physics::internal {

// A mechanism's end stops. Bullet's own limit adds its row only once the joint has crossed the
// limit, then pushes it back out with a position correction (ERP): a mechanism pressed into its
// stop leaves and re-enters it every ~0.15 s, and each re-entry jolts the grasp (135 N spikes on a
// 60 N limit). These rows exist while the joint is within kSpeculativeGap of a limit or would
// reach it within the step, so nothing bounces. Within that gap a row is already the stop's
// damper (below: F = k d2 + c u2 pushes as soon as c u2 exceeds k (gap - dt u2)), so a fast
// approach is slowed over the last millimetre, as a door's seal or a soft-close damper slows it.
// Both stops give like real ones (felt, rubber, a door's seal, the carcass): a spring of
// kStopStiffness_N_per_m at the handle (the robot's 60 N press it 0.12 mm in). A rigid stop halts
// the mechanism and the arm holding it within one 1 ms step, and their momentum arrives through
// the grasp as one impulse, a figure of the step size rather than of the world: 70 N for the
// default drawer arriving at its open stop at 15 mm/s, 456 N for a drawer that a start guessed
// the wrong way let drop back into its closed stop at 45 mm/s.
// The spring is damped at kStopDampingRatio times critical for the mechanism's own inertia at the
// joint: a held mechanism moves the arm's inertia too, several times its own at the handle, and
// a stop damped for the mechanism alone rings with the arm (300 random mechanisms guessed up to
// 180 degrees off: 54 peaks above 90 N on rigid stops, 23 at 1x critical, 12 at 2x, 7 at 3x,
// 5 at 5x; 42 at 3x with the rows made only in the step that reaches the stop, no damping ahead
// of it).
// A stop at q = 0, the closed pose, that the mechanism's resting load (preload, weight) presses
// it into is set back by load / k, so that the mechanism rests at q = 0 on the stop's compressed
// spring: the closed pose is where it rests (0.1 mm short of the unloaded stop for a 5 kg sash).
// Started on the unloaded stop it would sink in under the hand once a grasp woke it, and the grasp
// would carry the load until the spring did (85 N on the first step of a door with a 60 N m
// preload).
// The row is the implicit spring-damper of the end-of-step penetration d2 = -(gap - dt u2) (u the
// closing speed): F = k d2 + c u2, pushing only. With A the row's inverse effective inertia the
// impulse is lambda = (u1 - k gap / (k dt + c)) / (A + gamma), gamma = 1 / (dt (k dt + c)): in
// Bullet's terms a target velocity -k gap / (k dt + c) and a constraint force mixing gamma (m_cfm
// is stored times the row's jacDiagABInv, as btSequentialImpulseConstraintSolver stores it).
// Solved at the end of the step, it is stable for any k; as k grows it becomes the rigid row.
class MechanismJointLimit : public btMultiBodyJointLimitConstraint {
 public:
  // The stops' stiffness at the handle, N/m; a rotating joint's, in N m/rad, is this times the
  // handle radius squared.
  static constexpr double kStopStiffness_N_per_m = 5e5;
  static constexpr double kStopDampingRatio = 3;
  static constexpr double kMinLeverArm_m = 0.05;  // a handle near the axis: not a softer stop
  static constexpr btScalar kSpeculativeGap = 1e-3;  // rad or m

  /// load_at_zero: the mechanism's generalized load at q = 0 along +q (N or N m: its weight and
  /// spring preload), which a stop at 0 carries at rest.
  MechanismJointLimit(btMultiBody* body, int link, const config::MechanismSpec& spec,
                      double load_at_zero);

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  btScalar stiffness_;  // at the joint
};

}  // namespace ajar::physics::internal
