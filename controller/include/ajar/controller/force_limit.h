#pragma once
// The force limit of the set-point laws (not in the paper, which gives no force bound).
//
// The paper's exploration builds force up without end (Sec. 2.2: kappa_d is "the rate of the force
// build-up"). A robot that must not hurt its surroundings stops building up force at a limit.
// The robot is never told the handle force; it only knows the force its own compliance commands
// (from the stiffness and the set-point deflection). The exploration term is scaled by
//   s = clamp((f_limit - |f_hat|) / f_band, -1, 1)
// so exploration runs at full rate below f_limit - f_band, stops at f_limit, and backs the
// set-point off above it.

#include "ajar/controller/config_error.h"

namespace ajar::controller {

struct ForceLimitParams {
  double limit_N = 0;  ///< f_limit: the commanded force never grows beyond this (> 0)
  double band_N = 0;   ///< f_band: width of the slow-down band below the limit (> 0)
  /// Nothing when usable, else the first problem (field "limit_N": a finite value > 0, ...).
  ConfigCheck Validate() const;
};

/// The exploration scale s in [-1, 1] for a commanded force of magnitude `force_N`.
double ExplorationScale(double force_N, const ForceLimitParams& params);

}  // namespace ajar::controller
