#include "ajar/controller/direction_search.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ajar::controller {

DirectionSearch::DirectionSearch(const DirectionSearchParams& params) : params_(params) {
  ThrowIfInvalid("DirectionSearch", params.Validate());
}

void DirectionSearch::Reset(const Eigen::Vector3d& initial_axis_W) {
  const double norm = initial_axis_W.norm();
  if (!(norm > 0) || !std::isfinite(norm))
    throw std::invalid_argument(
        "DirectionSearch::Reset: the initial axis must be finite and non-zero");
  d0_W_ = initial_axis_W / norm;
  // Any fixed orthonormal pair perpendicular to d0: start from the world axis least aligned with it.
  Eigen::Index least = 0;
  d0_W_.cwiseAbs().minCoeff(&least);
  e1_W_ = d0_W_.cross(Eigen::Vector3d::Unit(least)).normalized();
  e2_W_ = d0_W_.cross(e1_W_);
  direction_W_ = d0_W_;
  phase_ = SearchPhase::kWaiting;
  stalled_s_ = 0;
  search_s_ = 0;
  cone_rad_ = 0;
}

const Eigen::Vector3d& DirectionSearch::Update(const ConstraintEstimate& estimate,
                                               double exploration_scale, double hand_travel_m,
                                               double dt_s) {
  if (params_.enabled && phase_ != SearchPhase::kHandedOver &&
      hand_travel_m >= params_.handover_travel_m) {
    phase_ = SearchPhase::kHandedOver;
  }
  if (!params_.enabled || phase_ == SearchPhase::kHandedOver) {
    direction_W_ = estimate.d_hat_W;
    return direction_W_;
  }
  if (estimate.valid()) {
    // Motion: the estimator knows better than any guess. The sweep pauses.
    stalled_s_ = 0;
    if (phase_ == SearchPhase::kSearching) phase_ = SearchPhase::kFollowing;
    direction_W_ = estimate.d_hat_W;
    return direction_W_;
  }
  // A stall is the force held at its limit; any easing of it restarts the clock.
  stalled_s_ = exploration_scale <= params_.stall_scale ? stalled_s_ + dt_s : 0.0;
  if (phase_ != SearchPhase::kSearching && stalled_s_ < params_.stall_time_s) {
    direction_W_ = estimate.d_hat_W;
    return direction_W_;
  }
  phase_ = SearchPhase::kSearching;
  search_s_ += dt_s;
  cone_rad_ = std::min(params_.cone_rate_rad_per_s * search_s_, params_.max_cone_rad);
  const double phi = params_.azimuth_rate_rad_per_s * search_s_;
  direction_W_ = std::cos(cone_rad_) * d0_W_ +
                 std::sin(cone_rad_) * (std::cos(phi) * e1_W_ + std::sin(phi) * e2_W_);
  return direction_W_;
}

ConfigCheck DirectionSearchParams::Validate() const {
  if (!enabled) return std::nullopt;
  if (ConfigCheck problem = FirstProblem({
          CheckPositive("stall_time_s", stall_time_s),
          CheckPositive("cone_rate_rad_per_s", cone_rate_rad_per_s),
          CheckPositive("azimuth_rate_rad_per_s", azimuth_rate_rad_per_s),
          CheckPositive("handover_travel_m", handover_travel_m),
      }))
    return problem;
  if (!(stall_scale >= -1 && stall_scale < 1))
    return ConfigProblem{"stall_scale", FormatValue(stall_scale), "a value in [-1, 1)", ""};
  if (!(max_cone_rad > 0 && max_cone_rad <= M_PI))
    return ConfigProblem{"max_cone_rad", FormatValue(max_cone_rad), "a value in (0, pi]", ""};
  return std::nullopt;
}

}  // namespace ajar::controller
