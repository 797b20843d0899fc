#pragma once
// Numerical inverse kinematics by damped least squares, with joint limits and a posture preference.
#include <optional>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::geometry {

/// What the end-effector must reach: a position, and optionally the direction of one of its axes.
struct IkTarget {
  Eigen::Vector3d p_WE = Eigen::Vector3d::Zero();  ///< target position of E, m, in W
  /// If set, E's axis `axis_E` (unit, in E) must point along `direction_W` (unit, in W); rotation
  /// about that axis is left free.
  std::optional<Eigen::Vector3d> direction_W;
  Eigen::Vector3d axis_E = Eigen::Vector3d::UnitZ();
};

struct IkOptions {
  int max_iterations = 0;        ///< > 0
  double position_tolerance_m = 0;   ///< > 0
  double direction_tolerance_rad = 0;  ///< > 0
  double damping = 0;            ///< DLS lambda (> 0)
  double limit_margin_rad = 0;   ///< solutions keep this far inside every joint limit (>= 0)
  double posture_gain = 0;       ///< null-space pull towards the seed per iteration (>= 0)
};

/// How a solve ended.
enum class IkStop {
  kSolved,          ///< within the tolerances
  kIterationLimit,  ///< max_iterations ran out
  kCycle,           ///< a configuration came round again bit for bit: the solve cycles
  kStalled,  ///< no joint moved 1e-5 rad (m) in 20 iterations, and a probe found no way out
};
const char* IkStopName(IkStop stop);

/// SolveIk's account of a solve, solved or not.
struct IkReport {
  IkStop stop = IkStop::kSolved;
  int iterations = 0;  ///< the iterations taken before it stopped
};

struct IkResult {
  VectorJ q;                 ///< the solution (n x 1), inside limits minus the margin
  double position_error_m = 0;
  double direction_error_rad = 0;
  int iterations = 0;
};

/// Solves from `seed` (n x 1). Each iteration takes one damped least-squares step on the
/// position (3 rows) and, if a direction is set, the two components of axis_E's misalignment
/// (2 rows); adds the posture pull in the exact null space of those rows; scales the step so that
/// no joint moves more than 0.2 rad; and clamps to the limits minus the margin (a joint on its
/// bound that the step would push out is held for that iteration). Returns nullopt when no
/// solution within the tolerances and the limits was found: max_iterations ran out, or before
/// that the iteration cycled or stalled short of the tolerances at a stable fixed point of the step
/// (`report`, if given, says which). Deterministic. Set-up and planning time only: it allocates.
/// Throws std::invalid_argument for a seed of the wrong size or options outside the ranges above.
std::optional<IkResult> SolveIk(const KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                                const IkTarget& target, const VectorJ& seed,
                                const IkOptions& options, IkReport* report = nullptr);

}  // namespace ajar::geometry
