#pragma once
// Parameter checks shared by the controllers' Validate() functions (private to controller/src).
// Each returns "" when the value is acceptable, else one sentence that names the field, says what
// was expected and what came, in the style "kappa_d_N_per_s must be finite and > 0, got -1".
#include <cmath>
#include <sstream>
#include <string>

#include "ajar/controller/force_limit.h"
#include "ajar/controller/null_space_posture.h"
#include "ajar/controller/types.h"

namespace ajar::controller::internal {

inline std::string FormatValue(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

/// value must be finite and > 0.
inline std::string CheckPositive(const std::string& name, double value) {
  if (std::isfinite(value) && value > 0) return "";
  return name + " must be finite and > 0, got " + FormatValue(value);
}

/// value must be finite and >= 0.
inline std::string CheckNonNegative(const std::string& name, double value) {
  if (std::isfinite(value) && value >= 0) return "";
  return name + " must be finite and >= 0, got " + FormatValue(value);
}

/// vector must have `size` entries, each finite and > 0.
inline std::string CheckPositiveVector(const std::string& name, const VectorJ& vector,
                                       Eigen::Index size) {
  if (vector.size() != size) {
    return name + " has " + std::to_string(vector.size()) + " entries, expected " +
           std::to_string(size);
  }
  for (Eigen::Index i = 0; i < size; ++i) {
    const std::string error = CheckPositive(name + "[" + std::to_string(i) + "]", vector(i));
    if (!error.empty()) return error;
  }
  return "";
}

/// The arm description a set-point controller holds: diag(K_q) with 1..kMaxJoints entries, each
/// > 0, and finite limits of the same size with lower < upper.
inline std::string CheckArm(const VectorJ& stiffness, const JointLimits& limits) {
  const Eigen::Index n = stiffness.size();
  if (n < 1 || n > kMaxJoints) {
    return "stiffness has " + std::to_string(n) + " entries, expected 1 to " +
           std::to_string(kMaxJoints);
  }
  std::string error = CheckPositiveVector("stiffness", stiffness, n);
  if (!error.empty()) return error;
  if (limits.lower.size() != n) {
    return "limits.lower has " + std::to_string(limits.lower.size()) + " entries, expected " +
           std::to_string(n);
  }
  if (limits.upper.size() != n) {
    return "limits.upper has " + std::to_string(limits.upper.size()) + " entries, expected " +
           std::to_string(n);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lower = limits.lower(i);
    const double upper = limits.upper(i);
    const std::string index = "[" + std::to_string(i) + "]";
    if (!std::isfinite(lower))
      return "limits.lower" + index + " must be finite, got " + FormatValue(lower);
    if (!std::isfinite(upper))
      return "limits.upper" + index + " must be finite, got " + FormatValue(upper);
    if (!(upper > lower)) {
      return "limits.upper" + index + " must be > limits.lower" + index + ", got upper " +
             FormatValue(upper) + " and lower " + FormatValue(lower);
    }
  }
  return "";
}

/// The force limit and posture parts both set-point laws share, errors prefixed with their field.
inline std::string ValidateLimitAndPosture(const ForceLimitParams& force_limit,
                                           const NullSpacePostureParams& null_space) {
  std::string error = ValidateForceLimitParams(force_limit);
  if (!error.empty()) return "force_limit." + error;
  error = ValidateNullSpacePostureParams(null_space);
  if (!error.empty()) return "null_space." + error;
  return "";
}

}  // namespace ajar::controller::internal
