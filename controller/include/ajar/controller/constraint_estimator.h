#pragma once
// Constraint estimator, Sec. 2.1 of Lutscher & Cheng:
//   d_hat_p = norm( (1/N) sum_{k=0}^{N-1} pdot_{i-k} )
// a moving average of the last N translational end-effector velocities, normalised *after*
// filtering (so fast samples weigh more than slow ones). Dead-band: when the filtered speed is
// below the threshold the direction is not trusted and a constant vector stands in, either the
// last valid estimate or a configured axis.
//
// ajar's addition, lag_compensation (not in the paper; off unless asked for): the mean of N
// samples is the velocity of (N - 1) / 2 samples ago, so on a curved path the estimate trails
// the tangent by the path's turn over that time (12 deg at the 95th percentile on random cranks
// at N = 100). The mean of the newest N/2 samples trails by half as much; extrapolating the two
// linearly to no delay, 2 mean_half - mean_N, cancels the trail on a path that turns at a
// steady rate and leaves a straight path's estimate as it was. An extrapolation that would turn
// the estimate by more than 30 deg (a reversal, a knock) is not taken. Validity and the dead-band
// stay those of the N-sample mean.
//
// ajar's addition, reversal_guard (not in the paper; off unless asked for): the estimate is the
// tangent of a one-degree-of-freedom path, a line the hand moves back and forth on. A hand that
// bounces back (off a stop, a door swinging back, the grasp's spring releasing) reverses its
// velocity, and with it the mean; the tangent line has not turned. So a measured direction more
// than 90 deg from the last measured one is taken reversed: the estimate keeps the sense it had
// (a bounce no longer turns the controller round and drives the mechanism shut). Until the
// first measurement after Reset() there is no sense to keep, so the first one stands as measured
// (a start-up search may find the way open opposite to the configured axis).
//
// Real-time contract: Update() neither allocates, blocks nor throws. The window is allocated once,
// in the constructor.
#include <Eigen/Core>
#include <vector>

#include "ajar/controller/config_error.h"

namespace ajar::controller {

struct ConstraintEstimatorParams {
  /// What stands in for the estimate while the filtered speed is inside the dead-band.
  enum class Fallback {
    kLastValid,    ///< the last valid estimate (the initial axis until there is one)
    kInitialAxis,  ///< always the configured axis
  };
  int window_size = 0;          ///< N, samples (>= 1)
  double deadband_m_per_s = 0;  ///< filtered speed below which the direction is dropped (>= 0)
  Fallback fallback = Fallback::kLastValid;
  bool lag_compensation = false;  ///< extrapolate over the filter's delay (see above)
  bool reversal_guard = false;    ///< keep the estimate's sense through reversals (see above)
  ConfigCheck Validate() const;  ///< nothing when usable, else the first problem
};

/// Where the current estimate came from.
enum class EstimateSource { kMeasured, kLastValid, kInitialAxis };

struct ConstraintEstimate {
  Eigen::Vector3d d_hat_W = Eigen::Vector3d::UnitX();  ///< unit tangent estimate, in W
  double speed_m_per_s = 0;  ///< norm of the filtered velocity (before normalising)
  EstimateSource source = EstimateSource::kInitialAxis;
  /// True when d_hat_W was measured this cycle (filtered speed outside the dead-band).
  bool valid() const { return source == EstimateSource::kMeasured; }
};

class ConstraintEstimator {
 public:
  /// Throws ConfigError on params that Validate() rejects.
  explicit ConstraintEstimator(const ConstraintEstimatorParams& params);

  /// Empties the window and sets the axis used until the first valid estimate.
  /// `initial_axis_W` need not be unit length but must be non-zero; throws std::invalid_argument
  /// if it is zero or not finite (Reset belongs to set-up, not to the control cycle).
  void Reset(const Eigen::Vector3d& initial_axis_W);

  /// Adds one velocity sample v_WE (m/s, in W) and returns the new estimate.
  /// Before N samples have arrived the missing ones count as zero velocity (the hand at rest
  /// before the start): the mean is always over N slots, so sensor noise is averaged down from
  /// the first cycle.
  const ConstraintEstimate& Update(const Eigen::Vector3d& v_WE);

  const ConstraintEstimate& estimate() const { return estimate_; }
  const ConstraintEstimatorParams& params() const { return params_; }

 private:
  ConstraintEstimatorParams params_;
  std::vector<Eigen::Vector3d> window_;  // ring buffer, capacity N, allocated once
  int next_ = 0;                         // slot the next sample goes to
  int count_ = 0;                        // samples held (<= N)
  Eigen::Vector3d initial_axis_W_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d last_valid_W_ = Eigen::Vector3d::UnitX();
  bool measured_since_reset_ = false;  // last_valid_W_ was measured (not the initial axis)
  ConstraintEstimate estimate_;
};

}  // namespace ajar::controller
