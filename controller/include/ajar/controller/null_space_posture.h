#pragma once
// The null-space posture term of the joint set-point laws (the paper leaves the null space open,
// Sec. 4: "a clean solution for resolving the constraint- and manipulator-null-space has to be
// derived").
//
// A 7-joint arm holding a handle with a point grasp has a 4-dimensional self-motion (elbow and
// wrist) that neither eq. (6) nor eq. (7) steers, and joints drift into their limits. We move the
// set-point along the gradient of eq. (9), restricted to set-point changes that add no static force
// at the hand:
//   u_null = k_null * P w,   P = I - A^T (A A^T)^-1 A,   A = J_p K_q
//   w = n r_min^2 grad F(q),  i.e.  w_i = -(q_i - qbar_i) (r_min / r_i)^2   (unit rad)
// with r_i = q_iM - q_im and r_min the narrowest range: eq. (9)'s gradient, scaled so that the
// narrowest joint is centred at rate k_null.
// No force: a set-point change dq_d adds torque K_q dq_d, and the hand force is
// (J_p J_p^T)^-1 J_p K_q dq_d = (J_p J_p^T)^-1 A dq_d, which P makes zero. P is an orthogonal
// projector, so w^T P w >= 0: the term never lowers F, whatever the stiffness. (The oblique
// K^-1 N K with N = I - J_p^T (J_p J_p^T)^-1 J_p is force-free too but can lower F when K_q is not
// uniform.) With lambda > 0 in (A A^T + lambda^2 I) the force-freedom holds up to O(lambda^2).
//
// ajar's addition, forearm clearance (clearance_gain_per_s; 0, off; the joint law's only): a second
// objective, projected the same way and bounded on its own,
//   u_clear = k_clear P w_clear,   w_clear = -sum_k e_k grad theta_k,
//   e_k = max(theta_k - theta_0, 0)   (unit rad),
// theta_k the angle at the hand E between the way to forearm point k and the direction of motion
// d_hat. It descends sum_k e_k^2 / 2: a point more than theta_0 off d_hat is turned about the held
// hand towards the side the hand moves to. A door's or drawer's panel lies behind its handle across
// d_hat (the handle moves along the panel's normal) and turns with it as the door opens; a forearm
// left where the grasp put it meets the turning panel and pinches the handle between hand and arm,
// a squeeze the joint torques barely see (a bare flange puts the wrist 13 cm from the handle).
// theta_0 leaves a forearm that is already clear alone (a drawer's pull, a crank's arm).
// Its bound is max(max_speed, |v_hand| / r_turn): as fast as the hand's speed turns a panel of
// radius r_turn about its hinge (a door swinging faster than max_speed outruns a forearm held to
// it), and the posture term's gentleness while the hand is at rest (a start). Near a joint limit it
// drives towards, the term fades out (direction kept), so that it never pins a set-point at the
// limit. The caller works out w_clear from its kinematics (ForearmClearanceGradient below).
#include "ajar/controller/config_error.h"
#include "ajar/controller/types.h"

namespace ajar::controller {

struct NullSpacePostureParams {
  double gain_per_s = 0;  ///< k_null (>= 0; 0 switches the term off)
  double pinv_damping = 0;  ///< lambda in the projector's (J_p J_p^T + lambda^2 I)^-1 (>= 0)
  /// Largest joint speed of the term, rad/s (> 0): u_null is scaled down, direction kept, so a start
  /// far from mid-range does not whip the arm (self-motion is force-free only statically).
  double max_speed_rad_per_s = 0;
  /// k_clear, 1/s, of the forearm clearance objective (>= 0; 0, the default, switches it off).
  double clearance_gain_per_s = 0;
  /// theta_0, rad, the angle off d_hat within which a forearm point is left alone ([0, pi)).
  double clearance_free_angle_rad = 0;
  /// r_turn, m, of the clearance's speed bound |v_hand| / r_turn (> 0 with clearance_gain_per_s).
  double clearance_turn_radius_m = 0;
  ConfigCheck Validate() const;  ///< nothing when usable, else the first problem
};

/// u_null (rad/s, n x 1) at configuration q. stiffness: diag(K_q) (n x 1, > 0). w_clear: the
/// forearm clearance gradient (rad, n x 1) and hand_speed_m_per_s the hand's speed |v_WE|, both
/// read only when params.clearance_gain_per_s > 0.
VectorJ NullSpacePostureVelocity(const VectorJ& q, const Jacobian3& J_p, const VectorJ& stiffness,
                                 const JointLimits& limits, const NullSpacePostureParams& params,
                                 const VectorJ& w_clear = VectorJ(),
                                 double hand_speed_m_per_s = 0);

/// One forearm point for ForearmClearanceGradient: where it is and its Jacobian relative to the
/// hand's, J_p(point) - J_p(E) (3 x n, m/rad), both at the measured configuration.
struct ForearmPoint {
  Eigen::Vector3d p_EP_W = Eigen::Vector3d::Zero();  ///< from the hand E to the point P, m, in W
  Jacobian3 J_EP;                                    ///< d p_EP_W / d q
};

/// w_clear = -sum_k max(theta_k - free_angle_rad, 0) grad theta_k with theta_k =
/// angle(p_EP_k, d_hat_W) (rad, n x 1; see above). A point at the hand, a point exactly opposite
/// d_hat (no way round is preferred), or a d_hat of zero length adds nothing.
VectorJ ForearmClearanceGradient(const ForearmPoint* points, int num_points,
                                 const Eigen::Vector3d& d_hat_W, double free_angle_rad,
                                 Eigen::Index num_joints);

}  // namespace ajar::controller
