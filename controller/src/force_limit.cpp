#include "ajar/controller/force_limit.h"

#include "param_checks.h"

#include <algorithm>
#include <cmath>

namespace ajar::controller {

double ExplorationScale(double force_N, const ForceLimitParams& params) {
  const double scale = (params.limit_N - force_N) / params.band_N;
  // A NaN force (a broken state estimate) gives no licence to build up force: hold still.
  // std::clamp would pass the NaN on into the set-point.
  if (std::isnan(scale)) return 0;
  return std::clamp(scale, -1.0, 1.0);
}

std::string ValidateForceLimitParams(const ForceLimitParams& params) {
  std::string error = internal::CheckPositive("limit_N", params.limit_N);
  if (error.empty()) error = internal::CheckPositive("band_N", params.band_N);
  return error;
}

}  // namespace ajar::controller
