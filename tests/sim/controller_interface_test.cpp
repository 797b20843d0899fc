// A controller of one's own through EpisodeOptions::custom_controller: it runs where the built-in
// laws run, and one that breaks the contract (robot_controller.h) ends its episode with
// `controller-error: ...`, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "ajar/config/world_file.h"
#include "ajar/robot/builtin_controllers.h"
#include "ajar/sim/episode.h"
#include "test_worlds.h"

namespace ajar::sim {

using controller::VectorJ;
using config::LoadWorldFile;
using config::WorldSpec;
using robot::Actuation;
using robot::BuiltinController;
using robot::CommandMode;
using robot::ControllerContext;
using robot::ControllerFactory;
using robot::ControllerKind;
using robot::ControllerTelemetry;
using robot::RobotCommand;
using robot::RobotController;
using robot::RobotState;
using robot::RobotTakes;
using robot::TaskHint;

namespace {

const WorldSpec& Kitchen() {
  static const WorldSpec world = LoadWorldFile(testing::KitchenWorldPath());
  return world;
}
int Drawer() { return *Kitchen().FindMechanism("drawer"); }

// Holds the start posture through the joint set-point interface, then (from cycle `bad_cycle` on)
// sends what `spoil` makes of the command.
class ScriptedController final : public RobotController {
 public:
  using Spoil = void (*)(const ControllerContext&, RobotCommand*);
  ScriptedController(const ControllerContext& context, int bad_cycle, Spoil spoil)
      : context_(context), bad_cycle_(bad_cycle), spoil_(spoil) {}
  void Start(const RobotState& state, const TaskHint& hint) override {
    q_start_ = state.q;
    telemetry_.q_d = state.q;
    telemetry_.d_hat_W = hint.initial_direction_W;
  }
  void Update(const RobotState&, RobotCommand* command) noexcept override {
    command->mode = CommandMode::kJointSetpoint;
    command->q_d_rad = q_start_;
    if (cycle_++ >= bad_cycle_ && spoil_ != nullptr) spoil_(context_, command);
  }
  const ControllerTelemetry& telemetry() const override { return telemetry_; }

 private:
  ControllerContext context_;
  int bad_cycle_;
  Spoil spoil_;
  int cycle_ = 0;
  VectorJ q_start_;
  ControllerTelemetry telemetry_;
};

ControllerFactory Scripted(int bad_cycle, ScriptedController::Spoil spoil) {
  return {"scripted", std::nullopt, [bad_cycle, spoil](const ControllerContext& context) {
            return std::make_unique<ScriptedController>(context, bad_cycle, spoil);
          }};
}

EpisodeResult RunWith(const ControllerFactory& factory) {
  EpisodeOptions options;
  options.custom_controller = factory;
  return RunEpisode(Kitchen(), Drawer(), options);
}

TEST(ControllerInterfaceTest, ABuiltInLawUnderAnotherNameRunsTheSameEpisode) {
  ControllerFactory joint = BuiltinController(ControllerKind::kJoint, Kitchen().params);
  joint.name = "my_joint";
  const EpisodeResult custom = RunWith(joint);
  const EpisodeResult builtin = RunEpisode(Kitchen(), Drawer(), {});
  EXPECT_EQ(custom.controller, "my_joint");
  EXPECT_EQ(builtin.controller, "joint");
  EXPECT_TRUE(custom.success) << custom.reason;
  EXPECT_EQ(custom.steps, builtin.steps);
  EXPECT_EQ(custom.opening, builtin.opening);
  EXPECT_EQ(custom.peak_force_N, builtin.peak_force_N);
}

TEST(ControllerInterfaceTest, TheContextIsTheRobotsOwnModel) {
  std::optional<ControllerContext> seen;
  ControllerFactory spy{"spy", std::nullopt, [&seen](const ControllerContext& context) {
                          seen.emplace(context);
                          return std::make_unique<ScriptedController>(context, 1 << 30, nullptr);
                        }};
  const EpisodeResult result = RunWith(spy);
  ASSERT_TRUE(seen);
  EXPECT_EQ(seen->chain.num_joints(), 7);  // the LWR
  EXPECT_EQ(seen->actuation, Actuation::kTorque);
  EXPECT_EQ(seen->control_period_s, Kitchen().time_step_s);
  EXPECT_EQ(seen->wrist_sensor, nullptr);
  EXPECT_EQ(seen->platform, nullptr);
  EXPECT_TRUE(seen->hint.initial_direction_W.isApprox(Kitchen().mechanisms[Drawer()].initial_direction_W));
  EXPECT_EQ(seen->joint_limits.lower.size(), 7);
  EXPECT_TRUE(RobotTakes(seen->actuation, CommandMode::kJointSetpoint));
  EXPECT_FALSE(RobotTakes(seen->actuation, CommandMode::kJointVelocity));
  EXPECT_EQ(result.reason, "time-limit");  // holding still opens nothing
}

TEST(ControllerInterfaceTest, ANonFiniteCommandIsAControllerError) {
  const EpisodeResult result = RunWith(Scripted(10, [](const ControllerContext&, RobotCommand* c) {
    c->q_d_rad[3] = std::numeric_limits<double>::quiet_NaN();
  }));
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.reason, "controller-error: non-finite joint command");
  EXPECT_EQ(result.steps, 10);  // ten good cycles, stopped at the eleventh before it reached the robot
}

TEST(ControllerInterfaceTest, AWronglySizedCommandIsAControllerError) {
  EXPECT_EQ(RunWith(Scripted(0, [](const ControllerContext&, RobotCommand* c) { c->q_d_rad.resize(6); }))
                .reason,
            "controller-error: joint set-point command of the wrong size (q_d_rad)");
  EXPECT_EQ(RunWith(Scripted(0, [](const ControllerContext&, RobotCommand* c) {
              c->mode = CommandMode::kJointTorque;
              c->tau_Nm = VectorJ::Zero(2);
            })).reason,
            "controller-error: joint torque command of the wrong size (tau_Nm)");
}

TEST(ControllerInterfaceTest, AModeTheRobotDoesNotTakeIsAControllerError) {
  const EpisodeResult result = RunWith(Scripted(0, [](const ControllerContext& context, RobotCommand* c) {
    c->mode = CommandMode::kJointVelocity;
    c->qdot_rad_per_s = VectorJ::Zero(context.chain.num_joints());
  }));
  EXPECT_EQ(result.reason, "controller-error: this robot does not take joint velocities");
}

// A controller that cannot compute a command (an interpreter's exception, say) says why through
// failure(): the episode ends with it before that cycle's command reaches the robot.
class FailingAt final : public RobotController {
 public:
  explicit FailingAt(int cycle) : cycle_(cycle) {}
  void Start(const RobotState& state, const TaskHint&) override { q_ = state.q; }
  void Update(const RobotState&, RobotCommand* command) noexcept override {
    command->mode = CommandMode::kJointSetpoint;
    command->q_d_rad = q_;
    if (calls_++ == cycle_) failure_ = "ValueError: no estimate";
  }
  const ControllerTelemetry& telemetry() const override { return telemetry_; }
  const char* failure() const noexcept override { return failure_; }

