#include "ajar/controller/joint_limit_quality.h"

namespace ajar::controller {

double JointLimitQuality(const VectorJ& q, const JointLimits& limits) {
  const Eigen::Index n = q.size();
  if (n == 0) return 0;  // no joint, nothing near a limit (and no 1/(2n) to divide by)
  double sum = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double range = limits.upper(i) - limits.lower(i);
    const double middle = 0.5 * (limits.upper(i) + limits.lower(i));
    const double normalised = (q(i) - middle) / range;
    sum += normalised * normalised;
  }
  return -sum / (2.0 * static_cast<double>(n));
}

VectorJ JointLimitQualityGradient(const VectorJ& q, const JointLimits& limits) {
  const Eigen::Index n = q.size();
  VectorJ gradient(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double range = limits.upper(i) - limits.lower(i);
    const double middle = 0.5 * (limits.upper(i) + limits.lower(i));
    // d/dq_i of -1/(2n) ((q_i - qbar_i) / r_i)^2.
    gradient(i) = -(q(i) - middle) / (static_cast<double>(n) * range * range);
  }
  return gradient;
}

}  // namespace ajar::controller
