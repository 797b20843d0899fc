#include "ajar/controller/force_limit.h"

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

ConfigCheck ForceLimitParams::Validate() const {
  return FirstProblem({CheckPositive("limit_N", limit_N), CheckPositive("band_N", band_N)});
}

}  // namespace ajar::controller
