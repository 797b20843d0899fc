#include "ajar/controller/constraint_estimator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ajar::controller {
namespace {

// The largest turn lag compensation may give the estimate: 30 deg, about 2.5 times the trail of
// the 95th-percentile random crank at N = 100 (12 deg).
const double kCosMaxLagTurn = std::cos(30.0 * M_PI / 180.0);

}  // namespace

ConstraintEstimator::ConstraintEstimator(const ConstraintEstimatorParams& params)
    : params_(params) {
  ThrowIfInvalid("ConstraintEstimator", params.Validate());
  // The only allocation the estimator ever makes: Update() writes into these N slots.
  window_.assign(static_cast<std::size_t>(params_.window_size), Eigen::Vector3d::Zero());
  Reset(Eigen::Vector3d::UnitX());
}

void ConstraintEstimator::Reset(const Eigen::Vector3d& initial_axis_W) {
  const double norm = initial_axis_W.norm();
  // A zero or non-finite axis would turn every dead-band cycle into a NaN direction; refuse it
  // here, at set-up, rather than inside the control cycle.
  if (!std::isfinite(norm) || norm == 0) {
    throw std::invalid_argument(
        "ConstraintEstimator::Reset: initial_axis_W must be finite and non-zero");
  }
  std::fill(window_.begin(), window_.end(), Eigen::Vector3d::Zero());
  next_ = 0;
  count_ = 0;
  initial_axis_W_ = initial_axis_W / norm;
  last_valid_W_ = initial_axis_W_;
  measured_since_reset_ = false;
  // Nothing has been measured yet: the estimate is the configured axis, whatever the fallback.
  estimate_.d_hat_W = initial_axis_W_;
  estimate_.speed_m_per_s = 0;
  estimate_.source = EstimateSource::kInitialAxis;
}

const ConstraintEstimate& ConstraintEstimator::Update(const Eigen::Vector3d& v_WE) {
  window_[static_cast<std::size_t>(next_)] = v_WE;
  next_ = (next_ + 1) % params_.window_size;
  count_ = std::min(count_ + 1, params_.window_size);

  // The samples held are slots [0, count_): the window fills from slot 0 after Reset() and is
  // full once it wraps; the slots not yet written hold zeros, the hand at rest before the start.
  // Always the mean of N slots: a mean over the few samples of the first cycles would not average
  // the sensor noise down, and with 0.3 deg/s of velocity noise it read a random direction as
  // valid at the start (pushing 16 of 100 noisy kitchen episodes into their closed stops).
  // Summing afresh each cycle (N <= a few hundred) costs little and, unlike a running sum,
  // cannot drift by rounding over a long episode.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < count_; ++k) sum += window_[static_cast<std::size_t>(k)];
  const Eigen::Vector3d mean = sum / static_cast<double>(params_.window_size);
  // The newest half of the window (lag_compensation): its slots counted back from the newest.
  Eigen::Vector3d direction = mean;
  const int half = params_.window_size / 2;
  if (params_.lag_compensation && half >= 1) {
    Eigen::Vector3d sum_half = Eigen::Vector3d::Zero();
    for (int j = 0; j < std::min(half, count_); ++j)
      sum_half += window_[static_cast<std::size_t>(
          (next_ - 1 - j + params_.window_size) % params_.window_size)];
    const Eigen::Vector3d extrapolated = 2.0 * (sum_half / static_cast<double>(half)) - mean;
    // A path turns smoothly; a newest half that points far from the whole window is a reversal
    // or a knock (the hand bouncing off a stop), which the extrapolation would overshoot into a
    // reversed estimate: beyond kMaxLagTurn the plain mean stands.
    if (extrapolated.dot(mean) > kCosMaxLagTurn * extrapolated.norm() * mean.norm())
      direction = extrapolated;
  }

  // Normalise after filtering (Sec. 2.1): fast samples weigh more than slow ones.
  const double speed = mean.norm();
  estimate_.speed_m_per_s = speed;
  // Strictly greater: with a zero dead-band a zero mean still falls back instead of dividing by 0.
  // A NaN sample makes the comparison false, so it falls back too.
  const double direction_norm = direction.norm();
  if (speed > params_.deadband_m_per_s && direction_norm > 0) {
    estimate_.d_hat_W = direction / direction_norm;
    if (params_.reversal_guard && measured_since_reset_ && estimate_.d_hat_W.dot(last_valid_W_) < 0)
      estimate_.d_hat_W = -estimate_.d_hat_W;
    estimate_.source = EstimateSource::kMeasured;
    last_valid_W_ = estimate_.d_hat_W;
    measured_since_reset_ = true;
  } else if (params_.fallback == ConstraintEstimatorParams::Fallback::kLastValid) {
    estimate_.d_hat_W = last_valid_W_;
    estimate_.source = EstimateSource::kLastValid;
  } else {
    estimate_.d_hat_W = initial_axis_W_;
    estimate_.source = EstimateSource::kInitialAxis;
  }
  return estimate_;
}

ConfigCheck ConstraintEstimatorParams::Validate() const {
  if (ConfigCheck problem = FirstProblem({CheckAtLeast("window_size", window_size, 1),
                                          CheckNonNegative("deadband_m_per_s", deadband_m_per_s)}))
    return problem;
  if (fallback != Fallback::kLastValid && fallback != Fallback::kInitialAxis)
    return ConfigProblem{"fallback", std::to_string(static_cast<int>(fallback)),
                         "kLastValid or kInitialAxis", ""};
  return std::nullopt;
}

}  // namespace ajar::controller
