#pragma once
// End-to-end task tests for GoogleTest: run one task of a world with a controller and assert
// what matters for it, in one line,
//
//   const config::WorldSpec kitchen = config::LoadWorldFile(config::DataDir() + "/kitchen.yaml");
//   using ajar::testing::TaskExpectations;
//   EXPECT_TRUE(ajar::testing::RunTask(kitchen, "drawer", MyController(),
//                                      TaskExpectations().OpenedToTarget().WithinTime(10)
//                                          .PeakForceBelow(40).NoArmBaseCollision()));
//
// On failure the message lists every expectation that failed and by how much, the episode's end
// (its reason, opening, time, peak force) and the trace file (the columns of `ajar run --trace`,
// ajar/sim/trace_writer.h), written for every run so a failure can be plotted:
// `ajar plot trace <file>`.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>

#include "ajar/config/world_spec.h"
#include "ajar/robot/controller_context.h"
#include "ajar/sim/episode.h"

namespace ajar::testing {

/// What a task run must achieve. Each check is asked for explicitly; an unset optional is not
/// checked.
struct TaskExpectations {
  /// The mechanism reaches its target opening (the episode's reason is target-reached).
  bool opened_to_target = false;
  /// The episode ends within this simulated time, s (with opened_to_target: opened within it).
  std::optional<double> max_time_s;
  /// The largest handle force (EpisodeResult::peak_force_N, after the first 20 ms) at most, N.
  std::optional<double> max_peak_force_N;
  /// The arm never reaches into its own platform (EpisodeResult::min_arm_base_distance_m >= 0).
  /// Checked for a mobile robot only: a stationary arm has no platform to hit.
  bool no_arm_base_collision = false;

  // The same, one call each, for chaining on a temporary (designated initializers that skip a
  // field draw -Wmissing-field-initializers from GCC).
  TaskExpectations OpenedToTarget() const {
    return With(&TaskExpectations::opened_to_target, true);
  }
  TaskExpectations WithinTime(double s) const { return With(&TaskExpectations::max_time_s, s); }
  TaskExpectations PeakForceBelow(double N) const {
    return With(&TaskExpectations::max_peak_force_N, N);
  }
  TaskExpectations NoArmBaseCollision() const {
    return With(&TaskExpectations::no_arm_base_collision, true);
  }

 private:
  template <typename Field, typename Value>
  TaskExpectations With(Field TaskExpectations::*field, Value value) const {
    TaskExpectations copy = *this;
    copy.*field = value;
    return copy;
  }
};

/// Where a task run writes its trace.
struct TaskRunOptions {
  /// The trace file; empty: <::testing::TempDir()>/ajar-<test suite>.<test>-<mechanism>.csv.
  std::string trace_path;
  std::uint64_t seed = 0;  ///< the sensor noise seed (sim::EpisodeOptions::seed)
};

/// Runs mechanism `mechanism` (its name in the world file) of `world` with `controller` and checks
/// `expect`. Success, or a failure whose message says which expectations failed and by how much,
/// and where the trace is. `result`, when not null, receives the episode's result. An unknown
/// mechanism, a world or controller that cannot run (ConfigError, geometry::ModelError) fails
/// with the error's message instead of throwing.
::testing::AssertionResult RunTask(const config::WorldSpec& world, const std::string& mechanism,
                                   const robot::ControllerFactory& controller,
                                   const TaskExpectations& expect,
                                   const TaskRunOptions& options = {},
                                   sim::EpisodeResult* result = nullptr);

/// The expectation check alone, on a finished episode (RunTask's verdict; for tests of the
/// messages). `trace_path` is named in the message; empty: none.
::testing::AssertionResult CheckTask(const sim::EpisodeResult& result,
                                     const TaskExpectations& expect, const std::string& trace_path);

}  // namespace ajar::testing