 private:
  int cycle_;
  int calls_ = 0;
  const char* failure_ = nullptr;
  VectorJ q_;
  ControllerTelemetry telemetry_;
};

TEST(ControllerInterfaceTest, AFailureTheControllerReportsIsAControllerError) {
  const EpisodeResult result = RunWith({"failing", std::nullopt, [](const ControllerContext&) {
                                          return std::make_unique<FailingAt>(25);
                                        }});
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.reason, "controller-error: ValueError: no estimate");
  EXPECT_EQ(result.steps, 25);  // the failed cycle's command never reached the robot
}

TEST(ControllerInterfaceTest, ASetUpThatThrowsIsAControllerError) {
  const EpisodeResult from_make = RunWith({"bad", std::nullopt,
                                           [](const ControllerContext&) -> std::unique_ptr<RobotController> {
                                             throw std::runtime_error("no gains for this robot");
                                           }});
  EXPECT_EQ(from_make.reason, "controller-error: make threw: no gains for this robot");
  EXPECT_EQ(RunWith({"null", std::nullopt, [](const ControllerContext&) {
                       return std::unique_ptr<RobotController>();
                     }}).reason,
            "controller-error: make returned no controller");
}

TEST(ControllerInterfaceTest, OptionsAskingForTwoControllersOrAnUnnamedOneAreRejected) {
  EpisodeOptions both;
  both.controller = ControllerKind::kJoint;
  both.custom_controller = Scripted(0, nullptr);
  EXPECT_THROW(RunEpisode(Kitchen(), Drawer(), both), ConfigError);
  EpisodeOptions unnamed;
  unnamed.custom_controller = Scripted(0, nullptr);
  unnamed.custom_controller->name.clear();
  EXPECT_THROW(RunEpisode(Kitchen(), Drawer(), unnamed), ConfigError);
}

TEST(ControllerInterfaceTest, ABuiltInLawTheRobotCannotRunIsAConfigError) {
  ControllerFactory cartesian = BuiltinController(ControllerKind::kCartesian, Kitchen().params);
  EXPECT_THROW(RunWith(cartesian), ConfigError);  // the LWR has no platform or wrist sensor
}

}  // namespace
}  // namespace ajar::sim
