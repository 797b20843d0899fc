// Issue 7's promises in whole episodes: realistic sensor and actuator faults, a grasp that lets go.
#include <gtest/gtest.h>

#include "ajar/config/world_file.h"
#include "ajar/sim/episode.h"
#include "test_worlds.h"

namespace ajar::sim {

using config::LoadFaultsFile;
using config::LoadWorldFile;
using config::MechanismSpec;
using config::WorldSpec;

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

// Mechanisms that will not cooperate: a locked door (1000 N m of friction), a spring stronger than
// the force limit, a mechanism already at its end stop. In every step the
// handle force stays within 10 % of the limit; the robot notices nothing moves and gives up
// (`blocked`) within 5 s simulated. For both robots.
TEST(RobustnessTest, UncooperativeMechanismsEndBlockedWithinFiveSecondsAndTheForceBounded) {
  struct Case { const char* world; const char* mechanism; };
  for (const Case c : {Case{"worlds/default.yaml", "cupboard_door"}, Case{"worlds/default.yaml", "drawer"},
                       Case{"worlds/mobile.yaml", "cupboard_door"}, Case{"worlds/mobile.yaml", "drawer"}}) {
    for (const char* how : {"locked", "spring", "stop"}) {
      SCOPED_TRACE(std::string(c.world) + " " + c.mechanism + " " + how);
      WorldSpec world = LoadWorldFile(testing::SourcePath(c.world));
      const int index = *world.FindMechanism(c.mechanism);
      MechanismSpec& m = world.mechanisms[index];
      if (std::string(how) == "locked") m.friction = 1000;
      if (std::string(how) == "spring") m.spring_preload = m.rotates() ? 60 : 150;  // > 60 N at the handle
      if (std::string(how) == "stop") {  // already at its open stop: it moves 0.5 mm (or mrad)
        m.upper = 0.0005;
        m.target = 0.01;  // beyond what the robot's force presses the compliant stop in
      }
      const double limit_N = world.robot.mobile_base ? world.params.mobile->force_limit.limit_N
                                                     : world.params.force_limit.limit_N;
      double peak_N = 0;
      EpisodeOptions options;
      options.observer = [&peak_N](const StepSample& s) { peak_N = std::max(peak_N, s.f_WH.norm()); };
      const EpisodeResult r = RunEpisode(world, index, options);
      EXPECT_EQ(r.reason, "blocked");
      EXPECT_LE(r.time_s, 5.0);
      // Arriving at the stop is an impact through the rigid grasp: the compliant stop
      // (sim/physics/src/bullet_world.cpp) spreads it over milliseconds, as a real one does.
      EXPECT_LE(peak_N, 1.10 * limit_N);
      EXPECT_LT(std::abs(r.opening), 0.01);
    }
  }
}

}  // namespace
}  // namespace ajar::sim
