// End-to-end: the mobile manipulator from home, in worlds/mobile.yaml and in the kitchen
// (worlds/kitchen_mobile.yaml). It places its base on its own model (a reachable, collision-free
// pose), drives there in Bullet, plans its arm from where the base stopped, grasps the handle and
// opens the mechanism with the Cartesian law, its platform kept from the furniture by the base's
// obstacle field; planning failures end as results before any simulation.
#include <gtest/gtest.h>

#include <string>

#include "ajar/config/world_file.h"
#include "ajar/geometry/base_placement.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"
#include "ajar/sim/approach.h"
#include "ajar/sim/episode.h"
#include "ajar/sim/world_model.h"
#include "test_worlds.h"

namespace ajar::sim {

using config::FurnitureSpec;
using config::LoadWorldFile;
using config::MechanismSpec;
using config::WorldSpec;
using robot::LoadRobotChain;
using robot::LoadRobotPlatform;

namespace {

const WorldSpec& Mobile() {
  static const WorldSpec world = LoadWorldFile(testing::MobileWorldPath());
  return world;
}

struct HomeRun {
  EpisodeResult result;
  Eigen::Vector3d handover_pose_W = Eigen::Vector3d::Zero();  // the base when the controller starts
};

HomeRun FromHome(const WorldSpec& world, int mechanism, std::uint64_t seed = 0) {
  EpisodeOptions options;
  options.start = EpisodeStart::kHome;
  options.seed = seed;
  HomeRun run;
  bool first = true;
  options.observer = [&](const StepSample& sample) {
    if (first) run.handover_pose_W = PlanarPose(sample.X_WP);
    first = false;
  };
  run.result = RunEpisode(world, mechanism, options);
  return run;
}

class MobileFromHomeTest : public ::testing::TestWithParam<int> {};

TEST_P(MobileFromHomeTest, PlacesTheBaseDrivesApproachesGraspsAndOpens) {
  const WorldSpec& world = Mobile();
  const MechanismSpec& mechanism = world.mechanisms.at(static_cast<std::size_t>(GetParam()));
  const HomeRun run = FromHome(world, GetParam());
  const EpisodeResult& r = run.result;
  EXPECT_TRUE(r.success) << mechanism.name << ": " << r.reason << " (first contact '"
                         << r.first_contact << "')";
  EXPECT_EQ(r.reason, "target-reached");
  EXPECT_TRUE(r.approached);
  EXPECT_GT(r.plan_time_ms, 0);
  // Nothing touched, on the way or while opening; the base's path and the arm's keep their
  // clearances (the arm's 2 cm is the smaller).
  EXPECT_EQ(r.arm_contact_time_s, 0) << r.first_contact;
  EXPECT_GT(r.path_clearance_m, world.params.approach->world_clearance_m);
  // The arm never enters the critical zone around its platform, from the hand-over on.
  EXPECT_GT(r.min_arm_zone_distance_m, 0);
  EXPECT_GT(r.approach_time_s, 1.0);
  EXPECT_NEAR(r.sim_time_s, r.approach_time_s + r.time_s, 1e-9);
  EXPECT_LT(r.time_s, mechanism.time_limit_s);
  EXPECT_GE(r.opening, r.target);
  EXPECT_LT(r.max_grasp_error_m, 0.01);
  // The arm's base at the hand-over is within the placement's reach of the handle.
  const Eigen::Isometry3d X_WA = geometry::PlatformPoseFromPlanar(run.handover_pose_W) *
                                 world.robot.mobile_base->X_PA;
  const double reach = (mechanism.p_WH - X_WA.translation()).head<2>().norm();
  EXPECT_GT(reach, 0.45);
  EXPECT_LT(reach, 0.85);
}

INSTANTIATE_TEST_SUITE_P(EveryMechanism, MobileFromHomeTest, ::testing::Range(0, 3),
                         [](const ::testing::TestParamInfo<int>& param) {
                           return Mobile().mechanisms.at(static_cast<std::size_t>(param.param)).name;
                         });

const WorldSpec& MobileKitchen() {
  static const WorldSpec world =
      LoadWorldFile(testing::SourcePath("worlds/kitchen_mobile.yaml"));
  return world;
}

class MobileKitchenFromHomeTest : public ::testing::TestWithParam<int> {};

// Every kitchen mechanism: placed, driven to and grasped without a touch; the platform touches
// nothing while it opens (the obstacle field: without it the base backed into the crank and the
// back wall on six of the ten, up to 16 kN). The 5 kg sash opens within its 5 s since the limit
// acts on the measured hand force (mobile.measured_force): the commanded K_p |p_d - p| held it at
// 60 N while the hand lifted 49 N of weight and 2 N of friction, too slowly. One known limit,
// asserted as it is so that a change shows: the left cupboard door swings into the UR5's wrist,
// which the hand's opening (the last two links) does not cover.
TEST_P(MobileKitchenFromHomeTest, ApproachesWithoutATouchAndOpens) {
  const WorldSpec& world = MobileKitchen();
  const MechanismSpec& mechanism = world.mechanisms.at(static_cast<std::size_t>(GetParam()));
  const EpisodeResult r = FromHome(world, GetParam()).result;
  EXPECT_TRUE(r.approached);
  EXPECT_GT(r.approach_time_s, 1.0) << mechanism.name << ": " << r.reason;
  EXPECT_GT(r.path_clearance_m, world.params.approach->world_clearance_m);
  EXPECT_EQ(r.base_contact_time_s, 0) << mechanism.name << ": " << r.first_base_contact;
  EXPECT_TRUE(r.success) << mechanism.name << ": " << r.reason << " (first contact '"
                         << r.first_contact << "')";
  EXPECT_LT(r.time_s, mechanism.time_limit_s);
  if (mechanism.name == "cupboard_left") {
    EXPECT_NE(r.first_contact.find("mechanism/cupboard_left"), std::string::npos) << r.first_contact;
  } else {
    EXPECT_EQ(r.arm_contact_time_s, 0) << mechanism.name << ": " << r.first_contact;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryMechanism, MobileKitchenFromHomeTest, ::testing::Range(0, 10),
                         [](const ::testing::TestParamInfo<int>& param) {
                           return MobileKitchen()
                               .mechanisms.at(static_cast<std::size_t>(param.param))
                               .name;
                         });

TEST(MobileHomeStartTest, AWorldWithASceneHasItsFurnitureAndMechanisms) {
  const WorldSpec kitchen = LoadWorldFile(testing::KitchenWorldPath());
  const WorldSpec& mobile = MobileKitchen();
  ASSERT_EQ(mobile.mechanisms.size(), kitchen.mechanisms.size());
  ASSERT_EQ(mobile.furniture.size(), kitchen.furniture.size());
  for (std::size_t i = 0; i < kitchen.mechanisms.size(); ++i) {
    EXPECT_EQ(mobile.mechanisms[i].name, kitchen.mechanisms[i].name);
    EXPECT_EQ(mobile.mechanisms[i].p_WH, kitchen.mechanisms[i].p_WH);
    EXPECT_EQ(mobile.mechanisms[i].urdf_path, kitchen.mechanisms[i].urdf_path);
  }
  EXPECT_TRUE(mobile.robot.mobile_base.has_value());
  EXPECT_FALSE(kitchen.robot.mobile_base.has_value());
}

TEST(MobileHomeStartTest, TheMicrowaveIsReachedByDrivingOverAMetre) {
  const WorldSpec& world = Mobile();
  const int microwave = *world.FindMechanism("microwave");
  const HomeRun run = FromHome(world, microwave);
  ASSERT_TRUE(run.result.success) << run.result.reason;
  const Eigen::Vector3d start_W = PlanarPose(world.robot.mobile_base->X_WP);
  EXPECT_GT((run.handover_pose_W - start_W).head<2>().norm(), 1.0);
}

TEST(MobileHomeStartTest, TheSameSeedGivesTheSameEpisode) {
  const int microwave = *Mobile().FindMechanism("microwave");
  const HomeRun a = FromHome(Mobile(), microwave, 5);
  const HomeRun b = FromHome(Mobile(), microwave, 5);
  ASSERT_TRUE(a.result.success) << a.result.reason;
  EXPECT_EQ(a.result.steps, b.result.steps);
  EXPECT_EQ(a.result.opening, b.result.opening);
  EXPECT_EQ(a.result.approach_time_s, b.result.approach_time_s);
  EXPECT_EQ(a.handover_pose_W, b.handover_pose_W);
}

// A crate on the floor across the straight drive to the microwave: the base's path goes round it,
// and Bullet, the truth, sees nothing touched.
TEST(MobileHomeStartTest, ACrateInTheWayIsDrivenRound) {
  WorldSpec world = Mobile();
  const int microwave = *world.FindMechanism("microwave");
  const MechanismSpec& mechanism = world.mechanisms[static_cast<std::size_t>(microwave)];
  const geometry::KinematicChain chain = LoadRobotChain(world.robot);
  const geometry::PlatformModel platform = LoadRobotPlatform(world.robot);
  const auto plan = [&]() {
    const geometry::CollisionWorld model = BuildCollisionWorld(world);
    return PlanBase(world, chain, platform, model, mechanism, RobotHome(world), 0);
  };
  const BasePlan free = plan();
  ASSERT_EQ(free.status, geometry::ApproachStatus::kSolved) << free.detail;
  ASSERT_EQ(free.trajectory.waypoints().size(), 2u);  // straight
  const Eigen::Vector3d middle =
      0.5 * (Eigen::Vector3d(free.trajectory.waypoints().front()) +
             Eigen::Vector3d(free.trajectory.waypoints().back()));
  FurnitureSpec crate;
  crate.name = "crate";
  crate.X_WF.translation() = Eigen::Vector3d(middle.x(), middle.y(), 0.25);
  crate.shape.kind = geometry::CollisionShape::Kind::kBox;
  crate.shape.box_size_m = Eigen::Vector3d(0.3, 0.3, 0.5);
  world.furniture.push_back(crate);
  const BasePlan around = plan();
  ASSERT_EQ(around.status, geometry::ApproachStatus::kSolved) << around.detail;
  EXPECT_GT(around.trajectory.waypoints().size(), 2u);
  EXPECT_GE(around.clearance_m, StartBasePathOptions(*world.params.approach, 0).clearance_m);

  const HomeRun run = FromHome(world, microwave);
  EXPECT_TRUE(run.result.success) << run.result.reason << " (first contact '"
                                  << run.result.first_contact << "')";
  EXPECT_EQ(run.result.arm_contact_time_s, 0);
}

TEST(MobileHomeStartTest, AHandleOutOfReachIsNoIkBeforeAnySimulation) {
  WorldSpec world = Mobile();
  world.mechanisms[0].p_WH.z() = 2.5;  // the robot's belief: a handle 2.5 m up
  const HomeRun run = FromHome(world, 0);
  EXPECT_FALSE(run.result.success);
  EXPECT_EQ(run.result.reason, "no-ik");
  EXPECT_TRUE(run.result.approached);
  EXPECT_EQ(run.result.steps, 0);
}

TEST(MobileHomeStartTest, AWorldWithoutTheZoneIsUnusableInput) {
  WorldSpec world = Mobile();
  world.params.mobile.reset();
  EXPECT_THROW(PlanBase(world, LoadRobotChain(world.robot), LoadRobotPlatform(world.robot),
                        BuildCollisionWorld(world), world.mechanisms[0], RobotHome(world), 0),
               ConfigError);
}

}  // namespace
}  // namespace ajar::sim
