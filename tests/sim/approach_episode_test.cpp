// End-to-end: episodes of worlds/kitchen.yaml that start from home. The LWR plans its approach on
// its own model, follows it in Bullet under joint impedance without touching anything, grasps the
// handle, and the set-point controller opens the mechanism; planning failures end as results.
#include <gtest/gtest.h>

#include <string>

#include "ajar/sim/episode.h"
#include "ajar/sim/world_file.h"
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
  EXPECT_GT(r.path_clearance_m, 0.02);  // StartApproachOptions' world clearance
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

TEST(FromHomeTest, AHandleOutOfReachIsNoIkBeforeAnySimulation) {
  WorldSpec world = Kitchen();
  world.mechanisms[0].p_WH += Eigen::Vector3d(2.0, 0, 0);  // the robot's belief: 2.75 m ahead
  const EpisodeResult r = FromHome(world, 0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "no-ik");
  EXPECT_TRUE(r.approached);
  EXPECT_EQ(r.steps, 0);
}

TEST(FromHomeTest, TheMobileManipulatorCannotStartFromHomeYet) {
  const WorldSpec mobile = LoadWorldFile(testing::MobileWorldPath());
  EXPECT_THROW(FromHome(mobile, 0), ConfigError);
}

}  // namespace
}  // namespace ajar::sim
