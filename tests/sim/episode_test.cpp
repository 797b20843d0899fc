// End-to-end: whole episodes in Bullet with the shipped world and the one shipped parameter set.
#include "ajar/sim/episode.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ajar/config/world_file.h"
#include "ajar/geometry/kinematic_chain.h"
#include "test_worlds.h"

namespace ajar::sim {

using config::LoadWorldFile;
using config::MechanismSpec;
using config::WorldSpec;
using robot::ControllerKind;

namespace {

constexpr double kDeg = M_PI / 180.0;

class EpisodeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { world_ = new WorldSpec(LoadWorldFile(testing::DefaultWorldPath())); }
  static void TearDownTestSuite() { delete world_; }
  static int Index(const std::string& name) { return *world_->FindMechanism(name); }
  static EpisodeResult Run(const std::string& mechanism, ControllerKind kind,
                           std::function<void(const StepSample&)> observer = {}) {
    EpisodeOptions options;
    options.controller = kind;
    options.observer = std::move(observer);
    return RunEpisode(*world_, Index(mechanism), options);
  }
  static double ForceLimit() { return world_->params.force_limit.limit_N; }
  static WorldSpec* world_;
};
WorldSpec* EpisodeTest::world_ = nullptr;

// What every successful episode must show.
void ExpectOpenedCleanly(const EpisodeResult& r, double time_limit_s, double max_estimate_error_deg,
                         double force_limit_N) {
  EXPECT_TRUE(r.success) << r.mechanism << ": " << r.reason;
  EXPECT_EQ(r.reason, "target-reached");
  EXPECT_GE(r.opening, r.target);
  EXPECT_LT(r.time_s, time_limit_s);
  EXPECT_LE(r.peak_force_N, 1.10 * force_limit_N);
  EXPECT_LT(r.max_estimate_error_deg, max_estimate_error_deg);
  EXPECT_GE(r.handle_travel_m, 0.02);  // so the estimate error was measured
  EXPECT_EQ(r.arm_contact_time_s, 0.0) << "first contact: " << r.first_contact;
}

TEST_F(EpisodeTest, JointLawOpensTheCupboardDoorTo80Degrees) {
  const EpisodeResult r = Run("cupboard_door", ControllerKind::kJoint);
  EXPECT_NEAR(r.target, 80 * kDeg, 1e-12);
  ExpectOpenedCleanly(r, 20.0, 5.0, ForceLimit());
}

TEST_F(EpisodeTest, JointLawPullsTheDrawerOut30Centimetres) {
  const EpisodeResult r = Run("drawer", ControllerKind::kJoint);
  EXPECT_DOUBLE_EQ(r.target, 0.30);
  ExpectOpenedCleanly(r, 10.0, 2.0, ForceLimit());
}

TEST_F(EpisodeTest, JointLawLiftsTheSash) {
  const EpisodeResult r = Run("sash", ControllerKind::kJoint);
  EXPECT_DOUBLE_EQ(r.target, 0.25);
  ExpectOpenedCleanly(r, 5.0, 2.0, ForceLimit());
}

// The paper's central result (Sec. 3.2): under joint compliance the baseline's force points far
// from its Cartesian set-point offset, so with the same force limit it cannot carry the 5 kg sash
// (49 N of weight plus friction), while eqs. (6)-(7) point the force along the estimate and lift it.
TEST_F(EpisodeTest, BaselineFailsOnTheSashBecauseItsForceIsMisaligned) {
  const geometry::KinematicChain chain = geometry::KinematicChain::FromUrdfFile(
      world_->robot.urdf_path, world_->robot.base_link, world_->robot.ee_link);
  geometry::KinematicsData at_q(chain), at_q_d(chain);
  double offset_angle_sum = 0, up_force_sum = 0;
  int samples = 0;
  const EpisodeResult follow = Run("sash", ControllerKind::kFollow, [&](const StepSample& s) {
    if (s.time_s < 1.0) return;  // let the force build up to the limit first
    geometry::ForwardKinematics(chain, world_->robot.X_WB, s.state->q, &at_q);
    geometry::ForwardKinematics(chain, world_->robot.X_WB, s.telemetry->q_d, &at_q_d);
    const Eigen::Vector3d offset = at_q_d.X_WE.translation() - at_q.X_WE.translation();
    offset_angle_sum += std::acos(std::clamp(offset.normalized().dot(s.f_WH.normalized()), -1.0, 1.0));
    up_force_sum += s.f_WH.z();
    ++samples;
  });
  ASSERT_GT(samples, 0);
  EXPECT_FALSE(follow.success);
  // Its force sits at the limit with nothing moving: the robot gives up (within 5 s, issue 7).
  EXPECT_EQ(follow.reason, "blocked");
  EXPECT_LT(follow.time_s, 5.0);
  EXPECT_LT(follow.opening, 0.01);
  // It did push as hard as it may: the failure is direction, not effort.
  EXPECT_GT(follow.peak_force_N, 0.95 * ForceLimit());
  EXPECT_LE(follow.peak_force_N, 1.10 * ForceLimit());
  const double mean_offset_angle_deg = offset_angle_sum / samples / kDeg;
  EXPECT_GT(mean_offset_angle_deg, 30.0);
  EXPECT_LT(up_force_sum / samples, 5.0 * 9.81);  // less than the weight points up

  const EpisodeResult joint = Run("sash", ControllerKind::kJoint);
  EXPECT_TRUE(joint.success) << joint.reason;
  EXPECT_LE(joint.peak_force_N, 1.10 * ForceLimit());
}

// The baseline is no straw man: on mechanisms without a heavy load it opens them too (the paper:
// 100% on the microwave door).
TEST_F(EpisodeTest, BaselineOpensTheDoorAndTheDrawer) {
  for (const std::string name : {"cupboard_door", "drawer"}) {
    const EpisodeResult r = Run(name, ControllerKind::kFollow);
    EXPECT_TRUE(r.success) << name << ": " << r.reason;
    EXPECT_LE(r.peak_force_N, 1.10 * ForceLimit()) << name;
  }
}

TEST_F(EpisodeTest, RunsAreBitIdentical) {
  const EpisodeResult a = Run("drawer", ControllerKind::kJoint);
  const EpisodeResult b = Run("drawer", ControllerKind::kJoint);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.opening, b.opening);
  EXPECT_EQ(a.peak_force_N, b.peak_force_N);
  EXPECT_EQ(a.perp_force_ratio, b.perp_force_ratio);
  EXPECT_EQ(a.p99_force_N, b.p99_force_N);
  EXPECT_EQ(a.mean_perp_force_N, b.mean_perp_force_N);
  EXPECT_EQ(a.max_estimate_error_deg, b.max_estimate_error_deg);
  EXPECT_EQ(a.handle_travel_m, b.handle_travel_m);
}

