// End-to-end: the Panda-class arm (worlds/robots/panda.urdf, its links convex hulls of generated
// meshes in Bullet and FCL alike) in the kitchen of worlds/kitchen_panda.yaml with the shipped
// parameter file: the heavy sash and the friction-heavy drawer from the grasped start, a door from
// home. `ajar bench bench/suites/panda.yaml` runs all ten mechanisms both ways and 300 random ones.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "ajar/config/world_file.h"
#include "ajar/geometry/mesh.h"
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


// An OBJ of the box of full sizes `size` centred on `centre` (its 8 corners, 12 triangles).
void WriteBoxObj(const std::filesystem::path& path, const Eigen::Vector3d& centre,
                 const Eigen::Vector3d& size) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner =
        centre + 0.5 * size.cwiseProduct(Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
    out << "v " << corner.x() << " " << corner.y() << " " << corner.z() << "\n";
  }
  for (const char* face : {"1 3 4 2", "5 6 8 7", "1 2 6 5", "3 7 8 4", "1 5 7 3", "2 4 8 6"})
    out << "f " << face << "\n";
}

// Furniture from URDF with OBJ meshes, PartNet-Mobility style: the kitchen's right cupboard
// (worlds/furniture/cabinet_door.urdf) with its carcass and door boxes as OBJ files, the carcass
// found through AJAR_PACKAGE_PATH (package://), the door by a relative path. Bullet and the
// robot's FCL model both get the hulls; the Panda opens it as it opens the primitive one.
TEST(PandaKitchenTest, OpensACupboardWhoseUrdfHasObjMeshes) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "ajar_panda_mesh_cabinet";
  fs::remove_all(dir);
  WriteBoxObj(dir / "packages/test_cabinet/meshes/carcass.obj", {-0.215, 0, 0}, {0.40, 0.50, 0.60});
  WriteBoxObj(dir / "cabinet/door.obj", {-0.01, -0.25, 0}, {0.02, 0.50, 0.60});
  std::ifstream in(testing::SourcePath("worlds/furniture/cabinet_door.urdf"));
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto replace = [&urdf](const std::string& from, const std::string& to) {
    const std::size_t at = urdf.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    urdf.replace(at, from.size(), to);
  };
  replace(R"(<origin xyz="-0.215 0 0" rpy="0 0 0"/>
      <geometry><box size="0.40 0.50 0.60"/></geometry>)",
          R"(<geometry><mesh filename="package://test_cabinet/meshes/carcass.obj"/></geometry>)");
  replace(R"(<origin xyz="-0.01 -0.25 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.50 0.60"/></geometry>)",
          R"(<geometry><mesh filename="door.obj"/></geometry>)");
  std::ofstream(dir / "cabinet/cabinet.urdf") << urdf;
  std::string world_text;
  {
    const std::string written = testing::WriteWorldWith(testing::SourcePath("worlds/kitchen_panda.yaml"),
                                                        "furniture:\n", "", "ajar_panda_mesh_cabinet.yaml");
    std::ifstream w(written);
    world_text.assign(std::istreambuf_iterator<char>(w), std::istreambuf_iterator<char>());
  }
  const std::string shipped = testing::SourcePath("worlds") + "/furniture/cabinet_door.urdf";
  const std::size_t at = world_text.find(shipped);
  ASSERT_NE(at, std::string::npos);
  world_text.replace(at, shipped.size(), (dir / "cabinet/cabinet.urdf").string());
  const std::string world_path = (dir / "world.yaml").string();
  std::ofstream(world_path) << world_text;

  setenv(geometry::kPackagePathEnvVar, (dir / "packages").c_str(), 1);
  const config::WorldSpec world = config::LoadWorldFile(world_path);
  unsetenv(geometry::kPackagePathEnvVar);
  const int index = *world.FindMechanism("cupboard_right");
  const config::MechanismSpec& cupboard = world.mechanisms[static_cast<std::size_t>(index)];
  ASSERT_FALSE(cupboard.shapes.empty());
  EXPECT_EQ(cupboard.shapes[0].kind, geometry::CollisionShape::Kind::kConvex);
  EpisodeOptions options;
  options.start = EpisodeStart::kGrasped;
  const EpisodeResult r = RunEpisode(world, index, options);
  ExpectOpenedWithoutContact(r);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ajar::sim
