// End-to-end: episodes of worlds/kitchen.yaml that start from home. The LWR plans its approach on
// its own model, follows it in Bullet under joint impedance without touching anything, grasps the
// handle, and the set-point controller opens the mechanism; planning failures end as results.
#include <gtest/gtest.h>

#include <string>

#include "ajar/sim/approach.h"
#include "ajar/sim/episode.h"
#include "ajar/sim/start_grasp.h"
#include "ajar/sim/world_file.h"
#include "ajar/sim/world_model.h"
#include "test_worlds.h"

namespace ajar::sim {
namespace {

const WorldSpec& Kitchen() {
  static const WorldSpec world = LoadWorldFile(testing::KitchenWorldPath());
  return world;
}

EpisodeResult FromHome(const WorldSpec& world, int mechanism, std::uint64_t seed = 0) {
  EpisodeOptions options;
  options.start = EpisodeStart::kHome;
  options.seed = seed;
  return RunEpisode(world, mechanism, options);
}

class KitchenFromHomeTest : public ::testing::TestWithParam<int> {};

TEST_P(KitchenFromHomeTest, ApproachesGraspsAndOpens) {
  const MechanismSpec& mechanism = Kitchen().mechanisms.at(static_cast<std::size_t>(GetParam()));
  const EpisodeResult r = FromHome(Kitchen(), GetParam());
  EXPECT_TRUE(r.success) << mechanism.name << ": " << r.reason << " (first contact '"
                         << r.first_contact << "')";
  EXPECT_EQ(r.reason, "target-reached");
  EXPECT_TRUE(r.approached);
  EXPECT_GT(r.plan_time_ms, 0);
  EXPECT_GT(r.path_clearance_m, Kitchen().params.approach->world_clearance_m);
  // The approach takes simulated time of its own; the opening is timed from the hand-over.
  EXPECT_GT(r.approach_time_s, 1.0);
  EXPECT_NEAR(r.sim_time_s, r.approach_time_s + r.time_s, 1e-9);
  EXPECT_LT(r.time_s, mechanism.time_limit_s);
  EXPECT_GE(r.opening, r.target);
  EXPECT_LT(r.max_grasp_error_m, 0.01);
}

INSTANTIATE_TEST_SUITE_P(EveryMechanism, KitchenFromHomeTest, ::testing::Range(0, 10),
                         [](const ::testing::TestParamInfo<int>& param) {
                           return Kitchen().mechanisms.at(static_cast<std::size_t>(param.param)).name;
                         });

TEST(FromHomeTest, TheSameSeedGivesTheSameEpisode) {
  const EpisodeResult a = FromHome(Kitchen(), 0, 3);
  const EpisodeResult b = FromHome(Kitchen(), 0, 3);
  ASSERT_TRUE(a.success) << a.reason;
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.opening, b.opening);
  EXPECT_EQ(a.approach_time_s, b.approach_time_s);
  EXPECT_EQ(a.path_clearance_m, b.path_clearance_m);
  EXPECT_EQ(a.peak_force_N, b.peak_force_N);
}

// A box (furniture: in Bullet and in the robot's model alike) where the arm's wrist passes halfway
// along the straight transit to the left cupboard door: OMPL plans around it, and Bullet, the
// truth, sees the executed path touch nothing.
TEST(FromHomeTest, APlannedPathAroundAnObstacleTouchesNothingInBullet) {
  WorldSpec world = Kitchen();
  const int door = *world.FindMechanism("cupboard_left");
  const geometry::KinematicChain chain = LoadRobotChain(world);
  const auto plan = [&]() {
    const geometry::CollisionWorld model = BuildCollisionWorld(world);
    return geometry::PlanApproach(
        chain, world.robot.X_WB, model,
        StartApproachRequest(world, chain, model, world.mechanisms[static_cast<std::size_t>(door)],
                             RobotHome(world)),
        StartApproachOptions(WorldApproachParams(world), 0));
  };
  const geometry::ApproachPlan free = plan();
  ASSERT_EQ(free.status, geometry::ApproachStatus::kSolved) << free.detail;
  ASSERT_TRUE(free.straight_transit);
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, world.robot.X_WB,
                              0.5 * (RobotHome(world) + free.pregrasp->q_pregrasp), &data);
  FurnitureSpec box;
  box.name = "obstacle";
  box.X_WF.translation() = data.X_WL[6].translation();
  box.shape.kind = geometry::CollisionShape::Kind::kBox;
  box.shape.box_size_m = Eigen::Vector3d(0.12, 0.12, 0.12);
  world.furniture.push_back(box);
  const geometry::ApproachPlan around = plan();
  ASSERT_EQ(around.status, geometry::ApproachStatus::kSolved) << around.detail;
  EXPECT_FALSE(around.straight_transit);  // the straight segment is blocked: OMPL planned

  const EpisodeResult r = FromHome(world, door);
  EXPECT_TRUE(r.success) << r.reason << " (first contact '" << r.first_contact << "')";
  EXPECT_EQ(r.arm_contact_time_s, 0);
  EXPECT_GT(r.path_clearance_m, 0.02);
}

TEST(FromHomeTest, AHandleOutOfReachIsNoIkBeforeAnySimulation) {
  WorldSpec world = Kitchen();
  world.mechanisms[0].p_WH += Eigen::Vector3d(2.0, 0, 0);  // the robot's belief: 2.75 m ahead
  const EpisodeResult r = FromHome(world, 0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "no-ik");
  EXPECT_TRUE(r.approached);
  EXPECT_EQ(r.steps, 0);
}

}  // namespace
}  // namespace ajar::sim
