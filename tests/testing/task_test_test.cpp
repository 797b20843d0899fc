// ajar::testing: RunTask runs a task and its verdict says which expectation failed and by how much.
#include "ajar/testing/task_test.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "ajar/config/world_file.h"
#include "ajar/robot/builtin_controllers.h"
#include "test_worlds.h"

namespace ajar {
namespace {

using ajar::testing::CheckTask;
using ajar::testing::RunTask;
using ajar::testing::TaskExpectations;

const config::WorldSpec& Kitchen() {
  static const config::WorldSpec world = config::LoadWorldFile(sim::testing::KitchenWorldPath());
  return world;
}
robot::ControllerFactory Joint() { return robot::BuiltinController(robot::ControllerKind::kJoint, Kitchen().params); }

sim::EpisodeResult Result() {
  sim::EpisodeResult r;
  r.mechanism = "drawer";
  r.controller = "pull";
  r.success = false;
  r.reason = "time-limit";
  r.opening = 0.15;
  r.target = 0.30;
  r.opening_unit = "m";
  r.time_s = 10;
  r.peak_force_N = 45.5;
  r.has_base = true;
  r.min_arm_base_distance_m = -0.012;
  return r;
}

TEST(TaskTestTest, TheMessageSaysWhichExpectationFailedAndByHowMuch) {
  const ::testing::AssertionResult verdict =
      CheckTask(Result(), {.opened_to_target = true, .max_time_s = 8, .max_peak_force_N = 40,
                           .no_arm_base_collision = true},
                "/tmp/trace.csv");
  EXPECT_FALSE(verdict);
  EXPECT_EQ(std::string(verdict.message()),
            "task 'drawer' with controller 'pull': ended 'time-limit' at 10.000 s, opening 0.15 m "
            "of 0.3, peak force 45.50 N\n"
            "  trace: /tmp/trace.csv\n"
            "failed expectations:\n"
            "  - not opened to target: opening 0.15 of 0.3 m (50%), ended 'time-limit'\n"
            "  - too slow: 10.000 s, limit 8.000 s (over by 2.000 s)\n"
            "  - peak force 45.50 N above the limit 40.00 N (by 5.50 N)\n"
            "  - the arm reached 12.0 mm into its platform\n");
}

TEST(TaskTestTest, OnlyWhatIsAskedForIsChecked) {
  EXPECT_TRUE(CheckTask(Result(), TaskExpectations().PeakForceBelow(50), ""));
  sim::EpisodeResult stationary = Result();
  stationary.has_base = false;  // no platform: nothing to collide with
  EXPECT_TRUE(CheckTask(stationary, TaskExpectations().NoArmBaseCollision(), ""));
}

TEST(TaskTestTest, RunTaskOpensTheDrawerAndWritesTheTrace) {
  const std::string trace = ::testing::TempDir() + "ajar_task_test_drawer.csv";
  std::filesystem::remove(trace);
  sim::EpisodeResult result;
  EXPECT_TRUE(RunTask(Kitchen(), "drawer", Joint(),
                      {.opened_to_target = true, .max_time_s = 10, .max_peak_force_N = 60},
                      {.trace_path = trace}, &result));
  EXPECT_TRUE(result.success);
  std::ifstream file(trace);
  std::string line;
  std::getline(file, line);
  EXPECT_EQ(line, "# world: " + Kitchen().path);
}

TEST(TaskTestTest, AFailedTaskNamesItsTrace) {
  const ::testing::AssertionResult verdict =
      RunTask(Kitchen(), "drawer", Joint(), TaskExpectations().OpenedToTarget().PeakForceBelow(1));
  EXPECT_FALSE(verdict);
  const std::string message = verdict.message();
  EXPECT_NE(message.find("above the limit 1.00 N"), std::string::npos) << message;
  EXPECT_NE(message.find("trace: " + ::testing::TempDir() +
                         "ajar-TaskTestTest.AFailedTaskNamesItsTrace-drawer.csv"),
            std::string::npos)
      << message;
}

// A controller that reports no telemetry (no q_d) still gets its trace: nan in the q_d columns.
class SilentController final : public robot::RobotController {
 public:
  void Start(const robot::RobotState& state, const robot::TaskHint&) override { q_ = state.q; }
  void Update(const robot::RobotState&, robot::RobotCommand* command) noexcept override {
    command->mode = robot::CommandMode::kJointSetpoint;
    command->q_d_rad = q_;
  }
  const robot::ControllerTelemetry& telemetry() const override { return telemetry_; }

 private:
  controller::VectorJ q_;
  robot::ControllerTelemetry telemetry_;  // q_d left empty
};

TEST(TaskTestTest, AControllerWithoutTelemetryGetsNanSetPointsInItsTrace) {
  const std::string trace = ::testing::TempDir() + "ajar_task_test_silent.csv";
  const robot::ControllerFactory silent{"silent", std::nullopt, [](const robot::ControllerContext&) {
                                        return std::make_unique<SilentController>();
                                      }};
  sim::EpisodeResult result;
  EXPECT_FALSE(RunTask(Kitchen(), "drawer", silent, TaskExpectations().OpenedToTarget(),
                       {.trace_path = trace}, &result));
  EXPECT_EQ(result.reason, "time-limit");
  std::ifstream file(trace);
  std::string line, last;
  while (std::getline(file, line)) last = line;
  int nans = 0;
  for (std::size_t at = last.find(",nan"); at != std::string::npos; at = last.find(",nan", at + 1)) ++nans;
  EXPECT_EQ(nans, 7) << last;  // the LWR's seven q_d columns
}

TEST(TaskTestTest, AnUnknownMechanismFailsWithTheKnownOnes) {
  const ::testing::AssertionResult verdict = RunTask(Kitchen(), "fridge", Joint(), {});
  EXPECT_FALSE(verdict);
  EXPECT_NE(std::string(verdict.message()).find("has no mechanism 'fridge' (it has cupboard_left, "),
            std::string::npos)
      << verdict.message();
}

}  // namespace
}  // namespace ajar
