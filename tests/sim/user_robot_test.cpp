// End-to-end: a robot as users bring it (tests/data/iiwa_spheres: an iiwa 14-class description
// written the way public ones are, with overlapping collision spheres, a bare 1.2 kg flange of
// 1e-3 kg m^2 about its axis, package:// meshes, vendor tags) on the default world's mechanisms.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "ajar/config/world_file.h"
#include "ajar/sim/episode.h"
#include "test_worlds.h"

namespace ajar::sim {
namespace {

using config::WorldSpec;

std::string UserRobotWorldPath() {
  return testing::SourcePath("tests/data/iiwa_spheres/config/world.yaml");
}

class UserRobotTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new WorldSpec(config::LoadWorldFile(UserRobotWorldPath()));
  }
  static void TearDownTestSuite() { delete world_; }
  static WorldSpec* world_;
};
WorldSpec* UserRobotTest::world_ = nullptr;

// The explicit joint spring-damper of the bare flange's joint passes its stability limit at 1 kHz
// from about 1000 N m/rad: at the shipped 500 N m/rad and at 4x it no episode may diverge or push
// the handle at its start, and at 4x the bound is reported.
TEST_F(UserRobotTest, TheBareFlangeNeitherDivergesNorKicksAtTheShippedStiffnessOrAt4x) {
  for (const double scale : {1.0, 4.0}) {
    WorldSpec world = *world_;
    world.params.impedance.stiffness_Nm_per_rad *= scale;
    for (int m = 0; m < static_cast<int>(world.mechanisms.size()); ++m) {
      config::MechanismSpec& mechanism = world.mechanisms[static_cast<std::size_t>(m)];
      SCOPED_TRACE(mechanism.name + " at " + std::to_string(scale) + "x");
      mechanism.time_limit_s = 2.0;  // long enough to diverge, short enough for the suite
      const EpisodeResult r = RunEpisode(world, m, EpisodeOptions{});
      EXPECT_EQ(r.reason.rfind("diverged", 0), std::string::npos) << r.reason;
      EXPECT_LE(r.start_peak_force_N, world.params.force_limit.limit_N);
      EXPECT_LT(r.max_grasp_error_m, 0.01);
      if (scale == 1.0) {
        EXPECT_EQ(r.stiffness_bound, "");
      } else {
        EXPECT_NE(r.stiffness_bound.find("iiwa_joint_7 2000 -> "), std::string::npos)
            << r.stiffness_bound;
      }
    }
  }
}

TEST_F(UserRobotTest, AtTheShippedStiffnessItOpensTheDefaultWorldsMechanisms) {
  for (int m = 0; m < static_cast<int>(world_->mechanisms.size()); ++m) {
    const EpisodeResult r = RunEpisode(*world_, m, EpisodeOptions{});
    EXPECT_TRUE(r.success) << world_->mechanisms[static_cast<std::size_t>(m)].name << ": "
                           << r.reason;
  }
}

// The test robot's world with the home `home`, its SRDF line taken out unless `srdf` (a home
// straightened at the wrist, J6 0 deg: link 5's cover and the flange overlap, a pair only the
// SRDF filters).
std::string WorldWithHome(const std::string& home, bool srdf) {
  std::ifstream in(UserRobotWorldPath());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto replace = [&text](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("'" + from + "' is not in the world");
    text.replace(at, from.size(), to);
  };
  const std::string folder = testing::SourcePath("tests/data/iiwa_spheres/config/");
  replace("urdf: ../", "urdf: " + folder + "../");
  replace("params: ../", "params: " + folder + "../");
  if (srdf) {
    replace("srdf: ", "srdf: " + folder);
  } else {
    const auto line = text.find("  srdf:");
    text.erase(line, text.find('\n', line) - line + 1);
  }
  replace("home_deg: [0, -30, 0, -90, 0, 30, 0]", "home_deg: " + home);
  const std::string path = (std::filesystem::temp_directory_path() /
                            (srdf ? "ajar_iiwa_home.yaml" : "ajar_iiwa_without_srdf.yaml"))
                               .string();
  std::ofstream(path) << text;
  return path;
}

TEST(UserRobotWorldTest, AHomeWhereTwoCheckedLinksOverlapIsAnErrorNamingThemAndTheDepth) {
  // Without the SRDF the wrist pair is checked; at J6 30 deg (the shipped home) it is apart.
  EXPECT_NO_THROW(config::LoadWorldFile(WorldWithHome("[0, -30, 0, -90, 0, 30, 0]", false)));
  const std::string path = WorldWithHome("[0, -30, 0, -90, 0, 0, 0]", false);
  try {
    config::LoadWorldFile(path);
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_GT(e.line(), 0);
    EXPECT_EQ(e.field(), "robot.home_deg");
    const std::string what = e.what();
    EXPECT_NE(what.find("links 'iiwa_link_5' and 'iiwa_link_7' overlap by"), std::string::npos)
        << what;
  }
  // With the SRDF the same home loads: the pair is the user's to filter.
  const config::WorldSpec world = config::LoadWorldFile(UserRobotWorldPath());
  ASSERT_TRUE(world.robot.self_collision);
  const auto& filtered = world.robot.self_collision->filtered();
  EXPECT_EQ(std::count_if(filtered.begin(), filtered.end(),
                          [](const geometry::FilteredPair& pair) {
                            return pair.reason == geometry::SelfPairReason::kSrdf;
                          }),
            1);
}

// In the episode the arm's links collide with each other, the pairs the robot's filter checks.
// The pair its SRDF filters overlaps at the straightened home, and gets no contact: from there the
// approach, which ends at the first contact, reaches each handle, and no episode diverges.
TEST(UserRobotWorldTest, FromAHomeWhereTheFilteredWristPairOverlapsNoEpisodeDiverges) {
  WorldSpec world = config::LoadWorldFile(WorldWithHome("[0, -30, 0, -90, 0, 0, 0]", true));
  ASSERT_TRUE(world.robot.self_collision);
  EpisodeOptions options;
  options.start = EpisodeStart::kHome;
  for (int m = 0; m < static_cast<int>(world.mechanisms.size()); ++m) {
    config::MechanismSpec& mechanism = world.mechanisms[static_cast<std::size_t>(m)];
    SCOPED_TRACE(mechanism.name);
    mechanism.time_limit_s = 2.0;  // the approach and a start of the opening
    const EpisodeResult r = RunEpisode(world, m, options);
    // Handed over: the approach ran to the handle without a contact.
    EXPECT_GT(r.time_s, 0) << r.reason << " (first contact '" << r.first_contact << "')";
    EXPECT_EQ(r.reason.rfind("diverged", 0), std::string::npos) << r.reason;
    EXPECT_EQ(r.first_contact.find("arm/iiwa_link_5 ~ arm/iiwa_link_7"), std::string::npos);
    EXPECT_LT(r.max_grasp_error_m, 0.01);
  }
}

}  // namespace
}  // namespace ajar::sim
