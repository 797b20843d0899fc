#pragma once
// Tiny suite files for the tests of `ajar bench`, written to a directory of their own per test
// (ctest runs tests in parallel).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <cstdint>
#include <string>
#include <vector>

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

/// The kinds of random mechanism, in the generator's order.
inline const char* const kKinds[] = {"side-door", "flap-door", "drawer", "sash", "crank"};

/// A made-up JSON line of a random mechanism's episode, with the fields `ajar bench` writes:
/// mechanism `seed` of kind kKinds[kind] and handle radius `radius_m` (0 for a slide), the grid
/// setting `overrides`, its outcome; the limit 60 N, the sensor seed 1000 + id.
inline nlohmann::ordered_json RandomRecord(long id, long episodes, std::uint64_t seed, int kind,
                                           double radius_m, nlohmann::ordered_json overrides,
                                           bool success, double time_s, double peak_N,
                                           double error_deg, double mass_kg = 2.0) {
  const bool slide = kind == 2 || kind == 3;
  const nlohmann::ordered_json values{{"mass_kg", mass_kg}, {"damping", 0.5}, {"friction", 1.5},
                                      {"spring_stiffness", 0.0}, {"spring_preload", 0.0}};
  nlohmann::ordered_json drawn = values;
  drawn["handle_radius_m"] = radius_m;
  drawn["required_force_N"] = 10.0 + 20.0 * radius_m;
  return {{"schema_version", 1},
          {"suite", "random"},
          {"suite_hash", "00000000000000cc"},
          {"suite_episodes", episodes},
          {"id", id},
          {"seed", 0},
          {"sensor_seed", 1000 + id},
          {"group", "random"},
          {"world", "../worlds/default.yaml"},
          {"mechanism", "random_" + std::to_string(seed)},
          {"controller", "joint"},
          {"mechanism_type", slide ? "prismatic" : kind == 4 ? "continuous" : "revolute"},
          {"handle_radius_m", radius_m},
          {"overrides", overrides},
          {"perturbed", values},
          {"world_file", "/nonexistent/worlds/default.yaml"},
          {"start", "grasped"},
          {"force_limit_N", 60.0},
          {"random_mechanism",
           {{"seed", seed},
            {"kind", kKinds[kind]},
            {"variant", slide ? "pulled horizontally" : "hinge left"},
            {"describe", std::string(kKinds[kind]) + ", made up"},
            {"ranges_file", nullptr},
            {"drawn", drawn}}},
          {"success", success},
          {"reason", success ? "target-reached" : "time-limit"},
          {"time_s", time_s},
          {"peak_force_N", peak_N},
          {"perp_force_ratio", 0.5},
          {"max_estimate_error_deg", error_deg}};
}

/// A made-up sweep of `mechanisms` random mechanisms (seed k of kind k mod 5) times a 3 x 2 grid
/// (estimator.window_size 10, 100, 1000 x joint.kappa_d_N_per_s 200, 400), in the episode order
/// of `ajar bench` (mechanism, then setting): what `ajar bench` writes for such a suite, without
/// running it. A crank fails at window 1000, every 13th mechanism fails everywhere; the peak force
/// grows with the radius and kappa_d.
inline std::vector<nlohmann::ordered_json> SyntheticRandomSweep(int mechanisms) {
  std::vector<nlohmann::ordered_json> records;
  const int windows[] = {10, 100, 1000};
  const int kappas[] = {200, 400};
  const long episodes = 6L * mechanisms;
  for (int m = 0; m < mechanisms; ++m) {
    const int kind = m % 5;
    const bool slide = kind == 2 || kind == 3;
    const double radius = slide ? 0.0 : 0.101 + 0.005 * (m % 91);  // 0.101 .. 0.551 m
    for (int w = 0; w < 3; ++w)
      for (int k = 0; k < 2; ++k) {
        const bool success = !(kind == 4 && w == 2) && m % 13 != 0;
        records.push_back(RandomRecord(
            static_cast<long>(records.size()), episodes, static_cast<std::uint64_t>(m), kind,
            radius,
            {{"estimator.window_size", windows[w]}, {"joint.kappa_d_N_per_s", kappas[k]}}, success,
            success ? 2.0 + 0.01 * m : 10.0, 20.0 + 80.0 * radius + 10.0 * k,
            0.1 * (w + 1) + radius, 1.0 + 0.02 * (m % 50)));
      }
  }
  return records;
}

}  // namespace ajar::bench::testing
