#include "ajar/geometry/joint_trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ajar::geometry {

using controller::VectorJ;

namespace {

void CheckLimits(const VectorJ& limits, int n, const char* name) {
  if (limits.size() != n)
    throw std::invalid_argument(std::string("JointTrajectory: ") + name + " has " +
                                std::to_string(limits.size()) + " entries, expected " +
                                std::to_string(n));
  for (int i = 0; i < n; ++i) {
    if (!(std::isfinite(limits[i]) && limits[i] > 0))
      throw std::invalid_argument(std::string("JointTrajectory: ") + name + "[" +
                                  std::to_string(i) + "] must be positive and finite, got " +
                                  std::to_string(limits[i]));
  }
}

}  // namespace

JointTrajectory JointTrajectory::RestToRest(const std::vector<VectorJ>& waypoints,
                                            const VectorJ& max_speed,
                                            const VectorJ& max_acceleration) {
  if (waypoints.empty()) throw std::invalid_argument("JointTrajectory: no waypoint");
  const auto n = static_cast<int>(waypoints.front().size());
  CheckLimits(max_speed, n, "max_speed");
  CheckLimits(max_acceleration, n, "max_acceleration");
  JointTrajectory trajectory;
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    if (waypoints[k].size() != n || !waypoints[k].allFinite())
      throw std::invalid_argument("JointTrajectory: waypoint " + std::to_string(k) +
                                  " is not finite or does not have " + std::to_string(n) +
                                  " entries");
    if (!trajectory.waypoints_.empty() && waypoints[k] == trajectory.waypoints_.back()) continue;
    trajectory.waypoints_.push_back(waypoints[k]);
  }
  trajectory.times_s_.push_back(0.0);
  for (std::size_t k = 0; k + 1 < trajectory.waypoints_.size(); ++k) {
    const VectorJ dq = trajectory.waypoints_[k + 1] - trajectory.waypoints_[k];
    double rate = std::numeric_limits<double>::infinity();  // ds/dt limit, 1/s
    double acceleration = std::numeric_limits<double>::infinity();  // d2s/dt2 limit, 1/s^2
    for (int i = 0; i < n; ++i) {
      if (dq[i] == 0) continue;
      rate = std::min(rate, max_speed[i] / std::abs(dq[i]));
      acceleration = std::min(acceleration, max_acceleration[i] / std::abs(dq[i]));
    }
    double ramp_s = 0, peak = 0, duration_s = 0;
    if (rate * rate / acceleration >= 1) {  // triangle: full rate never reached over s = 1
      ramp_s = 1 / std::sqrt(acceleration);
      peak = acceleration * ramp_s;
      duration_s = 2 * ramp_s;
    } else {  // trapezoid: ramps cover rate^2 / acceleration of s, the cruise the rest
      ramp_s = rate / acceleration;
      peak = rate;
      duration_s = 1 / rate + ramp_s;
    }
    trajectory.ramp_s_.push_back(ramp_s);
    trajectory.peak_rate_per_s_.push_back(peak);
    trajectory.times_s_.push_back(trajectory.times_s_.back() + duration_s);
  }
  return trajectory;
}

void JointTrajectory::Evaluate(double t_s, VectorJ* q, VectorJ* qd) const {
  const auto n = waypoints_.front().size();
  if (!(t_s > 0) || waypoints_.size() == 1) {
    *q = waypoints_.front();
    qd->setZero(n);
    return;
  }
  if (t_s >= times_s_.back()) {
    *q = waypoints_.back();
    qd->setZero(n);
    return;
  }
  // The segment k with times_s_[k] <= t_s < times_s_[k + 1].
  const auto k = static_cast<std::size_t>(
      std::upper_bound(times_s_.begin(), times_s_.end(), t_s) - times_s_.begin() - 1);
  const double tau = t_s - times_s_[k];
  const double duration = times_s_[k + 1] - times_s_[k];
  const double ramp = ramp_s_[k], peak = peak_rate_per_s_[k];
  const double acceleration = peak / ramp;
  double s = 0, s_dot = 0;
  if (tau < ramp) {
    s = 0.5 * acceleration * tau * tau;
    s_dot = acceleration * tau;
  } else if (tau <= duration - ramp) {
    s = 0.5 * peak * ramp + peak * (tau - ramp);
    s_dot = peak;
  } else {
    const double left = duration - tau;
    s = 1 - 0.5 * acceleration * left * left;
    s_dot = acceleration * left;
  }
  const VectorJ& q_a = waypoints_[k];
  const VectorJ& q_b = waypoints_[k + 1];
  *q = q_a + s * (q_b - q_a);
  *qd = s_dot * (q_b - q_a);
}

}  // namespace ajar::geometry
