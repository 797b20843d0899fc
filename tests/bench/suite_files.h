#pragma once
// Tiny suite files for the tests of `ajar bench`, written to a directory of their own per test
// (ctest runs tests in parallel).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ajar::bench::testing {

inline std::string SourcePath(const std::string& relative) {
  return std::string(AJAR_SOURCE_DIR) + "/" + relative;
}

/// An empty directory named after the running test.
inline std::filesystem::path TestDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ajar_bench_tests" /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Four short episodes (the default world's 5 kg sash under the joint law lifts in about 2 s
/// simulated): two values of kappa_d times two seeds of perturbed mass and friction.
inline std::string TinySuite() {
  return "name: tiny\n"
         "groups:\n"
         "  - name: sash\n"
         "    world: " + SourcePath("worlds/default.yaml") + "\n"
         "    mechanisms: [sash]\n"
         "    controllers: [joint]\n"
         "    grid:\n"
         "      joint.kappa_d_N_per_s: [200, 300]\n"
         "    seeds: 2\n"
         "    perturb: {mass: 0.1, friction: 0.3}\n";
}

}  // namespace ajar::bench::testing
