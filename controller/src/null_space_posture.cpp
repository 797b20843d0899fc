#include "ajar/controller/null_space_posture.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace ajar::controller {
namespace {

// Within this of a joint limit the forearm clearance slows down, and it stops this short of one
// (rad): beyond the set-point's own margin (2 deg shipped), so that the clearance never pins it.
constexpr double kClearanceSlowDownRad = 0.2;
constexpr double kClearanceStopRad = 0.07;

}  // namespace

VectorJ NullSpacePostureVelocity(const VectorJ& q, const Jacobian3& J_p, const VectorJ& stiffness,
                                 const JointLimits& limits, const NullSpacePostureParams& params,
                                 const VectorJ& w_clear, double hand_speed_m_per_s) {
  const Eigen::Index n = q.size();
  VectorJ u_null = VectorJ::Zero(n);
  const bool clearance = params.clearance_gain_per_s > 0 && w_clear.size() == n;
  if ((params.gain_per_s == 0 && !clearance) || n == 0) return u_null;

  const VectorJ range = limits.upper - limits.lower;
  const double range_min = range.minCoeff();
  // w_i = -(q_i - qbar_i) (r_min / r_i)^2 = n r_min^2 dF/dq_i (eq. 9).
  VectorJ w(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double middle = 0.5 * (limits.upper(i) + limits.lower(i));
    const double ratio = range_min / range(i);
    w(i) = -(q(i) - middle) * ratio * ratio;
  }
  // Orthogonal projection of w onto the set-point changes that add no static hand force,
  // null(J_p K): P w = w - A^T (A A^T + lambda^2 I)^-1 A w with A = J_p K. Being an orthogonal
  // projector, P keeps w^T P w >= 0, so the term never descends eq. (9).
  Jacobian3 A = J_p * stiffness.asDiagonal();
  Eigen::Matrix3d AAt;
  AAt.noalias() = A * A.transpose();
  AAt.diagonal().array() += params.pinv_damping * params.pinv_damping;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(AAt);
  const auto project = [&A, &ldlt](const VectorJ& v) {
    Eigen::Vector3d Av;
    Av.noalias() = A * v;
    const Eigen::Vector3d y = ldlt.solve(Av);
    VectorJ projected = v;
    projected.noalias() -= A.transpose() * y;
    return projected;
  };
  const auto bound = [](VectorJ* u, double max_speed) {
    const double fastest = u->cwiseAbs().maxCoeff();
    if (fastest > max_speed) *u *= max_speed / fastest;
  };

  if (params.gain_per_s > 0) {
    u_null = params.gain_per_s * project(w);
    bound(&u_null, params.max_speed_rad_per_s);
  }
  if (clearance) {
    VectorJ u_clear = params.clearance_gain_per_s * project(w_clear);
    bound(&u_clear, std::max(params.max_speed_rad_per_s,
                             hand_speed_m_per_s / params.clearance_turn_radius_m));
    // Eq. (9)'s pull is weak near a limit and the clearance may drive a joint into it, where the
    // pinned set-point ends the episode at-limit. The whole term (its direction kept, so still
    // force-free) fades out as a joint it moves towards its limit comes within kSlowDown of it,
    // and stops kStop short.
    double scale = 1;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double room = u_clear(i) > 0 ? limits.upper(i) - q(i) : q(i) - limits.lower(i);
      if (u_clear(i) != 0 && room < kClearanceSlowDownRad) {
        scale = std::min(scale, std::max(room - kClearanceStopRad, 0.0) /
                                    (kClearanceSlowDownRad - kClearanceStopRad));
      }
    }
    u_null.noalias() += scale * u_clear;
  }
  return u_null;
}

VectorJ ForearmClearanceGradient(const ForearmPoint* points, int num_points,
                                 const Eigen::Vector3d& d_hat_W, double free_angle_rad,
                                 Eigen::Index num_joints) {
  VectorJ w = VectorJ::Zero(num_joints);
  const double d_norm = d_hat_W.norm();
  if (d_norm == 0) return w;
  const Eigen::Vector3d d = d_hat_W / d_norm;
  for (int k = 0; k < num_points; ++k) {
    const double l = points[k].p_EP_W.norm();
    if (l == 0) continue;
    const Eigen::Vector3d toward_P = points[k].p_EP_W / l;  // unit
    // d theta = -(d_perp / (l sin theta)) . d p_EP, with d_perp = d - toward_P (toward_P . d) of
    // length sin theta.
    const Eigen::Vector3d d_perp = d - toward_P * toward_P.dot(d);
    const double sin_theta = d_perp.norm();
    const double theta = std::atan2(sin_theta, toward_P.dot(d));
    if (theta <= free_angle_rad) continue;
    // Exactly opposite d_hat the way round is not defined (d_perp is rounding noise): nothing
    // rather than a push in a random direction. Near theta = 0 (free angle 0) the ratio -> 1.
    if (sin_theta < 1e-9 && theta > 1) continue;
    const double excess_over_sin = sin_theta < 1e-9 ? 1.0 : (theta - free_angle_rad) / sin_theta;
    // -excess grad theta = (excess / sin theta) J_EP^T d_perp / l.
    w.noalias() += points[k].J_EP.transpose() * (d_perp * (excess_over_sin / l));
  }
  return w;
}

namespace {

ConfigCheck CheckFreeAngle(double angle_rad) {
  if (std::isfinite(angle_rad) && angle_rad >= 0 && angle_rad < M_PI) return std::nullopt;
  return ConfigProblem{"clearance_free_angle_rad", FormatValue(angle_rad),
                       "an angle >= 0 and < pi rad", ""};
}

}  // namespace

ConfigCheck NullSpacePostureParams::Validate() const {
  return FirstProblem({
      CheckNonNegative("gain_per_s", gain_per_s),
      CheckNonNegative("clearance_gain_per_s", clearance_gain_per_s),
      CheckFreeAngle(clearance_free_angle_rad),
      clearance_gain_per_s > 0 ? CheckPositive("clearance_turn_radius_m", clearance_turn_radius_m)
                               : std::nullopt,
      CheckNonNegative("pinv_damping", pinv_damping),
      CheckPositive("max_speed_rad_per_s", max_speed_rad_per_s),
  });
}

}  // namespace ajar::controller
