// The pure parts of `ajar tune-zone`: its lists, the statistics of a setting, the Pareto front,
// the recommendation and the suite it writes.
#include "tune_zone.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ajar/controller/config_error.h"
#include "suite.h"
#include "test_worlds.h"

namespace ajar::bench {
namespace {

bool Mentions(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ParseNumberListTest, ReadsCommaSeparatedNumbersInOrder) {
  const ParsedList<double> list = ParseNumberList("0.05,0.1, 0.15 ", "--margins", 0, 2, "m");
  EXPECT_EQ(list.error, "");
  EXPECT_EQ(list.values, (std::vector<double>{0.05, 0.1, 0.15}));
  // The range's ends are in it.
  EXPECT_EQ(ParseNumberList("0,2", "--margins", 0, 2, "m").values, (std::vector<double>{0, 2}));
}

TEST(ParseNumberListTest, EveryBadEntryIsNamedWithItsFlag) {
  for (const std::string bad :
       {"abc", "0.1,x", "1e", "nan", "inf", "-0.1", "2.5", "0.1,,0.2", "0.1,", ",0.1", "0x1p-3z"}) {
    const ParsedList<double> list = ParseNumberList(bad, "--margins", 0, 2, "m");
    EXPECT_TRUE(Mentions(list.error,
                         "--margins: expected a comma-separated list of numbers in "
                         "[0, 2] m, got '"))
        << bad << ": " << list.error;
    EXPECT_TRUE(Mentions(list.error, "in '" + bad + "'")) << bad << ": " << list.error;
  }
  EXPECT_EQ(ParseNumberList("0.1,x", "--gains", 0, 10, "m/s").error,
            "--gains: expected a comma-separated list of numbers in [0, 10] m/s, got 'x' in "
            "'0.1,x'");
}

TEST(ParseNumberListTest, AnEmptyListOrARepeatedValueIsAnError) {
  EXPECT_EQ(
      ParseNumberList("", "--gains", 0, 10, "m/s").error,
      "--gains: expected a comma-separated list of numbers in [0, 10] m/s, got an empty list");
  EXPECT_EQ(ParseNumberList(" ", "--gains", 0, 10, "m/s").values.size(), 0u);
  EXPECT_EQ(ParseNumberList("0.3,0.1,0.30", "--gains", 0, 10, "m/s").error,
            "--gains: '0.30' appears twice in '0.3,0.1,0.30'");
}

TEST(ParseNameListTest, ReadsNamesAndRejectsEmptyOrRepeatedOnes) {
  const ParsedList<std::string> list = ParseNameList("cupboard_door, drawer", "--mechanisms");
  EXPECT_EQ(list.error, "");
  EXPECT_EQ(list.values, (std::vector<std::string>{"cupboard_door", "drawer"}));
  EXPECT_EQ(ParseNameList("", "--mechanisms").error,
            "--mechanisms: expected a comma-separated list of names, got none");
  EXPECT_EQ(ParseNameList("door,,drawer", "--mechanisms").error,
            "--mechanisms: expected a comma-separated list of names, got an empty entry in "
            "'door,,drawer'");
  EXPECT_EQ(ParseNameList("door,drawer,door", "--mechanisms").error,
            "--mechanisms: 'door' appears twice in 'door,drawer,door'");
}

TEST(ParseVaryTest, ReadsAPathAndItsValues) {
  std::string error;
  const std::optional<TuneAxis> axis =
      ParseVary("mobile.base.repulsion.influence_m=0.1, 0.2", &error);
  ASSERT_TRUE(axis.has_value()) << error;
  EXPECT_EQ(axis->path, "mobile.base.repulsion.influence_m");
  EXPECT_EQ(axis->values, (std::vector<std::string>{"0.1", "0.2"}));
  // Any scalar: the parameter reader checks it when the suite is read.
  EXPECT_EQ(ParseVary("mobile.zone.shape=box,cylinder", &error)->values,
            (std::vector<std::string>{"box", "cylinder"}));
}

TEST(ParseVaryTest, AMalformedAxisIsNamed) {
  for (const std::string bad : {"mobile.zone.margin_m", "=0.1", ".a=1", "a.=1", "a..b=1",
                                "a b=1", "a=", "a=1,,2", "a=1,1"}) {
    std::string error;
    EXPECT_FALSE(ParseVary(bad, &error).has_value()) << bad;
    EXPECT_TRUE(Mentions(error, "--vary")) << bad << ": " << error;
  }
}

TEST(QuantileTest, InterpolatesBetweenOrderStatistics) {
  // Sorted 1..5: position 0.05 * 4 = 0.2, so 1 + 0.2 (2 - 1).
  EXPECT_DOUBLE_EQ(Quantile({5, 3, 1, 4, 2}, 0.05), 1.2);
  EXPECT_DOUBLE_EQ(Quantile({0.3, 0.1, 0.2}, 0.5), 0.2);
  EXPECT_DOUBLE_EQ(Quantile({0.3, 0.1, 0.2}, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(Quantile({0.3, 0.1, 0.2}, 1.0), 0.3);
  EXPECT_DOUBLE_EQ(Quantile({7}, 0.05), 7);
}

TuneEpisode Episode(bool success, double time_s, double zone_m, double base_m, double travel_m,
                    double joint_deg, double peak_N) {
  TuneEpisode e;
  e.success = success;
  e.reason = success ? "target-reached" : "time-limit";
  e.time_s = time_s;
  e.min_arm_zone_distance_m = zone_m;
  e.min_arm_base_distance_m = base_m;
  e.base_travel_m = travel_m;
  e.min_joint_limit_margin_deg = joint_deg;
  e.peak_force_N = peak_N;
  return e;
}

TEST(SummarizeTest, SharesDepthsPercentilesAndMediansWorkedByHand) {
  const SettingStats s =
      Summarize({"0.1", "0.3"}, {Episode(true, 4.0, 0.20, 0.30, 1.0, 50, 30),
                                 Episode(false, 30.0, -0.02, 0.10, 2.0, 40, 80),
                                 Episode(true, 6.0, 0.05, 0.20, 0.0, 60, 20),
                                 Episode(true, 5.0, -0.06, 0.05, 0.5, 10, 40)});
  EXPECT_EQ(s.values, (std::vector<std::string>{"0.1", "0.3"}));
  EXPECT_EQ(s.episodes, 4);
  EXPECT_EQ(s.successes, 3);
  EXPECT_DOUBLE_EQ(s.success_rate(), 0.75);
  EXPECT_DOUBLE_EQ(s.success_ci95.low, WilsonInterval(3, 4).low);
  EXPECT_EQ(s.entered, 2);
  EXPECT_DOUBLE_EQ(s.entered_share(), 0.5);
  EXPECT_DOUBLE_EQ(*s.median_depth_m, 0.04);  // (0.02 + 0.06) / 2
  EXPECT_DOUBLE_EQ(*s.worst_depth_m, 0.06);
  // Clearances sorted 0.05, 0.10, 0.20, 0.30: position 0.05 * 3 = 0.15, 0.05 + 0.15 * 0.05.
  EXPECT_DOUBLE_EQ(s.p5_arm_base_distance_m, 0.0575);
  EXPECT_EQ(s.min_arm_base_distance_m, 0.05);
  EXPECT_DOUBLE_EQ(s.median_base_travel_m, 0.75);  // (0.5 + 1.0) / 2
  EXPECT_DOUBLE_EQ(*s.median_time_to_open_s, 5.0);  // of 4, 5, 6: the failure's 30 s left out
  EXPECT_DOUBLE_EQ(s.p5_joint_margin_deg, 14.5);    // 10 + 0.15 * (40 - 10)
  EXPECT_EQ(s.min_joint_margin_deg, 10);
  EXPECT_DOUBLE_EQ(s.median_peak_force_N, 35);  // (30 + 40) / 2
  EXPECT_EQ(s.max_peak_force_N, 80);
  EXPECT_EQ(s.failures, "time-limit x1");
}

TEST(SummarizeTest, NoEntryLeavesNoDepthAndNoSuccessNoTime) {
  const SettingStats s = Summarize({}, {Episode(false, 40, 0.1, 0.3, 0.5, 10, 5),
                                        Episode(false, 30, 0.0, 0.3, 0.5, 20, 5)});
  EXPECT_EQ(s.entered, 0);  // at 0 the arm touches the zone: not in it
  EXPECT_FALSE(s.median_depth_m.has_value());
  EXPECT_FALSE(s.median_time_to_open_s.has_value());
  EXPECT_EQ(s.failures, "time-limit x2");
}

SettingStats Setting(double success, double entered, double clearance_m, double time_s) {
  SettingStats s;
  s.episodes = 100;
  s.measured = 100;
  s.successes = static_cast<int>(success * 100 + 0.5);
  s.entered = static_cast<int>(entered * 100 + 0.5);
  s.p5_arm_base_distance_m = clearance_m;
  s.p5_joint_margin_deg = 30;
  if (s.successes > 0) s.median_time_to_open_s = time_s;
  return s;
}

TEST(MarkParetoTest, TheSettingsNoneBeatsInClearanceAndTime) {
  std::vector<SettingStats> s{Setting(1, 0, 0.10, 4.0), Setting(1, 0, 0.20, 5.0),
                              Setting(1, 0, 0.15, 5.5), Setting(1, 0, 0.05, 4.0),
                              Setting(0, 0, 0.50, 0)};
  MarkPareto(&s);
  EXPECT_TRUE(s[0].pareto);   // the fastest with the most clearance of the fastest
  EXPECT_TRUE(s[1].pareto);   // the most clearance
  EXPECT_FALSE(s[2].pareto);  // slower than [1] with less clearance
  EXPECT_FALSE(s[3].pareto);  // as fast as [0], less clearance
  EXPECT_FALSE(s[4].pareto);  // opened nothing: no time
}

constexpr TuneBounds kBounds{0.99, 0.01, 0.05, 5.0};

TEST(RecommendTest, TheFastestSettingWithinTheBounds) {
  std::vector<SettingStats> s{
      Setting(1.00, 0.00, 0.20, 5.0),   // within the bounds
      Setting(1.00, 0.00, 0.04, 3.0),   // faster, but the arm within 4 cm of the platform
      Setting(0.98, 0.00, 0.30, 2.0),   // fastest, but 2 % failed
      Setting(0.99, 0.01, 0.10, 4.5),   // at the bounds: within, faster than the first
      Setting(1.00, 0.02, 0.30, 4.0),   // faster, but 2 % in the zone
      Setting(1.00, 0.00, 0.30, 4.2)};  // faster still within the clearance, but a joint limit
  s[5].p5_joint_margin_deg = 4.9;
  EXPECT_EQ(Recommend(s, kBounds), 3u);
  EXPECT_EQ(Recommend(s, {0.99, 0.01, 0.04, 5.0}), 1u);
  EXPECT_EQ(Recommend(s, {0.98, 0.01, 0.05, 5.0}), 2u);
  EXPECT_EQ(Recommend(s, {0.99, 0.02, 0.05, 5.0}), 4u);
  EXPECT_EQ(Recommend(s, {0.99, 0.01, 0.05, 4.0}), 5u);  // a joint margin of 4.9 deg is enough
  EXPECT_FALSE(Recommend(s, {0.99, 0.01, 0.5, 5.0}).has_value());
  EXPECT_FALSE(Recommend({}, kBounds).has_value());
}

TEST(RecommendTest, TiesGoToFewerEntriesThenClearanceThenSuccessThenTheLater) {
  const TuneBounds loose{0.9, 0.1, 0.0, 0.0};
  EXPECT_EQ(Recommend({Setting(1, 0.05, 0.3, 4), Setting(1, 0.0, 0.1, 4)}, loose), 1u);
  EXPECT_EQ(Recommend({Setting(1, 0, 0.1, 4), Setting(1, 0, 0.3, 4), Setting(1, 0, 0.2, 4)}, loose),
            1u);
  EXPECT_EQ(Recommend({Setting(0.95, 0, 0.3, 4), Setting(1, 0, 0.3, 4)}, loose), 1u);
  EXPECT_EQ(Recommend({Setting(1, 0, 0.3, 4), Setting(1, 0, 0.3, 4)}, loose), 1u);
  // A time shorter by more than kTimeTie_s wins whatever else.
  EXPECT_EQ(Recommend({Setting(1, 0, 0.3, 4), Setting(1, 0.05, 0.1, 4 - 1e-3)}, loose), 1u);
}

std::filesystem::path Scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("ajar_tune_zone_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "suites");
  std::filesystem::create_directories(dir / "out");
  return dir;
}

void Write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

const char* kTwoGroups =
    "name: s\n"
    "groups:\n"
    "  - name: named\n"
    "    world: ../worlds/w.yaml\n"
    "    mechanisms: all\n"
    "    grid: {joint.kappa_d_N_per_s: [100, 200]}\n"
    "    seeds: 1\n"
    "  - name: random\n"
    "    world: ../worlds/w.yaml\n"
    "    random_mechanisms: {first_seed: 7, count: 20}\n"
    "    random_ranges: ../worlds/r.yaml\n"
    "    seeds: 1\n";

TEST(TuningSuiteYamlTest, EveryGroupCrossedWithTheAxesFirstAndItsPathsRelativeToTheOutput) {
  const std::filesystem::path dir = Scratch("suite");
  Write(dir / "suites" / "s.yaml", kTwoGroups);
  const std::vector<TuneAxis> axes{{"mobile.zone.margin_m", {"0.05", "0.1"}},
                                   {"mobile.base.repulsion.gain_m_per_s", {"0.3"}}};
  const YAML::Node out = YAML::Load(TuningSuiteYaml({(dir / "suites" / "s.yaml").string()}, axes,
                                                    (dir / "out").string(), "tune_zone", 0));
  EXPECT_EQ(out["name"].as<std::string>(), "tune_zone");
  ASSERT_EQ(out["groups"].size(), 2u);
  const YAML::Node named = out["groups"][0];
  EXPECT_EQ(named["name"].as<std::string>(), "named");
  EXPECT_EQ(named["world"].as<std::string>(), "../worlds/w.yaml");  // from out/, as from suites/
  std::vector<std::string> keys;
  for (const auto& entry : named["grid"]) keys.push_back(entry.first.as<std::string>());
  EXPECT_EQ(keys, (std::vector<std::string>{"mobile.zone.margin_m",
                                            "mobile.base.repulsion.gain_m_per_s",
                                            "joint.kappa_d_N_per_s"}));
  EXPECT_EQ(named["grid"]["mobile.zone.margin_m"][1].as<std::string>(), "0.1");
  const YAML::Node random = out["groups"][1];
  EXPECT_EQ(random["random_ranges"].as<std::string>(), "../worlds/r.yaml");
  EXPECT_EQ(random["random_mechanisms"]["first_seed"].as<std::string>(), "7");
  EXPECT_EQ(random["random_mechanisms"]["count"].as<int>(), 20);
  EXPECT_EQ(random["grid"].size(), 2u);
  std::filesystem::remove_all(dir);
}

TEST(TuningSuiteYamlTest, TheHeldOutSuiteKeepsTheRandomGroupsOnTheSeedsAfterTheirOwn) {
  const std::filesystem::path dir = Scratch("held_out");
  Write(dir / "suites" / "s.yaml", kTwoGroups);
  const YAML::Node out =
      YAML::Load(TuningSuiteYaml({(dir / "suites" / "s.yaml").string()},
                                 {{"mobile.zone.margin_m", {"0.1"}}}, (dir / "out").string(),
                                 "held", 50));
  ASSERT_EQ(out["groups"].size(), 1u);
  const YAML::Node random = out["groups"][0];
  EXPECT_EQ(random["name"].as<std::string>(), "random");
  EXPECT_EQ(random["random_mechanisms"]["first_seed"].as<std::string>(), "27");  // 7 + 20
  EXPECT_EQ(random["random_mechanisms"]["count"].as<int>(), 50);
  std::filesystem::remove_all(dir);
}

TEST(TuningSuiteYamlTest, SeveralSuitesPrefixTheirGroupsAndAnAxisAGroupVariesIsAnError) {
  const std::filesystem::path dir = Scratch("several");
  Write(dir / "suites" / "s.yaml", kTwoGroups);
  Write(dir / "suites" / "t.yaml", std::string(kTwoGroups).replace(6, 1, "t"));
  const YAML::Node out = YAML::Load(TuningSuiteYaml(
      {(dir / "suites" / "s.yaml").string(), (dir / "suites" / "t.yaml").string()},
      {{"mobile.zone.margin_m", {"0.1"}}}, (dir / "out").string(), "tune_zone", 0));
  ASSERT_EQ(out["groups"].size(), 4u);
  EXPECT_EQ(out["groups"][0]["name"].as<std::string>(), "s/named");
  EXPECT_EQ(out["groups"][3]["name"].as<std::string>(), "t/random");
  try {
    TuningSuiteYaml({(dir / "suites" / "s.yaml").string()}, {{"joint.kappa_d_N_per_s", {"1"}}},
                    (dir / "out").string(), "tune_zone", 0);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Mentions(e.what(), "s.yaml")) << e.what();
    EXPECT_TRUE(Mentions(e.what(), "s.yaml:6")) << e.what();
    EXPECT_TRUE(Mentions(e.what(), "varies joint.kappa_d_N_per_s itself")) << e.what();
  }
  Write(dir / "suites" / "bad.yaml", "name: x\n");
  EXPECT_THROW(TuningSuiteYaml({(dir / "suites" / "bad.yaml").string()}, {},
                               (dir / "out").string(), "tune_zone", 0),
               ConfigError);
  std::filesystem::remove_all(dir);
}

// The default tuning: the shipped suite crossed with the 3 x 3 default grid is at least the 200
// episodes the tuning needs (issue 21), its random mechanisms drawn from the mobile ranges.
TEST(TuningSuiteYamlTest, TheShippedSuiteWithTheDefaultGridHasAtLeast200Episodes) {
  const std::filesystem::path dir = Scratch("shipped");
  const std::string path = (dir / "out" / "tune_zone.suite.yaml").string();
  std::ofstream(path) << TuningSuiteYaml(
      {sim::testing::SourcePath("bench/suites/tune_zone.yaml")},
      {{"mobile.zone.margin_m", {"0.05", "0.1", "0.15"}},
       {"mobile.base.repulsion.gain_m_per_s", {"0.1", "0.3", "0.6"}}},
      (dir / "out").string(), "tune_zone", 0);
  const Suite suite = LoadSuite(path);
  EXPECT_GE(suite.episodes.size(), 200u);
  bool random = false;
  for (const SuiteGroup& g : suite.groups) {
    EXPECT_EQ(g.settings.size(), 9u) << g.name;
    for (const SuiteMechanism& m : g.mechanisms) {
      EXPECT_TRUE(static_cast<bool>(m.world->robot.mobile_base)) << g.name << " " << m.name;
      if (m.random) {
        random = true;
        EXPECT_NE(m.random_ranges_path.find("random_mechanisms_mobile.yaml"), std::string::npos);
      }
    }
  }
  EXPECT_TRUE(random);
  std::filesystem::remove_all(dir);
}

// The zone's shape is a string axis: the suite written reads each value into its setting's
// parameters, and a value the parameter file rejects is a ConfigError naming the field.
TEST(TuningSuiteYamlTest, TheZonesShapeIsAnAxisOfNames) {
  const std::filesystem::path dir = Scratch("shape");
  const std::string path = (dir / "out" / "tune_zone.suite.yaml").string();
  std::ofstream(path) << TuningSuiteYaml(
      {sim::testing::SourcePath("bench/suites/tune_zone.yaml")},
      {{"mobile.zone.shape", {"box", "capsule", "platform"}}}, (dir / "out").string(), "tune_zone",
      0);
  const Suite suite = LoadSuite(path);
  using Shape = geometry::BaseZoneParams::Shape;
  for (const SuiteGroup& g : suite.groups) {
    ASSERT_EQ(g.settings.size(), 3u) << g.name;
    const Shape expected[] = {Shape::kBox, Shape::kCapsule, Shape::kPlatform};
    for (std::size_t s = 0; s < 3; ++s) {
      ASSERT_TRUE(g.settings[s].params.mobile.has_value()) << g.name;
      EXPECT_EQ(g.settings[s].params.mobile->zone.shape, expected[s]) << g.name << " " << s;
    }
  }
  std::ofstream(path) << TuningSuiteYaml(
      {sim::testing::SourcePath("bench/suites/tune_zone.yaml")},
      {{"mobile.zone.shape", {"sphere"}}}, (dir / "out").string(), "tune_zone", 0);
  try {
    LoadSuite(path);
    ADD_FAILURE() << "accepted mobile.zone.shape=sphere";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Mentions(e.what(), "mobile.zone.shape")) << e.what();
    EXPECT_TRUE(Mentions(e.what(), "'box', 'cylinder', 'capsule' or 'platform'")) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ajar::bench
