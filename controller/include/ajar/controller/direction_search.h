#pragma once
// Start-up direction search (not in the paper; ajar's addition to eqs. (6)-(7)).
//
// The estimator (Sec. 2.1) needs motion before it can say anything; until then the set-point law
// explores along the first guess. On a gravity-loaded or otherwise resisting mechanism a guess far
// off the true direction builds the force up to its limit without moving anything, and the
// dead-band keeps the wrong guess for ever. This law notices that stall (the force limit reached,
// s <= stall_scale, for stall_time_s, and no valid estimate yet) and then sweeps the exploration
// direction over a widening cone around the guess d0:
//   d(t) = cos(theta) d0 + sin(theta) (cos(phi) e1 + sin(phi) e2),
//   theta = min(cone_rate t, max_cone),  phi = azimuth_rate t,
// with (e1, e2) a fixed orthonormal pair perpendicular to d0. While the estimator reports a valid
// (measured) direction the search pauses and the estimator's d_hat leads; a motion that dies out
// again at the force limit (a twitch, a mechanism knocked against its stop) resumes the sweep where
// it paused. Once the hand is handover_travel_m from where it started the search hands over for good.
//
// Real-time contract: Update() neither allocates, blocks nor throws.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ajar/controller/config_error.h"
#include "ajar/controller/constraint_estimator.h"

namespace ajar::controller {

struct DirectionSearchParams {
  bool enabled = false;
  double stall_time_s = 0;           ///< how long the force must sit at its limit (> 0)
  double stall_scale =
      0;  ///< exploration scale s at or below which it counts as at the limit ([-1, 1))
  double cone_rate_rad_per_s = 0;    ///< widening rate of the cone's half-angle (> 0)
  double max_cone_rad = 0;           ///< largest half-angle ((0, pi])
  double azimuth_rate_rad_per_s = 0; ///< rotation rate of the direction around d0 (> 0)
  double handover_travel_m =
      0;  ///< hand displacement after which the estimator leads for good (> 0)
  /// Nothing when usable (disabled, or every field in its range), else the first problem.
  ConfigCheck Validate() const;
};

enum class SearchPhase {
  kWaiting,    ///< following the guess, watching for a stall
  kSearching,  ///< sweeping the cone
  kFollowing,  ///< the sweep found motion; the estimator leads while it lasts
  kHandedOver, ///< the hand has travelled far enough; the estimator leads from now on
};

class DirectionSearch {
 public:
  /// Throws ConfigError on params Validate() rejects.
  explicit DirectionSearch(const DirectionSearchParams& params);

  /// Starts over with the guess d0 (non-zero; normalised here).
  void Reset(const Eigen::Vector3d& initial_axis_W);

  /// The direction to explore along this cycle (unit, in W). `estimate` is this cycle's estimator
  /// output, `exploration_scale` the set-point law's force-limit scale s of the previous cycle,
  /// `hand_travel_m` how far the hand is from where it started (from the robot's own model).
  const Eigen::Vector3d& Update(const ConstraintEstimate& estimate, double exploration_scale,
                                double hand_travel_m, double dt_s);

  SearchPhase phase() const { return phase_; }
  /// Current cone half-angle, rad (0 unless searching).
  double cone_rad() const { return cone_rad_; }

 private:
  DirectionSearchParams params_;
  Eigen::Vector3d d0_W_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e1_W_ = Eigen::Vector3d::UnitY();
  Eigen::Vector3d e2_W_ = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d direction_W_ = Eigen::Vector3d::UnitX();
  SearchPhase phase_ = SearchPhase::kWaiting;
  double stalled_s_ = 0;
  double search_s_ = 0;
  double cone_rad_ = 0;
};

}  // namespace ajar::controller
