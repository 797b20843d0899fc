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

// One trapezoidal (or triangular) profile of a path parameter over [0, length] from rest to rest
// under rate and acceleration bounds: its ramp time, peak rate and duration.
struct Profile {
  double ramp_s = 0;
  double peak = 0;
  double duration_s = 0;
};

Profile MakeProfile(double rate, double acceleration, double length) {
  Profile p;
  if (rate * rate / acceleration >= length) {  // triangle: full rate never reached
    p.ramp_s = std::sqrt(length / acceleration);
    p.peak = acceleration * p.ramp_s;
    p.duration_s = 2 * p.ramp_s;
  } else {  // trapezoid: ramps cover rate^2 / acceleration, the cruise the rest
    p.ramp_s = rate / acceleration;
    p.peak = rate;
    p.duration_s = length / rate + p.ramp_s;
  }
  return p;
}

// The parameter and its rate at time tau of the profile over [0, length].
void ProfileAt(const Profile& p, double length, double tau, double* s, double* s_dot) {
  const double acceleration = p.peak / p.ramp_s;
  if (tau < p.ramp_s) {
    *s = 0.5 * acceleration * tau * tau;
    *s_dot = acceleration * tau;
  } else if (tau <= p.duration_s - p.ramp_s) {
    *s = 0.5 * p.peak * p.ramp_s + p.peak * (tau - p.ramp_s);
    *s_dot = p.peak;
  } else {
    const double left = p.duration_s - tau;
    *s = length - 0.5 * acceleration * left * left;
    *s_dot = acceleration * left;
  }
}

// The time at which the profile over [0, length] reaches s (0 <= s <= length).
double ProfileTime(const Profile& p, double length, double s) {
  const double acceleration = p.peak / p.ramp_s;
  const double ramp_length = 0.5 * p.peak * p.ramp_s;
  if (s <= ramp_length) return std::sqrt(2 * s / acceleration);
  if (s <= length - ramp_length) return p.ramp_s + (s - ramp_length) / p.peak;
  return p.duration_s - std::sqrt(std::max(0.0, 2 * (length - s) / acceleration));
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
    const Profile profile = MakeProfile(rate, acceleration, 1.0);
    trajectory.ramp_s_.push_back(profile.ramp_s);
    trajectory.peak_rate_per_s_.push_back(profile.peak);
    trajectory.times_s_.push_back(trajectory.times_s_.back() + profile.duration_s);
  }
  return trajectory;
}

JointTrajectory JointTrajectory::Continuous(const std::vector<VectorJ>& waypoints,
                                            const VectorJ& max_speed,
                                            const VectorJ& max_acceleration) {
  JointTrajectory trajectory = RestToRest(waypoints, max_speed, max_acceleration);
  const std::size_t segments = trajectory.waypoints_.size() - 1;
  if (segments < 2) return trajectory;  // one segment: the same motion
  const auto n = static_cast<int>(max_speed.size());
  double rate = std::numeric_limits<double>::infinity();
  double acceleration = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < segments; ++k) {
    const VectorJ dq = trajectory.waypoints_[k + 1] - trajectory.waypoints_[k];
    for (int i = 0; i < n; ++i) {
      if (dq[i] == 0) continue;
      rate = std::min(rate, max_speed[i] / std::abs(dq[i]));
      acceleration = std::min(acceleration, max_acceleration[i] / std::abs(dq[i]));
    }
  }
  const double length = static_cast<double>(segments);
  const Profile profile = MakeProfile(rate, acceleration, length);
  trajectory.continuous_ = true;
  trajectory.ramp_s_ = {profile.ramp_s};
  trajectory.peak_rate_per_s_ = {profile.peak};
  // Each waypoint's time: where the profile reaches sigma = k.
  for (std::size_t k = 1; k < segments; ++k)
    trajectory.times_s_[k] = ProfileTime(profile, length, static_cast<double>(k));
  trajectory.times_s_.back() = profile.duration_s;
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
  std::size_t k = 0;
  double s = 0, s_dot = 0;
  if (continuous_) {
    // One profile over sigma in [0, segments]: segment k = floor(sigma), s = sigma - k.
    const double segments = static_cast<double>(waypoints_.size() - 1);
    const Profile profile{ramp_s_.front(), peak_rate_per_s_.front(), times_s_.back()};
    double sigma = 0;
    ProfileAt(profile, segments, t_s, &sigma, &s_dot);
    sigma = std::clamp(sigma, 0.0, segments);
    k = std::min(static_cast<std::size_t>(sigma), waypoints_.size() - 2);
    s = sigma - static_cast<double>(k);
  } else {
    // The segment k with times_s_[k] <= t_s < times_s_[k + 1].
    k = static_cast<std::size_t>(
        std::upper_bound(times_s_.begin(), times_s_.end(), t_s) - times_s_.begin() - 1);
    const Profile profile{ramp_s_[k], peak_rate_per_s_[k], times_s_[k + 1] - times_s_[k]};
    ProfileAt(profile, 1.0, t_s - times_s_[k], &s, &s_dot);
  }
  const VectorJ& q_a = waypoints_[k];
  const VectorJ& q_b = waypoints_[k + 1];
  *q = q_a + s * (q_b - q_a);
  *qd = s_dot * (q_b - q_a);
}

}  // namespace ajar::geometry
