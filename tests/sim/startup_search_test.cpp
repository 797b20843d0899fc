// End-to-end: the start-up direction search (direction_search.h) on guesses 90 degrees off.
#include <gtest/gtest.h>

#include <cmath>

#include "ajar/config/world_file.h"
#include "ajar/sim/episode.h"
#include "test_worlds.h"

namespace ajar::sim {

using config::LoadWorldFile;
using config::MechanismSpec;
using config::WorldSpec;

namespace {

struct SearchRun {
  EpisodeResult result;
  bool searched = false;
};

// The default world's mechanism `name` with the first guess replaced and a longer time limit
// (a search costs seconds).
SearchRun RunWithGuess(const std::string& name, const Eigen::Vector3d& guess_W, double time_limit_s,
                 bool search_enabled = true) {
  WorldSpec world = LoadWorldFile(testing::DefaultWorldPath());
  const int index = *world.FindMechanism(name);
  world.mechanisms[index].initial_direction_W = guess_W.normalized();
  world.mechanisms[index].time_limit_s = time_limit_s;
  world.params.startup_search.enabled = search_enabled;
  SearchRun run;
  EpisodeOptions options;
  options.observer = [&run](const StepSample& s) { run.searched |= s.telemetry->searching; };
  run.result = RunEpisode(world, index, options);
  return run;
}

double ForceLimit() { return LoadWorldFile(testing::DefaultWorldPath()).params.force_limit.limit_N; }

// The sash moves along +z; a horizontal guess towards the robot is 90 degrees off. Without the
// search the force reaches its limit pointing sideways, nothing moves, and the dead-band keeps the
// wrong guess for ever: the robot gives up (`blocked`).
TEST(StartupSearchTest, WithoutTheSearchASashGuessed90DegreesOffNeverMoves) {
  const SearchRun run = RunWithGuess("sash", Eigen::Vector3d(0, 1, 0), 10.0, /*search_enabled=*/false);
  EXPECT_FALSE(run.result.success);
  EXPECT_EQ(run.result.reason, "blocked");
  EXPECT_LT(run.result.opening, 0.005);
  EXPECT_FALSE(run.searched);
}

TEST(StartupSearchTest, SashOpensFromAGuess90DegreesOff) {
  for (const Eigen::Vector3d& guess : {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(-1, 0, 0)}) {
    const SearchRun run = RunWithGuess("sash", guess, 30.0);
    EXPECT_TRUE(run.searched) << guess.transpose();
    EXPECT_TRUE(run.result.success) << guess.transpose() << ": " << run.result.reason;
    EXPECT_LE(run.result.peak_force_N, 1.10 * ForceLimit()) << guess.transpose();
    EXPECT_LT(run.result.max_estimate_error_deg, 2.0) << guess.transpose();
  }
}

// The door's handle moves along -x at the start; straight up is 90 degrees off, and the hinge
// carries all of it.
TEST(StartupSearchTest, DoorOpensFromAGuess90DegreesOff) {
  const SearchRun run = RunWithGuess("cupboard_door", Eigen::Vector3d(0, 0, 1), 30.0);
  EXPECT_TRUE(run.searched);
  EXPECT_TRUE(run.result.success) << run.result.reason;
  EXPECT_LE(run.result.peak_force_N, 1.10 * ForceLimit());
  EXPECT_LT(run.result.max_estimate_error_deg, 5.0);
}

// With the shipped guesses the search never engages: the paper's method runs unchanged.
TEST(StartupSearchTest, GoodGuessesNeverSearch) {
  const WorldSpec world = LoadWorldFile(testing::DefaultWorldPath());
  for (const MechanismSpec& m : world.mechanisms) {
    const SearchRun run = RunWithGuess(m.name, m.initial_direction_W, m.time_limit_s);
    EXPECT_FALSE(run.searched) << m.name;
    EXPECT_TRUE(run.result.success) << m.name;
  }
}

}  // namespace
}  // namespace ajar::sim
