// Issue 7's promises in whole episodes: realistic sensor and actuator faults, a grasp that lets go.
#include <gtest/gtest.h>

#include "ajar/sim/episode.h"
#include "ajar/sim/world_file.h"
#include "test_worlds.h"

namespace ajar::sim {
namespace {

// The kitchen with the faults of worlds/faults/realistic.yaml (encoder noise and resolution,
// velocity noise, two cycles of delay): every mechanism, two noise seeds; at least 95 % open.
TEST(RobustnessTest, KitchenOpensWithRealisticSensorFaults) {
  WorldSpec world = LoadWorldFile(testing::KitchenWorldPath());
  world.params.faults = LoadFaultsFile(testing::SourcePath("worlds/faults/realistic.yaml"));
  ASSERT_EQ(world.params.faults.control_delay_cycles, 2);
  int opened = 0, runs = 0;
  for (int m = 0; m < static_cast<int>(world.mechanisms.size()); ++m) {
    for (std::uint64_t seed : {1u, 2u}) {
      EpisodeOptions options;
      options.seed = seed;
      const EpisodeResult r = RunEpisode(world, m, options);
      ++runs;
      if (r.success) ++opened;
      else ADD_FAILURE() << world.mechanisms[m].name << " seed " << seed << ": " << r.reason;
      EXPECT_LT(r.peak_force_N, 66.0) << world.mechanisms[m].name;
    }
  }
  EXPECT_GE(opened, 0.95 * runs);
}

// The same seed gives the same noisy episode; another seed another one.
TEST(RobustnessTest, NoisyEpisodesAreReproducibleBySeed) {
  WorldSpec world = LoadWorldFile(testing::DefaultWorldPath());
  world.params.faults = LoadFaultsFile(testing::SourcePath("worlds/faults/realistic.yaml"));
  EpisodeOptions options;
  options.seed = 5;
  const EpisodeResult a = RunEpisode(world, 1, options);
  const EpisodeResult b = RunEpisode(world, 1, options);
  options.seed = 6;
  const EpisodeResult c = RunEpisode(world, 1, options);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.peak_force_N, b.peak_force_N);
  EXPECT_EQ(a.max_estimate_error_deg, b.max_estimate_error_deg);
  EXPECT_NE(a.max_estimate_error_deg, c.max_estimate_error_deg);
}

// A caging grasp holds only so much: on the sash (it needs 51 N) a grasp that lets go above 30 N
// ends the episode as `grasp-lost`, with nothing flung about and the force never far above 30 N.
TEST(RobustnessTest, AWeakGraspLetsGoAndTheEpisodeSaysSo) {
  WorldSpec world = LoadWorldFile(testing::DefaultWorldPath());
  world.robot.grasp_max_force_N = 30.0;
  const EpisodeResult r = RunEpisode(world, *world.FindMechanism("sash"), EpisodeOptions{});
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "grasp-lost");
  EXPECT_LT(r.peak_force_N, 30.0 * 1.1);
  EXPECT_LT(r.time_s, 1.0);
}

}  // namespace
}  // namespace ajar::sim
