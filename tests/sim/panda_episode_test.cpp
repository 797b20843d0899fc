// End-to-end: the Panda-class arm (worlds/robots/panda.urdf, its links convex hulls of generated
// meshes in Bullet and FCL alike) in the kitchen of worlds/kitchen_panda.yaml with the shipped
// parameter file: the heavy sash and the friction-heavy drawer from the grasped start, a door from
// home. `ajar bench bench/suites/panda.yaml` runs all ten mechanisms both ways and 300 random ones.
#include <gtest/gtest.h>

#include "ajar/config/world_file.h"
#include "ajar/sim/episode.h"
#include "test_worlds.h"

namespace ajar::sim {
namespace {

const config::WorldSpec& PandaKitchen() {
  static const config::WorldSpec world =
      config::LoadWorldFile(testing::SourcePath("worlds/kitchen_panda.yaml"));
  return world;
}

EpisodeResult RunPanda(const std::string& mechanism, EpisodeStart start) {
  EpisodeOptions options;
  options.start = start;
  return RunEpisode(PandaKitchen(), *PandaKitchen().FindMechanism(mechanism), options);
}

void ExpectOpenedWithoutContact(const EpisodeResult& r) {
  EXPECT_TRUE(r.success) << r.mechanism << ": " << r.reason;
  EXPECT_EQ(r.reason, "target-reached");
  EXPECT_GE(r.opening, r.target);
  EXPECT_LE(r.peak_force_N, 1.10 * PandaKitchen().params.force_limit.limit_N);
  EXPECT_EQ(r.arm_contact_time_s, 0.0) << "first contact: " << r.first_contact;
}

TEST(PandaKitchenTest, TheRobotIsThePandaWithMeshHulls) {
  EXPECT_EQ(PandaKitchen().robot.model, "panda");
  EXPECT_EQ(PandaKitchen().mechanisms.size(), 10u);
}

TEST(PandaKitchenTest, LiftsTheSashFromTheGraspedStart) {
  ExpectOpenedWithoutContact(RunPanda("sash", EpisodeStart::kGrasped));
}

TEST(PandaKitchenTest, PullsTheStiffDrawerFromTheGraspedStart) {
  ExpectOpenedWithoutContact(RunPanda("drawer_stiff", EpisodeStart::kGrasped));
}

TEST(PandaKitchenTest, OpensTheLeftCupboardFromHome) {
  const EpisodeResult r = RunPanda("cupboard_left", EpisodeStart::kHome);
  EXPECT_TRUE(r.approached);
  ExpectOpenedWithoutContact(r);
}

}  // namespace
}  // namespace ajar::sim
