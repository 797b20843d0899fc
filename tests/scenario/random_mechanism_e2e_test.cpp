// End-to-end: the joint law, with the one shipped parameter set, opens random mechanisms it was
// never told about (issue 3: at least 90% of 50 fixed seeds). Failures are printed with their reason.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "ajar/config/world_file.h"
#include "ajar/scenario/random_mechanism.h"
#include "ajar/sim/episode.h"
#include "test_worlds.h"

namespace ajar::scenario {

using config::LoadWorldFile;
using config::WorldSpec;
using robot::ControllerKind;
using sim::EpisodeOptions;
using sim::EpisodeResult;
using sim::RunEpisode;
using config::LoadWorldFile;
using config::WorldSpec;
using robot::ControllerKind;

namespace {

TEST(RandomMechanismE2eTest, JointLawOpensAtLeast90PercentOf50Seeds) {
  const WorldSpec world = LoadWorldFile(sim::testing::DefaultWorldPath());
  const RandomMechanismRanges ranges = ShippedRandomMechanismRanges();
  constexpr int kSeeds = 50;
  int opened = 0;
  std::vector<std::string> failures;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const RandomMechanism drawn = DrawRandomMechanism(static_cast<std::uint64_t>(seed), ranges, world);
    EpisodeOptions options;
    options.controller = ControllerKind::kJoint;
    const EpisodeResult r = RunEpisode(RandomMechanismWorld(world, drawn), 0, options);
    // The reach check promised the start grasp.
    EXPECT_NE(r.reason, "no-ik") << "seed " << seed;
    if (r.success) {
      ++opened;
      continue;
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "seed %2d (%s, %s): %s, opening %.3f of %.3f %s in %.1f s, peak force %.1f N%s%s",
                  seed, ToString(drawn.kind), drawn.variant.c_str(), r.reason.c_str(), r.opening,
                  r.target, r.opening_unit.c_str(), r.time_s, r.peak_force_N,
                  r.first_contact.empty() ? "" : ", first contact ", r.first_contact.c_str());
    failures.push_back(line);
  }
  std::printf("random mechanisms: the joint law opened %d of %d\n", opened, kSeeds);
  for (const std::string& failure : failures) std::printf("  not opened: %s\n", failure.c_str());
  EXPECT_GE(opened, 45) << "fewer than 90% of the random mechanisms opened";
}

// The forearm clearance (joint.forearm_clearance, ajar's addition) on a bare flange: the test robot
// (tests/data/iiwa_spheres) holds a door's handle with its wrist 13 cm away, and without the
// clearance its forearm (link 5) meets the turning panel, which pinches the handle between hand
// and arm at hundreds of N while the joint torques show the limit. Three drawn doors where that
// happens (seeds outside every suite's range): with the shipped file the forearm turns off the
// panel, the door opens, nothing of the arm touches it and the handle force stays within 110 %
// of the limit.
TEST(RandomMechanismE2eTest, ABareFlangesForearmTurnsOffTheSwingingPanel) {
  const WorldSpec world =
      LoadWorldFile(sim::testing::SourcePath("tests/data/iiwa_spheres/config/world.yaml"));
  ASSERT_GT(world.params.joint.clearance_gain_per_s, 0) << "the shipped file turns it on";
  const RandomMechanismRanges ranges = ShippedRandomMechanismRanges();
  for (const std::uint64_t seed : {830016u, 830039u, 830063u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const RandomMechanism drawn = DrawRandomMechanism(seed, ranges, world);
    WorldSpec with = RandomMechanismWorld(world, drawn);
    const EpisodeResult r = RunEpisode(with, 0, EpisodeOptions{});
    EXPECT_TRUE(r.success) << r.reason;
    EXPECT_EQ(r.first_contact, "");
    EXPECT_LE(r.peak_force_N, 1.1 * world.params.force_limit.limit_N);

    WorldSpec without = with;
    without.params.joint.clearance_gain_per_s = 0;
    const EpisodeResult off = RunEpisode(without, 0, EpisodeOptions{});
    EXPECT_NE(off.first_contact.find("iiwa_link_5 ~ mechanism/"), std::string::npos)
        << off.first_contact;
    EXPECT_GT(off.peak_force_N, 2 * world.params.force_limit.limit_N);
  }
}

}  // namespace
}  // namespace ajar::scenario
