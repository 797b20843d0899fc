// A seeded mutation fuzzer for the world and parameter readers (issue 7, "Bad input"): every
// mutation of the shipped files either loads or is rejected with a ConfigError (or a ModelError
// for a robot or mechanism URDF) whose message names the file; nothing else escapes, nothing
// crashes or hangs. The budget is fixed (kMutations per file) so the test's time is too.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "ajar/config/world_file.h"
#include "ajar/geometry/kinematic_chain.h"
#include "test_worlds.h"
#include "text_mutation.h"

namespace ajar::config {

namespace {

constexpr int kMutations = 300;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Mutates `relative` (a shipped file) kMutations times; each mutant is written beside a copy of
// the worlds folder's files it refers to, loaded with `load`, and must load or fail cleanly.
void Fuzz(const std::string& relative, std::uint64_t seed,
          const std::function<void(const std::string&)>& load) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ajar_fuzz_" + std::to_string(seed));
  std::filesystem::remove_all(dir);
  std::filesystem::copy(sim::testing::SourcePath("worlds"), dir, std::filesystem::copy_options::recursive);
  const std::filesystem::path target = dir / std::filesystem::path(relative).lexically_relative("worlds");
  const std::string original = Read(sim::testing::SourcePath(relative));
  std::mt19937_64 rng(seed);
  int rejected = 0;
  for (int k = 0; k < kMutations; ++k) {
    std::string text = original;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) text = test_support::Mutate(text, &rng);
    std::ofstream(target) << text;
    const auto start = std::chrono::steady_clock::now();
    try {
      load(target.string());
    } catch (const geometry::ModelError& e) {  // a ConfigError too: caught first
      ++rejected;
      EXPECT_NE(std::string(e.what()).find(".urdf"), std::string::npos) << e.what();
    } catch (const ConfigError& e) {
      ++rejected;
      EXPECT_NE(std::string(e.what()).find(".yaml"), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << relative << " mutant " << k << " escaped as " << typeid(e).name() << ": "
                    << e.what() << "\n--- mutant ---\n" << text;
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0)
        << relative << " mutant " << k << " took too long";
  }
  EXPECT_GT(rejected, kMutations / 4);  // the mutations do bite
  std::filesystem::remove_all(dir);
}

TEST(ParserFuzzTest, KitchenWorld) {
  Fuzz("worlds/kitchen.yaml", 1, [](const std::string& path) { LoadWorldFile(path); });
}

TEST(ParserFuzzTest, MobileWorld) {
  Fuzz("worlds/mobile.yaml", 2, [](const std::string& path) { LoadWorldFile(path); });
}

TEST(ParserFuzzTest, ParameterFile) {
  Fuzz("worlds/params/default.yaml", 3, [](const std::string& path) { LoadParamsFile(path); });
}

TEST(ParserFuzzTest, FaultsFile) {
  Fuzz("worlds/faults/realistic.yaml", 4, [](const std::string& path) { LoadFaultsFile(path); });
}

TEST(ParserFuzzTest, MechanismSideFile) {
  Fuzz("worlds/furniture/cabinet_door.yaml", 5, [](const std::string& path) {
    LoadWorldFile(std::filesystem::path(path).parent_path().parent_path().string() + "/kitchen.yaml");
  });
}

// The mechanism's URDF (the cabinet: its carcass, door and joint) and the robot's, found through
// the data folder (AJAR_DATA_DIR pointed at the copy).
TEST(ParserFuzzTest, MechanismUrdf) {
  Fuzz("worlds/furniture/cabinet_door.urdf", 6, [](const std::string& path) {
    LoadWorldFile(std::filesystem::path(path).parent_path().parent_path().string() + "/kitchen.yaml");
  });
}

TEST(ParserFuzzTest, RobotUrdf) {
  Fuzz("worlds/robots/lwr4.urdf", 7, [](const std::string& path) {
    const std::string worlds = std::filesystem::path(path).parent_path().parent_path().string();
    setenv("AJAR_DATA_DIR", worlds.c_str(), 1);
    try {
      LoadWorldFile(worlds + "/kitchen.yaml");
    } catch (...) {
      unsetenv("AJAR_DATA_DIR");
      throw;
    }
    unsetenv("AJAR_DATA_DIR");
  });
}

// The Panda's URDF: its <mesh> names mutated too (a missing, misnamed or unreadable mesh must fail
// as a ModelError at the URDF, like any other bad robot description).
TEST(ParserFuzzTest, PandaUrdfWithMeshes) {
  Fuzz("worlds/robots/panda.urdf", 8, [](const std::string& path) {
    const std::string worlds = std::filesystem::path(path).parent_path().parent_path().string();
    setenv("AJAR_DATA_DIR", worlds.c_str(), 1);
    try {
      LoadWorldFile(worlds + "/kitchen_panda.yaml");
    } catch (...) {
      unsetenv("AJAR_DATA_DIR");
      throw;
    }
    unsetenv("AJAR_DATA_DIR");
  });
}

}  // namespace
}  // namespace ajar::config
