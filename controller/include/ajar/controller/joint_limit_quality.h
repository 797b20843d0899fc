#pragma once
// Joint-limit quality function, eq. (9) of Lutscher & Cheng:
//   F(q) = -1/(2n) sum_i ((q_i - qbar_i) / (q_iM - q_im))^2,  qbar_i = (q_iM + q_im) / 2
// F is 0 at the middle of every joint range and falls towards the limits (-1/8 with every joint
// at a limit). The moving base (Sec. 2.3) ascends it; the joint set-point laws ascend it in the
// null space of the hand (null_space_posture.h).
#include "ajar/controller/types.h"

namespace ajar::controller {

/// F(q) of eq. (9). All vectors (n x 1); upper > lower.
double JointLimitQuality(const VectorJ& q, const JointLimits& limits);

/// dF/dq (n x 1), unit 1/rad: -(q_i - qbar_i) / (n (q_iM - q_im)^2).
VectorJ JointLimitQualityGradient(const VectorJ& q, const JointLimits& limits);

}  // namespace ajar::controller
