#include "ajar/testing/task_test.h"

#include <cstdio>
#include <exception>
#include <memory>

#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"  // LoadRobotChain: the build-tree header, not installed
#include "ajar/sim/trace_writer.h"

namespace ajar::testing {
namespace {

std::string Format(const char* format, double a, double b, double c) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b, c);
  return buffer;
}

std::string DefaultTracePath(const std::string& mechanism) {
  std::string name = "ajar";
  if (const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info())
    name += std::string("-") + test->test_suite_name() + "." + test->name();
  name += "-" + mechanism + ".csv";
  for (char& c : name)
    if (c == '/' || c == ' ') c = '_';  // parameterised tests' names hold '/'
  return ::testing::TempDir() + name;
}

}  // namespace

::testing::AssertionResult CheckTask(const sim::EpisodeResult& r, const TaskExpectations& expect,
                                     const std::string& trace_path) {
  std::string failed;
  const char* unit = r.opening_unit.c_str();
  if (expect.opened_to_target && !r.success)
    failed += Format("  - not opened to target: opening %.4g of %.4g", r.opening, r.target, 0) +
              " " + unit + " (" + Format("%.0f%%", 100.0 * r.opening / r.target, 0, 0) +
              "), ended '" + r.reason + "'\n";
  if (expect.max_time_s && r.time_s > *expect.max_time_s)
    failed += Format("  - too slow: %.3f s, limit %.3f s (over by %.3f s)\n", r.time_s,
                     *expect.max_time_s, r.time_s - *expect.max_time_s);
  if (expect.max_peak_force_N && r.peak_force_N > *expect.max_peak_force_N)
    failed += Format("  - peak force %.2f N above the limit %.2f N (by %.2f N)\n", r.peak_force_N,
                     *expect.max_peak_force_N, r.peak_force_N - *expect.max_peak_force_N);
  if (expect.no_arm_base_collision && r.has_base && r.min_arm_base_distance_m < 0)
    failed += Format("  - the arm reached %.1f mm into its platform\n",
                     -1000.0 * r.min_arm_base_distance_m, 0, 0);
  const std::string summary =
      "task '" + r.mechanism + "' with controller '" + r.controller + "': ended '" + r.reason +
      "'" + Format(" at %.3f s, opening %.4g", r.time_s, r.opening, 0) + " " + unit +
      Format(" of %.4g, peak force %.2f N", r.target, r.peak_force_N, 0) + "\n" +
      (trace_path.empty() ? std::string() : "  trace: " + trace_path + "\n");
  if (failed.empty()) return ::testing::AssertionSuccess() << summary;
  return ::testing::AssertionFailure() << summary << "failed expectations:\n" << failed;
}

::testing::AssertionResult RunTask(const config::WorldSpec& world, const std::string& mechanism,
                                   const robot::ControllerFactory& controller,
                                   const TaskExpectations& expect, const TaskRunOptions& options,
                                   sim::EpisodeResult* result) {
  const std::optional<int> index = world.FindMechanism(mechanism);
  if (!index) {
    std::string known;
    for (const config::MechanismSpec& m : world.mechanisms)
      known += (known.empty() ? "" : ", ") + m.name;
    return ::testing::AssertionFailure()
           << world.path << " has no mechanism '" << mechanism << "' (it has " << known << ")";
  }
  const std::string trace_path = options.trace_path.empty() ? DefaultTracePath(mechanism)
                                                            : options.trace_path;
  sim::EpisodeOptions episode;
  episode.custom_controller = controller;
  episode.seed = options.seed;
  sim::EpisodeResult run;
  try {
    sim::TraceWriter trace(trace_path, robot::LoadRobotChain(world.robot).num_joints());
    trace.Describe(world, *index, episode);
    episode.observer = [&trace](const sim::StepSample& sample) { trace.Write(sample); };
    run = sim::RunEpisode(world, *index, episode);
  } catch (const std::exception& error) {
    return ::testing::AssertionFailure() << "task '" << mechanism << "' with controller '"
                                         << controller.name << "' could not run: " << error.what();
  }
  if (result != nullptr) *result = run;
  return CheckTask(run, expect, trace_path);
}

}  // namespace ajar::testing
