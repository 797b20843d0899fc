#pragma once
// OMPL's RRTConnect in a box of R^n, seeded, with the seeded simplification: the search shared by
// the planners of geometry/ (the arm's transit, approach_planner.cpp; the platform's way to its
// placement, base_placement.cpp). OMPL's types stay in ompl_paths.cpp. Internal to the geometry
// library.
#include <cstdint>
#include <functional>
#include <vector>

#include "ajar/controller/types.h"

namespace ajar::geometry::internal {

/// The seed of one of a plan's random streams: the plan's seed and the stream's number mixed
/// (SplitMix64's finaliser), so the streams differ.
inline std::uint32_t StreamSeed(std::uint32_t seed, std::uint64_t stream) {
  std::uint64_t z = (static_cast<std::uint64_t>(seed) << 32 | stream) + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return static_cast<std::uint32_t>(z ^ (z >> 31));
}

/// The planner's path and its simplification (both empty if no exact solution).
struct OmplPaths {
  std::vector<controller::VectorJ> planned;
  std::vector<controller::VectorJ> simplified;
  /// Why the planner stopped without a path: its iterations ran out (deterministic: the same
  /// on every machine), or the wall-clock safety net fired first (timed_out).
  bool timed_out = false;
  std::uint64_t iterations = 0;  ///< the planner's iterations (termination checks) used
};

/// RRTConnect from `start` to `goal` in the box [bounds.lower, bounds.upper] of R^n (Euclidean
/// metric), states checked by `valid`, motions by OMPL's DiscreteMotionValidator every
/// resolution (in the space's units), for at most max_iterations of the planner's loop (its
/// termination checks, counted); then PathSimplifier's reduceVertices and shortcutPath, repeated
/// until a round changes nothing (at most max_simplify_rounds). planning_time_s is a safety net
/// only: a plan that reaches it first stops with timed_out. Determinism: every generator used
/// (the state samplers', the planner's, the simplifier's) is seeded from `seed` (streams 2, 3 and
/// 4 of StreamSeed; OMPL's generators are local, never the global seed), and the planner stops
/// on a count, so the same call gives the same paths in any thread and under any load, unless
/// the safety net fires. OMPL's console output is switched off, once, process-wide. `valid` is
/// called from the calling thread only.
OmplPaths PlanRealVectorPath(const controller::JointLimits& bounds,
                             const std::function<bool(const controller::VectorJ&)>& valid,
                             const controller::VectorJ& start, const controller::VectorJ& goal,
                             double resolution, std::uint64_t max_iterations,
                             double planning_time_s, int max_simplify_rounds, std::uint32_t seed);

}  // namespace ajar::geometry::internal
