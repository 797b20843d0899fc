// The files a suite's episodes read (bench/suite_inputs.h) and the suite hash over them.
#include "suite_inputs.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "suite.h"
#include "suite_files.h"
#include "test_text.h"

namespace ajar::bench {
namespace {

using testing::TestDir;
using testing::WriteFile;

std::vector<std::string> Paths(const std::vector<InputFile>& files) {
  std::vector<std::string> paths;
  for (const InputFile& f : files) paths.push_back(f.path);
  return paths;
}

// A world naming a scene and a mechanism's URDF and side file; the URDF names a mesh by a relative
// path, another by package:// and a file that does not exist. Every existing one is an input,
// once, in the order met; a name that is no file (a mechanism's name, "lwr4") is none.
TEST(SuiteInputsTest, EveryNamedFileIsFollowedOnce) {
  const std::filesystem::path dir = TestDir();
  std::filesystem::create_directories(dir / "furniture" / "meshes");
  const std::string world = WriteFile(dir / "world.yaml",
                                      "params: params.yaml\nscene: scene.yaml\nrobot: {model: lwr4}\n"
                                      "mechanisms:\n  - {name: door, urdf: furniture/door.urdf, "
                                      "side: furniture/door.yaml}\n  - {name: again, urdf: furniture/door.urdf}\n");
  WriteFile(dir / "params.yaml", "joint: {kappa_d_N_per_s: 200}\n");
  WriteFile(dir / "scene.yaml", "furniture: []\n");
  WriteFile(dir / "furniture" / "door.yaml", "damping_Nms_per_rad: 0.2\n");
  WriteFile(dir / "furniture" / "door.urdf",
            "<robot name='door'><link name='a'><visual><geometry><mesh filename=\"meshes/a.stl\"/>"
            "</geometry></visual><collision><geometry><mesh filename='package://furniture/meshes/b.obj'/>"
            "</geometry></collision><collision><geometry><mesh filename=\"meshes/missing.stl\"/>"
            "</geometry></collision></link></robot>\n");
  WriteFile(dir / "furniture" / "meshes" / "a.stl", "solid a\nendsolid a\n");
  WriteFile(dir / "furniture" / "meshes" / "b.obj", "v 0 0 0\n");
  // package://furniture/... is found from the folder above the URDF's.
  const std::vector<InputFile> files = CollectInputFiles({world});
  const std::string d = std::filesystem::absolute(dir).lexically_normal().string();
  EXPECT_EQ(Paths(files),
            (std::vector<std::string>{d + "/world.yaml", d + "/params.yaml", d + "/scene.yaml",
                                      d + "/furniture/door.urdf", d + "/furniture/meshes/a.stl",
                                      d + "/furniture/meshes/b.obj", d + "/furniture/door.yaml"}));
  for (const InputFile& f : files) EXPECT_EQ(f.hash.size(), 16u);
  // Changing the mesh's bytes changes its hash alone.
  WriteFile(dir / "furniture" / "meshes" / "a.stl", "solid a\nfacet\nendsolid a\n");
  const std::vector<InputFile> again = CollectInputFiles({world});
  EXPECT_EQ(InputChanges(files, again),
            std::vector<std::string>{"changed: " + d + "/furniture/meshes/a.stl"});
  EXPECT_THROW(CollectInputFiles({(dir / "absent.yaml").string()}), ConfigError);
}

TEST(SuiteInputsTest, ChangesNameChangedGoneAndNewFiles) {
  const std::vector<InputFile> before = {{"/a", "1"}, {"/b", "2"}, {"/c", "3"}};
  const std::vector<InputFile> now = {{"/a", "1"}, {"/c", "4"}, {"/d", "5"}};
  EXPECT_EQ(InputChanges(before, now),
            (std::vector<std::string>{"gone: /b", "changed: /c", "new: /d"}));
  EXPECT_TRUE(InputChanges(now, now).empty());
}

// The shipped kitchen's cabinet door comes from a URDF and a side file: both are inputs of a
// suite over it, as are the robot's URDF (named by its model, not a path) and the parameters.
TEST(SuiteInputsTest, ASuitesInputsHoldTheUrdfsSideFilesAndRobot) {
  const std::filesystem::path dir = TestDir();
  const Suite suite = LoadSuite(WriteFile(
      dir / "kitchen.yaml", "name: k\ngroups:\n  - name: g\n    world: " +
                                testing::SourcePath("worlds/kitchen.yaml") +
                                "\n    mechanisms: all\n    seeds: 1\n"));
  const std::vector<std::string> paths = Paths(suite.inputs);
  for (const char* file : {"worlds/kitchen.yaml", "worlds/params/default.yaml",
                           "worlds/robots/lwr4.urdf", "worlds/furniture/cabinet_door.urdf",
                           "worlds/furniture/cabinet_door.yaml"}) {
    const std::string path =
        std::filesystem::absolute(testing::SourcePath(file)).lexically_normal().string();
    EXPECT_NE(std::find(paths.begin(), paths.end(), path), paths.end()) << file;
  }
}

}  // namespace
}  // namespace ajar::bench
