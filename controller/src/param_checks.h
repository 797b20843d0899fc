#pragma once
// Parameter checks shared by the controllers' Validate() functions (private to controller/src),
// beside the scalar ones of ajar/controller/config_error.h. Each returns nothing when the value
// is acceptable, else the ConfigProblem naming the field, what came and what was expected.
#include <cmath>
#include <string>

#include "ajar/controller/config_error.h"
#include "ajar/controller/types.h"

namespace ajar::controller::internal {

/// vector must have `size` entries, each finite and > 0.
inline ConfigCheck CheckPositiveVector(const std::string& name, const VectorJ& vector,
                                       Eigen::Index size) {
  if (vector.size() != size) {
    return ConfigProblem{name, std::to_string(vector.size()) + " entries",
                         std::to_string(size) + " entries", ""};
  }
  for (Eigen::Index i = 0; i < size; ++i) {
    if (ConfigCheck problem = CheckPositive(name + "[" + std::to_string(i) + "]", vector(i)))
      return problem;
  }
  return std::nullopt;
}

/// Joint limits of n entries each, finite, lower < upper; `name` is the field ("limits").
inline ConfigCheck CheckLimits(const std::string& name, const JointLimits& limits,
                               Eigen::Index n) {
  if (limits.lower.size() != n) {
    return ConfigProblem{name + ".lower", std::to_string(limits.lower.size()) + " entries",
                         std::to_string(n) + " entries", ""};
  }
  if (limits.upper.size() != n) {
    return ConfigProblem{name + ".upper", std::to_string(limits.upper.size()) + " entries",
                         std::to_string(n) + " entries", ""};
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lower = limits.lower(i);
    const double upper = limits.upper(i);
    const std::string index = "[" + std::to_string(i) + "]";
    if (!std::isfinite(lower))
      return ConfigProblem{name + ".lower" + index, FormatValue(lower), "a finite value", ""};
    if (!std::isfinite(upper))
      return ConfigProblem{name + ".upper" + index, FormatValue(upper), "a finite value", ""};
    if (!(upper > lower)) {
      return ConfigProblem{name + ".upper" + index, FormatValue(upper),
                           "> " + name + ".lower" + index + " (" + FormatValue(lower) + ")", ""};
    }
  }
  return std::nullopt;
}

/// The arm description a set-point controller holds: diag(K_q) with 1..kMaxJoints entries, each
/// > 0, and finite limits of the same size with lower < upper.
inline ConfigCheck CheckArm(const VectorJ& stiffness, const JointLimits& limits) {
  const Eigen::Index n = stiffness.size();
  if (n < 1 || n > kMaxJoints) {
    return ConfigProblem{"stiffness", std::to_string(n) + " entries",
                         "1 to " + std::to_string(kMaxJoints) + " entries", ""};
  }
  if (ConfigCheck problem = CheckPositiveVector("stiffness", stiffness, n)) return problem;
  return CheckLimits("limits", limits, n);
}

}  // namespace ajar::controller::internal
