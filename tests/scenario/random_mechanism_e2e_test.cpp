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

}  // namespace
}  // namespace ajar::scenario
