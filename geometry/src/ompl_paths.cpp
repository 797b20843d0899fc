// PlanRealVectorPath on OMPL 1.5 (Debian 12's libompl-dev).
#include "ompl_paths.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <memory>
#include <mutex>

namespace ajar::geometry::internal {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using controller::VectorJ;

enum Stream : std::uint64_t { kSampler = 2, kPlanner = 3, kSimplifier = 4 };

// RealVectorStateSampler whose generator is seeded; the allocator below numbers the samplers a
// plan makes (made in the same order on every run of the same plan).
class SeededStateSampler : public ob::RealVectorStateSampler {
 public:
  SeededStateSampler(const ob::StateSpace* space, std::uint32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

class SeededPathSimplifier : public og::PathSimplifier {
 public:
  SeededPathSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed)
      : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

VectorJ ToVector(const ob::State* state, int n) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  VectorJ q(n);
  for (int i = 0; i < n; ++i) q[i] = values[i];
  return q;
}

// OMPL calls it from the planning thread only (RRTConnect and the simplifier are serial).
class FunctionValidityChecker : public ob::StateValidityChecker {
 public:
  FunctionValidityChecker(const ob::SpaceInformationPtr& si, int n,
                          const std::function<bool(const VectorJ&)>& valid)
      : ob::StateValidityChecker(si), n_(n), valid_(valid) {}
  bool isValid(const ob::State* state) const override {
    return si_->satisfiesBounds(state) && valid_(ToVector(state, n_));
  }

 private:
  int n_;
  const std::function<bool(const VectorJ&)>& valid_;
};

std::vector<VectorJ> ToWaypoints(const og::PathGeometric& path, int n) {
  std::vector<VectorJ> waypoints;
  for (std::size_t k = 0; k < path.getStateCount(); ++k)
    waypoints.push_back(ToVector(path.getState(k), n));
  return waypoints;
}

}  // namespace

OmplPaths PlanRealVectorPath(const controller::JointLimits& bounds,
                             const std::function<bool(const VectorJ&)>& valid,
                             const VectorJ& start, const VectorJ& goal, double resolution,
                             std::uint64_t max_iterations, double planning_time_s,
                             int max_simplify_rounds, std::uint32_t seed) {
  static std::once_flag quiet;
  std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });

  const int n = static_cast<int>(start.size());
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(n));
  ob::RealVectorBounds space_bounds(static_cast<unsigned int>(n));
  for (int i = 0; i < n; ++i) {
    space_bounds.setLow(static_cast<unsigned int>(i), bounds.lower[i]);
    space_bounds.setHigh(static_cast<unsigned int>(i), bounds.upper[i]);
  }
  space->setBounds(space_bounds);
  auto samplers_made = std::make_shared<std::uint64_t>(0);
  const std::uint32_t sampler_seed = StreamSeed(seed, kSampler);
  space->setStateSamplerAllocator([samplers_made, sampler_seed](const ob::StateSpace* s) {
    return std::make_shared<SeededStateSampler>(s, StreamSeed(sampler_seed, (*samplers_made)++));
  });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<FunctionValidityChecker>(si, n, valid));
  si->setStateValidityCheckingResolution(resolution / space->getMaximumExtent());
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start_state(space), goal_state(space);
  for (int i = 0; i < n; ++i) {
    start_state[static_cast<unsigned int>(i)] = start[i];
    goal_state[static_cast<unsigned int>(i)] = goal[i];
  }
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(start_state, goal_state);
  auto planner = std::make_shared<SeededRRTConnect>(si, StreamSeed(seed, kPlanner));
  planner->setProblemDefinition(problem);
  planner->setup();
  // The planner's loop checks the condition once an iteration: a count bounds it, the clock only
  // as a safety net (a plan must not depend on the machine's load).
  OmplPaths paths;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(planning_time_s));
  bool late = false;
  const ob::PlannerTerminationCondition stop([&paths, &late, max_iterations, deadline] {
    if (++paths.iterations > max_iterations) return true;
    late = std::chrono::steady_clock::now() >= deadline;
    return late;
  });
  const ob::PlannerStatus status = planner->solve(stop);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    paths.timed_out = late;
    return paths;
  }

  og::PathGeometric path(*problem->getSolutionPath()->as<og::PathGeometric>());
  paths.planned = ToWaypoints(path, n);
  SeededPathSimplifier simplifier(si, StreamSeed(seed, kSimplifier));
  for (int round = 0; round < max_simplify_rounds; ++round) {
    const bool reduced = simplifier.reduceVertices(path);
    const bool shortcut = simplifier.shortcutPath(path);
    if (!reduced && !shortcut) break;
  }
  paths.simplified = ToWaypoints(path, n);
  return paths;
}

}  // namespace ajar::geometry::internal
