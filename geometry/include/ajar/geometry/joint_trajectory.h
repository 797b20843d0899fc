#pragma once
// A rest-to-rest joint trajectory through waypoints: the time parameterisation of a planned path.
//
// The path between two waypoints is the straight joint-space segment q(s) = q_k + s (q_k+1 - q_k),
// s in [0, 1], and every segment starts and ends at rest. Along a segment s follows a trapezoidal
// profile (constant acceleration, cruise, constant deceleration; a triangle when the cruise rate is
// never reached) with the largest rate and acceleration of s that keep every joint i within its
// own limits: ds/dt <= min_i v_i / |dq_i| and d2s/dt2 <= min_i a_i / |dq_i|. So the joints are
// synchronised (they start and stop together and the arm stays on the segment, as the planner
// checked it) and the joint that needs most time is at its speed or acceleration limit. Stopping at
// each waypoint costs time on paths with many of them; the simplified approach paths have few.
//
// Units: rad, rad/s, rad/s^2 (m for prismatic joints), s.
#include <vector>

#include "ajar/controller/types.h"

namespace ajar::geometry {

class JointTrajectory {
 public:
  JointTrajectory() = default;

  /// Times `waypoints` (each n x 1, at least one, all finite; consecutive equal waypoints are
  /// merged) under per-joint speed limits `max_speed` and acceleration limits `max_acceleration`
  /// (n x 1, each positive and finite). Throws std::invalid_argument otherwise.
  static JointTrajectory RestToRest(const std::vector<controller::VectorJ>& waypoints,
                                    const controller::VectorJ& max_speed,
                                    const controller::VectorJ& max_acceleration);

  /// The same path as one motion through the waypoints without stopping at them: the path
  /// parameter sigma in [0, K] (K segments; on segment k, sigma = k + s) follows one trapezoid
  /// whose rate and acceleration keep every joint within its limits on every segment (the
  /// segment with the largest step of a joint binds). The velocity is continuous along the path;
  /// where consecutive segments turn, the joints' velocity turns with them at once, so it is for
  /// nearly straight polylines such as the grasp line's IK steps of 1 cm. Throws as RestToRest.
  static JointTrajectory Continuous(const std::vector<controller::VectorJ>& waypoints,
                                    const controller::VectorJ& max_speed,
                                    const controller::VectorJ& max_acceleration);

  bool empty() const { return waypoints_.empty(); }
  /// Whether it is one motion through its waypoints (Continuous), not rest to rest at each.
  bool continuous() const { return continuous_; }
  /// The waypoints (each n x 1), in order.
  const std::vector<controller::VectorJ>& waypoints() const { return waypoints_; }
  /// The time each waypoint is reached, s: times_s()[0] = 0, strictly increasing.
  const std::vector<double>& times_s() const { return times_s_; }
  double duration_s() const { return times_s_.empty() ? 0.0 : times_s_.back(); }

  /// The position q (n x 1) and velocity qd (n x 1) at time t_s; before 0 the first waypoint and
  /// after duration_s() the last one, at rest. Allocates nothing. Requires !empty().
  void Evaluate(double t_s, controller::VectorJ* q, controller::VectorJ* qd) const;

 private:
  std::vector<controller::VectorJ> waypoints_;
  std::vector<double> times_s_;
  // Per segment: the duration of its acceleration (and deceleration) phase, s, and its peak rate
  // ds/dt, 1/s; for a continuous trajectory one entry each, of the whole path's profile.
  std::vector<double> ramp_s_;
  std::vector<double> peak_rate_per_s_;
  bool continuous_ = false;
};

}  // namespace ajar::geometry
