// End-to-end: a robot as users bring it (tests/data/iiwa_spheres: an iiwa 14-class description
// written the way public ones are, with overlapping collision spheres, a bare 1.2 kg flange of
// 1e-3 kg m^2 about its axis, package:// meshes, vendor tags) on the default world's mechanisms.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ajar/config/world_file.h"
#include "ajar/robot/robot_model.h"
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

// The shipped parallel-jaw hand on the test robot's bare flange (world_hand.yaml, robot.tool): the
// wrist, 0.095 m further from the handle, stays clear of the panel.
TEST(UserRobotHandTest, WearingTheShippedHandItOpensTheDefaultWorldsMechanismsWithoutArmContact) {
  const WorldSpec world = config::LoadWorldFile(
      testing::SourcePath("tests/data/iiwa_spheres/config/world_hand.yaml"));
  ASSERT_TRUE(world.robot.tool);
  for (int m = 0; m < static_cast<int>(world.mechanisms.size()); ++m) {
    const EpisodeResult r = RunEpisode(world, m, EpisodeOptions{});
    const std::string& name = world.mechanisms[static_cast<std::size_t>(m)].name;
    EXPECT_TRUE(r.success) << name << ": " << r.reason;
    EXPECT_EQ(r.first_contact, "") << name;
    EXPECT_LE(r.start_peak_force_N, world.params.force_limit.limit_N) << name;
  }
}

// Every shipped arm wears the shipped hand on its flange, in place of its own hand: the LWR in the
// kitchen, the Panda-class arm on the 45 deg adapter its own hand sits on (an axial hand cannot
// reach the kitchen's low handles within J6's range), the UR5-class arm on its wrist sensor,
// which then carries the hand.
TEST(UserRobotHandTest, EveryShippedArmWearsTheShippedHand) {
  struct Case {
    const char* world;
    const char* model;
    const char* tool;
    std::vector<const char*> mechanisms;
  };
  const std::vector<Case> cases = {
      {"worlds/kitchen.yaml", "lwr4", "parallel_jaw", {"cupboard_left", "sash", "crank"}},
      {"worlds/kitchen_panda.yaml", "panda",
       "{model: parallel_jaw, mount_link: panda_link8, mount_pose: {xyz_m: [-0.0229809703886, 0, "
       "0.02], rpy_deg: [0, 45, 0]}}",
       {"cupboard_left", "sash", "crank"}},
      {"worlds/mobile.yaml", "ur5_mobile", "parallel_jaw", {"cupboard_door", "drawer"}},
  };
  for (const Case& c : cases) {
    const std::string model = std::string("  model: ") + c.model + "\n";
    const std::string path = testing::WriteWorldWith(
        testing::SourcePath(c.world), model, std::string("  tool: ") + c.tool + "\n",
        std::string("ajar_hand_") + c.model + ".yaml");
    const WorldSpec world = config::LoadWorldFile(path);
    ASSERT_TRUE(world.robot.tool) << c.model;
    const geometry::KinematicChain chain = robot::LoadRobotChain(world.robot);
    EXPECT_TRUE(chain.FindFrame("parallel_jaw_tcp")) << c.model;
    if (!world.robot.ft_sensor_link.empty()) {
      // The wrist sensor carries the hand alone: 0.80 kg.
      EXPECT_NEAR(robot::LoadWristSensor(world.robot, chain).inertial_S.mass_kg, 0.80, 1e-12);
    }
    for (const char* name : c.mechanisms) {
      const EpisodeResult r = RunEpisode(world, *world.FindMechanism(name), EpisodeOptions{});
      EXPECT_TRUE(r.success) << c.model << " " << name << ": " << r.reason;
      EXPECT_EQ(r.first_contact, "") << c.model << " " << name;
      EXPECT_LE(r.peak_force_N, 1.1 * world.params.force_limit.limit_N) << c.model << " " << name;
    }
  }
}

}  // namespace
}  // namespace ajar::sim