TEST_F(EpisodeTest, TimeLimitEndsAnEpisode) {
  WorldSpec short_world = *world_;
  short_world.mechanisms[Index("cupboard_door")].time_limit_s = 0.5;
  EpisodeOptions options;
  const EpisodeResult r = RunEpisode(short_world, Index("cupboard_door"), options);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "time-limit");
  EXPECT_NEAR(r.sim_time_s, 0.5, 1e-9);
  EXPECT_EQ(r.steps, 500);
}

TEST_F(EpisodeTest, UnreachableHandleEndsWithNoIk) {
  WorldSpec far_world = *world_;
  MechanismSpec& drawer = far_world.mechanisms[Index("drawer")];
  const Eigen::Vector3d shift(0, 2.0, 0);
  drawer.p_WH += shift;
  drawer.X_WM.translation() += shift;
  const EpisodeResult r = RunEpisode(far_world, Index("drawer"), EpisodeOptions{});
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "no-ik");
  EXPECT_EQ(r.steps, 0);
}

// The kitchen (worlds/kitchen.yaml): with the one shipped parameter set the joint law opens every
// mechanism in it to its target (doors hinged left and right, a microwave, a drop-down oven door,
// drawers, a 5 kg sash, a crank turned once, a spring-loaded door, friction- and damping-heavy
// variants, a URDF cabinet), within 110% of the force limit and without touching anything.
TEST(KitchenTest, JointLawOpensEveryMechanismWithOneParameterSet) {
  const WorldSpec kitchen = LoadWorldFile(testing::KitchenWorldPath());
  ASSERT_GE(kitchen.mechanisms.size(), 8u);
  const double force_limit_N = kitchen.params.force_limit.limit_N;
  bool crank = false;
  for (std::size_t i = 0; i < kitchen.mechanisms.size(); ++i) {
    const MechanismSpec& m = kitchen.mechanisms[i];
    const EpisodeResult r = RunEpisode(kitchen, static_cast<int>(i), EpisodeOptions{});
    EXPECT_TRUE(r.success) << m.name << ": " << r.reason << ", opening " << r.opening << " of " << r.target;
    EXPECT_GE(r.opening, m.target) << m.name;
    EXPECT_LT(r.time_s, m.time_limit_s) << m.name;
    EXPECT_LE(r.peak_force_N, 1.10 * force_limit_N) << m.name;
    EXPECT_GE(r.handle_travel_m, 0.02) << m.name;
    EXPECT_EQ(r.arm_contact_time_s, 0.0) << m.name << ", first contact: " << r.first_contact;
    if (m.type == MechanismSpec::Type::kContinuous) {
      crank = true;
      EXPECT_GE(r.opening, 2 * M_PI) << m.name << ": a whole turn, accumulated";
    }
  }
  EXPECT_TRUE(crank) << "the kitchen has a crank";
}

}  // namespace
}  // namespace ajar::sim
