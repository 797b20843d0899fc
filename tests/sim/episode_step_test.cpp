// End-to-end: an Episode stepped by hand. It gives exactly RunEpisode's result, runs the same
// episode again on Reset(), reports what it steps (ground truth and the robot's view apart), and
// its control cycle allocates nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "ajar/config/world_file.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"
#include "ajar/sim/episode.h"
#include "allocation_counter.h"
#include "test_worlds.h"

namespace ajar::sim {

using config::LoadWorldFile;
using config::MechanismSpec;
using config::WorldSpec;

namespace {

const WorldSpec& DefaultWorld() {
  static const WorldSpec world = LoadWorldFile(testing::DefaultWorldPath());
  return world;
}
const WorldSpec& MobileWorld() {
  static const WorldSpec world = LoadWorldFile(testing::MobileWorldPath());
  return world;
}
const WorldSpec& Kitchen() {
  static const WorldSpec world = LoadWorldFile(testing::KitchenWorldPath());
  return world;
}

int Index(const WorldSpec& world, const std::string& name) { return *world.FindMechanism(name); }

EpisodeResult StepToTheEnd(Episode* episode) {
  episode->Reset();
  while (!episode->done()) episode->Step();
  return episode->Result();
}

// Every field of EpisodeResult, the wall-clock ones (wall_time_s, plan_time_ms) aside, exactly.
void ExpectSameRun(const EpisodeResult& a, const EpisodeResult& b) {
#define AJAR_EXPECT_FIELD(field) EXPECT_EQ(a.field, b.field) << #field
  AJAR_EXPECT_FIELD(world);
  AJAR_EXPECT_FIELD(mechanism);
  AJAR_EXPECT_FIELD(controller);
  AJAR_EXPECT_FIELD(success);
  AJAR_EXPECT_FIELD(reason);
  AJAR_EXPECT_FIELD(opening);
  AJAR_EXPECT_FIELD(target);
  AJAR_EXPECT_FIELD(opening_unit);
  AJAR_EXPECT_FIELD(time_s);
  AJAR_EXPECT_FIELD(peak_force_N);
  AJAR_EXPECT_FIELD(perp_force_ratio);
  AJAR_EXPECT_FIELD(p99_force_N);
  AJAR_EXPECT_FIELD(force_above_limit_share);
  AJAR_EXPECT_FIELD(mean_perp_force_N);
  AJAR_EXPECT_FIELD(max_estimate_error_deg);
  AJAR_EXPECT_FIELD(handle_travel_m);
  AJAR_EXPECT_FIELD(max_grasp_error_m);
  AJAR_EXPECT_FIELD(min_joint_limit_margin_deg);
  AJAR_EXPECT_FIELD(arm_contact_time_s);
  AJAR_EXPECT_FIELD(max_contact_force_N);
  AJAR_EXPECT_FIELD(first_contact);
  AJAR_EXPECT_FIELD(base_contact_time_s);
  AJAR_EXPECT_FIELD(first_base_contact);
  AJAR_EXPECT_FIELD(has_base);
  AJAR_EXPECT_FIELD(min_arm_base_distance_m);
  AJAR_EXPECT_FIELD(min_arm_zone_distance_m);
  AJAR_EXPECT_FIELD(base_travel_m);
  AJAR_EXPECT_FIELD(base_rotation_deg);
  AJAR_EXPECT_FIELD(approached);
  AJAR_EXPECT_FIELD(approach_time_s);
  AJAR_EXPECT_FIELD(path_clearance_m);
  AJAR_EXPECT_FIELD(sim_time_s);
  AJAR_EXPECT_FIELD(steps);
#undef AJAR_EXPECT_FIELD
}

// The world with sensor faults: encoder noise and a control delay of `delay_cycles`.
WorldSpec WithFaults(WorldSpec world, int delay_cycles) {
  world.params.faults.encoder_noise_rad = 1e-4;
  world.params.faults.control_delay_cycles = delay_cycles;
  return world;
}

TEST(EpisodeStepTest, SteppedByHandTheGraspedDoorIsRunEpisode) {
  const int door = Index(DefaultWorld(), "cupboard_door");
  Episode episode(DefaultWorld(), door, {});
  const EpisodeResult stepped = StepToTheEnd(&episode);
  EXPECT_EQ(stepped.reason, "target-reached");
  ExpectSameRun(stepped, RunEpisode(DefaultWorld(), door, {}));
}

TEST(EpisodeStepTest, SteppedByHandTheMobileDrawerIsRunEpisode) {
  const int drawer = Index(MobileWorld(), "drawer");
  Episode episode(MobileWorld(), drawer, {});
  const EpisodeResult stepped = StepToTheEnd(&episode);
  EXPECT_EQ(stepped.reason, "target-reached");
  EXPECT_TRUE(stepped.has_base);
  EXPECT_GT(stepped.base_travel_m, 0);
  ExpectSameRun(stepped, RunEpisode(MobileWorld(), drawer, {}));
}

TEST(EpisodeStepTest, SteppedByHandAStartFromHomeIsRunEpisode) {
  EpisodeOptions options;
  options.start = EpisodeStart::kHome;
  const int drawer = Index(Kitchen(), "drawer");
  Episode episode(Kitchen(), drawer, options);
  const EpisodeResult stepped = StepToTheEnd(&episode);
  EXPECT_EQ(stepped.reason, "target-reached");
  EXPECT_TRUE(stepped.approached);
  EXPECT_GT(stepped.approach_time_s, 0);
  ExpectSameRun(stepped, RunEpisode(Kitchen(), drawer, options));
}

// Planning, the approach, the faults' noise: all start again from the same seed.
TEST(EpisodeStepTest, ResetRunsTheSameEpisodeAgain) {
  EpisodeOptions options;
  options.start = EpisodeStart::kHome;
  options.seed = 7;
  const WorldSpec kitchen = WithFaults(Kitchen(), 1);
  Episode episode(kitchen, Index(kitchen, "drawer"), options);
  const EpisodeResult first = StepToTheEnd(&episode);
  EXPECT_TRUE(first.approached);
  ExpectSameRun(first, StepToTheEnd(&episode));
  // Reset in the middle of a run forgets it.
  episode.Reset();
  for (int k = 0; k < 300 && !episode.done(); ++k) episode.Step();
  ExpectSameRun(first, StepToTheEnd(&episode));
}

TEST(EpisodeStepTest, AccessorsReportTheWorldAsItIs) {
  const WorldSpec& world = DefaultWorld();
  const int door = Index(world, "cupboard_door");
  const MechanismSpec& mechanism = world.mechanisms[static_cast<std::size_t>(door)];
  StepSample last;
  EpisodeOptions options;
  options.observer = [&last](const StepSample& sample) { last = sample; };
  Episode episode(world, door, options);
  EXPECT_EQ(episode.phase(), EpisodePhase::kNotReset);
  episode.Step();  // nothing to step yet
  EXPECT_EQ(episode.steps(), 0);

  episode.Reset();
  ASSERT_EQ(episode.phase(), EpisodePhase::kControl);
  // The hand-over of a grasped start: nothing has moved yet.
  EXPECT_EQ(episode.sim_time_s(), 0.0);
  EXPECT_EQ(episode.time_s(), 0.0);
  EXPECT_EQ(episode.steps(), 0);
  const MechanismTruth& truth = episode.true_mechanism();
  EXPECT_EQ(truth.opening, 0.0);
  EXPECT_LT((truth.p_WH - mechanism.p_WH).norm(), 1e-9);
  // A revolute door's tangent: axis x (p_WH - p_WA), normalised.
  const Eigen::Vector3d tangent_W =
      mechanism.axis_W.cross(mechanism.p_WH - mechanism.p_WA).normalized();
  EXPECT_LT((truth.tangent_W - tangent_W).norm(), 1e-9);
  // The arm stands where the start grasp's IK put it.
  const robot::RobotSpec robot = world.RobotForTask(door);
  const geometry::KinematicChain chain = robot::LoadRobotChain(world.robot);
  const auto start = robot::SolveStartGrasp(chain, robot, mechanism.p_WH,
                                            robot::StartGraspSeed(chain, robot, mechanism.p_WH));
  ASSERT_TRUE(start);
  EXPECT_LT((episode.true_state().q - start->q).cwiseAbs().maxCoeff(), 1e-12);
  // Without faults the controller sees the truth itself.
  EXPECT_EQ(&episode.seen_state(), &episode.true_state());
  // The command before the controller's first: hold still.
  EXPECT_EQ(episode.last_command().q_d_rad, episode.true_state().q);
  EXPECT_EQ(episode.last_command().tau_Nm, controller::VectorJ::Zero(7));

  const double dt = world.time_step_s;
  for (int k = 1; k <= 50; ++k) {
    episode.Step();
    ASSERT_FALSE(episode.done()) << episode.Result().reason;
    EXPECT_NEAR(episode.sim_time_s(), k * dt, 1e-12);
    EXPECT_NEAR(episode.time_s(), k * dt, 1e-12);
    EXPECT_EQ(episode.true_state().time_s, episode.time_s());
    EXPECT_EQ(episode.steps(), k);
    // The observer was shown the same truth.
    EXPECT_EQ(last.opening, episode.true_mechanism().opening);
    EXPECT_EQ(last.f_WH, episode.true_handle_force_W());
    EXPECT_EQ(last.state, &episode.true_state());
  }
  EXPECT_EQ(episode.last_command().mode, robot::CommandMode::kJointSetpoint);
  EXPECT_NEAR(episode.telemetry().d_hat_W.norm(), 1.0, 1e-9);
  EXPECT_EQ(episode.true_platform_pose().matrix(), Eigen::Isometry3d::Identity().matrix());
  // The figures so far: 50 steps, no verdict yet.
  const EpisodeResult so_far = episode.Result();
  EXPECT_EQ(so_far.reason, "");
  EXPECT_EQ(so_far.steps, 50);
  EXPECT_NEAR(so_far.time_s, 50 * dt, 1e-12);
  EXPECT_EQ(so_far.opening, episode.true_mechanism().opening);
}

TEST(EpisodeStepTest, UnderFaultsTheControllerSeesOtherThanTheTruth) {
  const int delay = 2;
  const WorldSpec world = WithFaults(DefaultWorld(), delay);
  Episode episode(world, Index(world, "cupboard_door"), {});
  episode.Reset();
  ASSERT_EQ(episode.phase(), EpisodePhase::kControl);
  EXPECT_NE(&episode.seen_state(), &episode.true_state());
  for (int k = 0; k < 5; ++k) episode.Step();
  const robot::RobotState& seen = episode.seen_state();
  const robot::RobotState& truth = episode.true_state();
  // The state of two cycles ago, with noise of 1e-4 rad on each joint (well under 10 sigma).
  EXPECT_NEAR(seen.time_s, truth.time_s - delay * world.time_step_s, 1e-12);
  EXPECT_NE(seen.q, truth.q);
  EXPECT_LT((seen.q - truth.q).cwiseAbs().maxCoeff(), 1e-2);
}

// A start on the handle: before the first step the arm's joint impedance already holds it at
// rest (q_d = q, qdot = 0), so its torque sensors read g(q) exactly, not zero: a zero reading is
// a phantom push of the arm's weight that turned cranks the wrong way at N = 10.
TEST(EpisodeStepTest, TheJointTorqueSensorsReadTheHoldingTorqueAtTheStart) {
  const WorldSpec& world = DefaultWorld();
  Episode episode(world, Index(world, "drawer"), {});
  episode.Reset();
  ASSERT_EQ(episode.phase(), EpisodePhase::kControl);
  const robot::RobotState& state = episode.true_state();
  ASSERT_TRUE(state.has_joint_torque);
  const geometry::KinematicChain chain = robot::LoadRobotChain(world.robot);
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, world.robot.X_WB, state.q, &data);
  controller::VectorJ g(chain.num_joints());
  geometry::GravityTorques(chain, data, world.gravity_W, &g);
  EXPECT_GT(g.norm(), 1.0);
  EXPECT_LT((state.tau_J_Nm - g).cwiseAbs().maxCoeff(), 1e-9) << state.tau_J_Nm.transpose();
}

TEST(EpisodeStepTest, StepAfterTheEndDoesNothing) {
  Episode episode(DefaultWorld(), Index(DefaultWorld(), "drawer"), {});
  const EpisodeResult end = StepToTheEnd(&episode);
  ASSERT_EQ(episode.phase(), EpisodePhase::kDone);
  const double opening = episode.true_mechanism().opening;
  for (int k = 0; k < 3; ++k) episode.Step();
  EXPECT_EQ(episode.steps(), end.steps);
  EXPECT_EQ(episode.sim_time_s(), end.sim_time_s);
  EXPECT_EQ(episode.true_mechanism().opening, opening);
  ExpectSameRun(episode.Result(), end);
  EXPECT_EQ(episode.Result().wall_time_s, end.wall_time_s);
}

TEST(EpisodeStepTest, AControllerThatCannotBeMadeEndsTheEpisodeInReset) {
  EpisodeOptions options;
  options.custom_controller = robot::ControllerFactory{
      "refuses", std::nullopt,
      [](const robot::ControllerContext&) -> std::unique_ptr<robot::RobotController> {
        throw std::runtime_error("no gains for this robot");
      }};
  Episode episode(DefaultWorld(), Index(DefaultWorld(), "drawer"), options);
  episode.Reset();
  EXPECT_TRUE(episode.done());
  EXPECT_EQ(episode.Result().reason, "controller-error: make threw: no gains for this robot");
  EXPECT_EQ(episode.Result().steps, 0);
  EXPECT_EQ(episode.telemetry().verdict, controller::StallVerdict::kWorking);  // the default
}

// The real-time contract of the whole cycle: sensors, controller, low-level layer, physics,
// checks and metrics.
TEST(EpisodeStepTest, AControlCycleAllocatesNothing) {
  if (!test_support::CountsAllocations()) GTEST_SKIP() << "allocations are not counted here";
  EpisodeOptions options;
  options.controller = robot::ControllerKind::kJoint;
  Episode episode(DefaultWorld(), Index(DefaultWorld(), "cupboard_door"), options);
  episode.Reset();
  ASSERT_EQ(episode.phase(), EpisodePhase::kControl);
  episode.Step();
  test_support::AllocationCounter counter;
  for (int k = 0; k < 500; ++k) episode.Step();
  const long allocations = counter.Stop();
  ASSERT_FALSE(episode.done()) << episode.Result().reason;
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace ajar::sim
