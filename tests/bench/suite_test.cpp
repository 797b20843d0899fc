// Reading, checking and expanding suite files (bench/suite.h). No episode runs here.
#include "suite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "ajar/config/world_file.h"
#include "ajar/scenario/random_mechanism.h"
#include "suite_files.h"
#include "test_text.h"

namespace ajar::bench {
namespace {

using test_support::Contains;
using test_support::ReplaceFirst;
using testing::SourcePath;
using testing::TestDir;
using testing::WriteFile;

// Line numbers below are of this text: 1 name, 2 groups, 3 '- name', 4 world, 5 mechanisms,
// 6 controllers, 7 grid, 8 kappa_d, 9 margin (none: LWR), 10 seeds, 11 perturb.
std::string GoodSuite() {
  return "name: good\n"
         "groups:\n"
         "  - name: lwr\n"
         "    world: ../../../../" + std::string("WORLD") + "\n"
         "    mechanisms: [drawer, sash]\n"
         "    controllers: [joint, follow]\n"
         "    grid:\n"
         "      joint.kappa_d_N_per_s: [100, 200]\n"
         "      estimator.window_size: 50\n"
         "    seeds: 2\n"
         "    perturb: {mass: 0.2, friction: 0.3}\n"
         "  - name: mobile\n"
         "    world: " + SourcePath("worlds/mobile.yaml") + "\n"
         "    mechanisms: all\n"
         "    seeds: [7]\n";
}

// The suite file in a directory of its own; the first group's world given relative to it.
std::string Write(const std::string& text) {
  const std::filesystem::path dir = TestDir();
  const std::filesystem::path world = std::filesystem::relative(SourcePath("worlds/default.yaml"), dir);
  test_support::WriteWorldWithoutHome(SourcePath("worlds/default.yaml"), dir);  // for a start from home
  std::string suite = text;
  if (const std::size_t at = suite.find("../../../../WORLD"); at != std::string::npos)
    suite.replace(at, std::string("../../../../WORLD").size(), world.string());
  return WriteFile(dir / "suite.yaml", suite);
}

std::string LoadError(const std::string& text) {
  const std::string path = Write(text);
  try {
    LoadSuite(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(SuiteTest, ExpandsGroupByMechanismByControllerBySettingBySeed) {
  const Suite suite = LoadSuite(Write(GoodSuite()));
  EXPECT_EQ(suite.name, "good");
  ASSERT_EQ(suite.groups.size(), 2u);
  const SuiteGroup& lwr = suite.groups[0];
  ASSERT_EQ(lwr.mechanisms.size(), 2u);
  ASSERT_EQ(lwr.settings.size(), 2u);  // 2 x 1 values
  ASSERT_EQ(suite.episodes.size(), 2u * 2 * 2 * 2 + 3);  // the mobile world: 3 tasks, 1 seed
  for (std::size_t i = 0; i < suite.episodes.size(); ++i) EXPECT_EQ(suite.episodes[i].id, static_cast<long>(i));
  // The seed varies fastest, then the setting, the controller, the mechanism, the group.
  const SuiteEpisode& e5 = suite.episodes[5];  // drawer, follow, kappa_d 100, seed 1
  EXPECT_EQ(e5.group, 0);
  EXPECT_EQ(lwr.mechanisms[static_cast<std::size_t>(e5.mechanism)].name, "drawer");
  EXPECT_EQ(e5.controller, robot::ControllerKind::kFollow);
  EXPECT_EQ(e5.setting, 0);
  EXPECT_EQ(e5.seed, 1u);
  const SuiteEpisode& e10 = suite.episodes[10];  // sash, joint, kappa_d 200, seed 0
  EXPECT_EQ(lwr.mechanisms[static_cast<std::size_t>(e10.mechanism)].name, "sash");
  EXPECT_EQ(e10.controller, robot::ControllerKind::kJoint);
  EXPECT_EQ(e10.setting, 1);
  EXPECT_EQ(e10.seed, 0u);
  const SuiteEpisode& last = suite.episodes.back();
  EXPECT_EQ(last.group, 1);
  EXPECT_EQ(last.seed, 7u);
  EXPECT_EQ(last.controller, robot::ControllerKind::kCartesian);  // the mobile robot's own
  EXPECT_EQ(suite.groups[1].mechanisms.size(), 3u);              // all
}

TEST(SuiteTest, OverridesReachTheParametersAndNothingElseChanges) {
  const Suite suite = LoadSuite(Write(GoodSuite()));
  const robot::ControllerParams file = config::LoadParamsFile(SourcePath("worlds/params/default.yaml"));
  const SuiteGroup& lwr = suite.groups[0];
  for (int s = 0; s < 2; ++s) {
    const ParamSetting& setting = lwr.settings[static_cast<std::size_t>(s)];
    ASSERT_EQ(setting.overrides.size(), 2u);
    EXPECT_EQ(setting.overrides[0].path, "joint.kappa_d_N_per_s");
    EXPECT_EQ(setting.overrides[0].value, s == 0 ? "100" : "200");
    EXPECT_EQ(setting.params.joint.kappa_d_N_per_s, s == 0 ? 100.0 : 200.0);
    EXPECT_EQ(setting.params.estimator.window_size, 50);
    EXPECT_EQ(setting.params.joint.k_cor_per_s, file.joint.k_cor_per_s);
    EXPECT_EQ(setting.params.impedance.stiffness_Nm_per_rad, file.impedance.stiffness_Nm_per_rad);
  }
  EXPECT_TRUE(suite.groups[1].settings[0].overrides.empty());
}

TEST(SuiteTest, ASeedPerturbsTheSameWayUnderEveryControllerAndSettingOfItsGroup) {
  const Suite suite = LoadSuite(Write(GoodSuite()));
  std::set<double> masses_of_seed[2];
  const double nominal_damping = suite.groups[0].mechanisms[1].world->mechanisms[2].damping;
  for (const SuiteEpisode& e : suite.episodes) {
    if (e.group != 0 || e.mechanism != 1) continue;  // the sash: 5 kg, 2 N friction
    masses_of_seed[e.seed].insert(e.values.mass_kg);
    EXPECT_GE(e.values.mass_kg, 5.0 * 0.8);
    EXPECT_LE(e.values.mass_kg, 5.0 * 1.2);
    EXPECT_GE(e.values.friction, 2.0 * 0.7);
    EXPECT_LE(e.values.friction, 2.0 * 1.3);
    EXPECT_EQ(e.values.damping, nominal_damping) << "no damping range: unperturbed";
  }
  ASSERT_EQ(masses_of_seed[0].size(), 1u);  // 2 controllers x 2 settings, one draw
  ASSERT_EQ(masses_of_seed[1].size(), 1u);
  EXPECT_NE(*masses_of_seed[0].begin(), *masses_of_seed[1].begin());
}

TEST(SuiteTest, PerturbDrawsFromTheStreamAloneInAFixedOrder) {
  const MechanismValues nominal{2.0, 1.0, 0.5, 3.0, 0.25};
  const PerturbRanges ranges{0.2, 0.1, 0.3, 0.05, 0.5};
  const MechanismValues a = Perturb(nominal, ranges, 42), b = Perturb(nominal, ranges, 42);
  EXPECT_EQ(a.mass_kg, b.mass_kg);
  EXPECT_EQ(a.spring_preload, b.spring_preload);
  scenario::PortableRandom random(42);
  EXPECT_DOUBLE_EQ(a.mass_kg, 2.0 * (1 + 0.2 * (2 * random.Uniform01() - 1)));
  EXPECT_DOUBLE_EQ(a.damping, 1.0 * (1 + 0.1 * (2 * random.Uniform01() - 1)));
  // A zero range still takes its draw: widening one range leaves the others' values alone.
  const MechanismValues c = Perturb(nominal, PerturbRanges{0.2, 0.0, 0.3, 0.05, 0.5}, 42);
  EXPECT_EQ(c.damping, 1.0);
  EXPECT_EQ(c.friction, a.friction);
  EXPECT_EQ(c.spring_preload, a.spring_preload);
  EXPECT_NE(Perturb(nominal, ranges, 43).mass_kg, a.mass_kg);
}

TEST(SuiteTest, TheEpisodeWorldCarriesThePerturbedMechanismAndTheSettingsParameters) {
  const Suite suite = LoadSuite(Write(GoodSuite()));
  const SuiteEpisode& e = suite.episodes[10];  // sash, joint, kappa_d 200
  const auto [world, index] = EpisodeWorld(suite, e);
  const config::MechanismSpec& nominal = suite.groups[0].mechanisms[1].world->mechanisms[2];
  const config::MechanismSpec& m = world.mechanisms[static_cast<std::size_t>(index)];
  EXPECT_EQ(m.name, "sash");
  EXPECT_EQ(m.inertial.mass_kg, e.values.mass_kg);
  EXPECT_NEAR(m.inertial.I_C_L(0, 0) / nominal.inertial.I_C_L(0, 0),
              e.values.mass_kg / nominal.inertial.mass_kg, 1e-12);  // the same body, denser
  EXPECT_EQ(m.friction, e.values.friction);
  EXPECT_EQ(world.params.joint.kappa_d_N_per_s, 200.0);
  EXPECT_EQ(world.mechanisms.size(), 3u);  // the others stay in the scene
}

TEST(SuiteTest, RandomMechanismsAreDrawnOnceBySeedIntoWorldsOfTheirOwn) {
  const Suite suite = LoadSuite(Write(
      "name: random\n"
      "groups:\n"
      "  - name: unknown\n"
      "    world: ../../../../WORLD\n"
      "    random_mechanisms: {first_seed: 12, count: 2}\n"
      "    seeds: 1\n"));
  ASSERT_EQ(suite.groups[0].mechanisms.size(), 2u);
  EXPECT_EQ(suite.groups[0].mechanisms[0].name, "random_12");
  EXPECT_EQ(suite.groups[0].mechanisms[1].name, "random_13");
  EXPECT_EQ(suite.groups[0].mechanisms[1].world->mechanisms.size(), 1u);
  EXPECT_EQ(suite.episodes.size(), 2u);
}

// The draws run on several threads: each is the one DrawRandomMechanism gives its seed, in seed
// order; when none can be drawn, the first seed is the one named.
TEST(SuiteTest, RandomMechanismsDrawnInParallelAreTheDrawsOfTheirSeedsInOrder) {
  const std::string text =
      "name: random\ngroups:\n  - name: unknown\n    world: ../../../../WORLD\n"
      "    random_mechanisms: {first_seed: 40, count: 6}\n    seeds: 1\n";
  const Suite suite = LoadSuite(Write(text));
  const config::WorldSpec world = config::LoadWorldFile(SourcePath("worlds/default.yaml"));
  ASSERT_EQ(suite.groups[0].mechanisms.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    const scenario::RandomMechanism alone = scenario::DrawRandomMechanism(
        40 + k, scenario::ShippedRandomMechanismRanges(), world);
    const SuiteMechanism& m = suite.groups[0].mechanisms[static_cast<std::size_t>(k)];
    EXPECT_EQ(m.name, alone.spec.name);
    EXPECT_EQ(m.random->attempt, alone.attempt) << m.name;
    EXPECT_EQ(m.random->spec.p_WH, alone.spec.p_WH) << m.name;
  }
  // Handles out of any reach, one draw allowed: every seed fails, and seed 40 is named.
  std::string ranges = testing::ReadFile(SourcePath("worlds/random_mechanisms.yaml"));
  ranges = ReplaceFirst(ranges, "handle_distance_m: [0.45, 0.75]", "handle_distance_m: [5, 6]");
  ranges = ReplaceFirst(ranges, "max_attempts: 200", "max_attempts: 1");
  const std::string path =
      Write(ReplaceFirst(text, "    seeds: 1\n", "    random_ranges: far.yaml\n    seeds: 1\n"));
  WriteFile(std::filesystem::path(path).parent_path() / "far.yaml", ranges);
  try {
    LoadSuite(path);
    ADD_FAILURE() << "unreachable handles were drawn";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), "random mechanism of seed 40: ")) << e.what();
  }
}

// A group's random_ranges file (relative to the suite) is what its mechanisms are drawn from, and its
// text, like the shipped file's for a group without one, is in the hash.
TEST(SuiteTest, RandomMechanismsAreDrawnFromTheGroupsRangesFileWhoseTextIsInTheHash) {
  const std::string shipped = testing::ReadFile(SourcePath("worlds/random_mechanisms.yaml"));
  std::string drawers = shipped;
  for (const char* kind : {"side_door", "flap_door", "sash", "crank"}) {
    const std::string field = std::string("weight_") + kind + ": ";
    const std::size_t at = drawers.find(field) + field.size();
    drawers.replace(at, drawers.find(' ', at) - at, "0");
  }
  const std::string text =
      "name: random\ngroups:\n  - name: unknown\n    world: ../../../../WORLD\n"
      "    random_mechanisms: {first_seed: 12, count: 2}\n    seeds: 1\n";
  const std::string with_ranges =
      ReplaceFirst(text, "    seeds: 1\n", "    random_ranges: ranges/mine.yaml\n    seeds: 1\n");
  // Writes the suite, and `ranges` beside it, and reads them.
  auto load = [](const std::string& suite, const std::string& ranges) {
    const std::string path = Write(suite);
    const std::filesystem::path dir = std::filesystem::path(path).parent_path() / "ranges";
    std::filesystem::create_directories(dir);
    WriteFile(dir / "mine.yaml", ranges);
    return LoadSuite(path);
  };
  const Suite plain = load(text, drawers);
  EXPECT_EQ(plain.groups[0].mechanisms[0].world->mechanisms[0].type, config::MechanismSpec::Type::kRevolute);
  const Suite mine = load(with_ranges, drawers);
  for (const SuiteMechanism& m : mine.groups[0].mechanisms)
    EXPECT_EQ(m.world->mechanisms[0].type, config::MechanismSpec::Type::kPrismatic) << m.name;
  EXPECT_NE(mine.hash, plain.hash);
  EXPECT_NE(load(with_ranges, "# mine\n" + drawers).hash, mine.hash);  // the file's text, comments too
  EXPECT_EQ(load(with_ranges, shipped).hash, plain.hash);  // the same text as the shipped file's
  // Errors: the suite's place, then the ranges file's.
  const std::string path = Write(with_ranges);
  WriteFile(std::filesystem::path(path).parent_path() / "mine.yaml", drawers);
  try {
    LoadSuite(path);
    ADD_FAILURE() << "a missing ranges file was read";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), "suite.yaml:6: field 'groups[0].random_ranges': "));
    EXPECT_TRUE(Contains(e.what(), "ranges/mine.yaml: cannot open file"));
  }
  try {
    load(with_ranges, ReplaceFirst(drawers, "max_attempts: 200", "max_attempts: 0"));
    ADD_FAILURE() << "a bad ranges file was read";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), "suite.yaml:6: field 'groups[0].random_ranges': "));
    const long line = 1 + std::count(shipped.begin(), shipped.begin() + static_cast<long>(shipped.find("max_attempts")), '\n');
    EXPECT_TRUE(Contains(e.what(), "mine.yaml:" + std::to_string(line) +
                                       ": field 'checks.max_attempts': value 0 is out of range"));
  }
}

TEST(SuiteTest, TheHashFollowsTheEpisodesNotTheLayout) {
  const std::string good = Write(GoodSuite());
  const std::string hash = LoadSuite(good).hash;
  EXPECT_EQ(hash.size(), 16u);
  EXPECT_EQ(LoadSuite(good).hash, hash);
  const std::string text = testing::ReadFile(good);
  EXPECT_EQ(LoadSuite(WriteFile(good, "# a comment\n" + text)).hash, hash);
  EXPECT_NE(LoadSuite(WriteFile(good, ReplaceFirst(text, "seeds: 2", "seeds: 3"))).hash, hash);
  EXPECT_NE(LoadSuite(WriteFile(good, ReplaceFirst(text, "mass: 0.2", "mass: 0.1"))).hash, hash);
}

TEST(SuiteTest, AGroupStartsGraspedUnlessItSaysHomeWhichChangesTheHash) {
  const std::string kitchen = "name: k\ngroups:\n  - name: g\n    world: " +
                              SourcePath("worlds/kitchen.yaml") +
                              "\n    mechanisms: [drawer]\n    seeds: 1\n";
  const Suite plain = LoadSuite(Write(kitchen));
  EXPECT_EQ(plain.groups[0].start, sim::EpisodeStart::kGrasped);
  const Suite grasped =
      LoadSuite(Write(ReplaceFirst(kitchen, "    seeds: 1\n", "    seeds: 1\n    start: grasped\n")));
  EXPECT_EQ(grasped.groups[0].start, sim::EpisodeStart::kGrasped);
  EXPECT_EQ(grasped.hash, plain.hash);  // the shipped suites keep their hashes
  const Suite home =
      LoadSuite(Write(ReplaceFirst(kitchen, "    seeds: 1\n", "    seeds: 1\n    start: home\n")));
  EXPECT_EQ(home.groups[0].start, sim::EpisodeStart::kHome);
  EXPECT_NE(home.hash, plain.hash);
}

// Each kind of bad input: the message names the suite file, the line and the field.
struct BadSuite {
  const char* what;
  std::string from, to;
  std::string expected;
};

void PrintTo(const BadSuite& bad, std::ostream* out) { *out << bad.what; }

class SuiteErrorTest : public ::testing::TestWithParam<BadSuite> {};

TEST_P(SuiteErrorTest, NamesFileLineAndField) {
  const BadSuite& bad = GetParam();
  const std::string message = LoadError(ReplaceFirst(GoodSuite(), bad.from, bad.to));
  EXPECT_TRUE(Contains(message, "suite.yaml:" + bad.expected)) << bad.what;
}

INSTANTIATE_TEST_SUITE_P(
    EveryKind, SuiteErrorTest,
    ::testing::Values(
        BadSuite{"no name", "name: good\n", "", "1: field 'name': missing (required)"},
        BadSuite{"a name unfit for a file name", "name: good", "name: my/suite",
                 "1: field 'name': expected letters"},
        BadSuite{"unknown field", "    seeds: 2\n", "    seeds: 2\n    colour: red\n",
                 "11: field 'groups[0].colour': unknown field"},
        BadSuite{"unknown mechanism", "[drawer, sash]", "[drawer, hatch]",
                 "5: field 'groups[0].mechanisms[1]': world "},
        BadSuite{"mechanisms and random ones", "    mechanisms: all\n",
                 "    mechanisms: all\n    random_mechanisms: {first_seed: 0, count: 1}\n",
                 "12: field 'groups[1]': give exactly one of"},
        BadSuite{"random ranges for named mechanisms", "    mechanisms: all\n",
                 "    mechanisms: all\n    random_ranges: ranges.yaml\n",
                 "15: field 'groups[1].random_ranges': is for a group of 'random_mechanisms'"},
        BadSuite{"unknown controller", "[joint, follow]", "[joint, fast]",
                 "6: field 'groups[0].controllers[1]': expected joint, follow or cartesian, got 'fast'"},
        BadSuite{"a controller the robot cannot run", "[joint, follow]", "[joint, cartesian]",
                 "6: field 'groups[0].controllers[1]': controller 'cartesian' needs a velocity-controlled"},
        BadSuite{"an override of an unknown parameter", "joint.kappa_d_N_per_s:", "joint.kapa_d_N_per_s:",
                 "8: field 'groups[0].grid.joint.kapa_d_N_per_s[0]': the parameter file "},
        BadSuite{"an override out of range", "[100, 200]", "[100, 1e9]",
                 "8: field 'groups[0].grid.joint.kappa_d_N_per_s[1]': the parameter file "},
        BadSuite{"an override below a value", "estimator.window_size:", "estimator.window_size.x:",
                 "9: field 'groups[0].grid.estimator.window_size.x': 'estimator.window_size' is a value"},
        BadSuite{"an override given twice", "[100, 200]", "[100, 100]",
                 "8: field 'groups[0].grid.joint.kappa_d_N_per_s[1]': value given twice"},
        BadSuite{"no seeds", "seeds: 2", "seeds: 0",
                 "10: field 'groups[0].seeds': value 0 is out of range"},
        BadSuite{"a seed that is no seed", "seeds: [7]", "seeds: [7, -1]",
                 "15: field 'groups[1].seeds[1]': expected a seed"},
        BadSuite{"a perturbation beyond 90 %", "mass: 0.2", "mass: 1.5",
                 "11: field 'groups[0].perturb.mass': value 1.5 is out of range, expected in [0, 0.9]"},
        BadSuite{"not a finite number", "mass: 0.2", "mass: .inf",
                 "11: field 'groups[0].perturb.mass': expected a finite number, got '.inf'"},
        BadSuite{"a count that is not whole", "seeds: 2", "seeds: 2.5",
                 "10: field 'groups[0].seeds': expected a whole number, got '2.5'"},
        BadSuite{"an unknown perturbation", "friction: 0.3", "colour: 0.3",
                 "11: field 'groups[0].perturb.colour': unknown field"},
        BadSuite{"an unknown start", "    controllers: [joint, follow]\n",
                 "    controllers: [joint, follow]\n    start: sideways\n",
                 "7: field 'groups[0].start': expected 'grasped' or 'home', got 'sideways'"},
        BadSuite{"a start from home without a home",
                 "    world: ../../../../WORLD\n    mechanisms: [drawer, sash]\n    controllers: [joint, follow]\n",
                 "    world: no_home.yaml\n    mechanisms: [drawer, sash]\n    controllers: [joint, follow]\n    start: home\n",
                 "7: field 'groups[0].start': 'home' needs the world's robot.home_deg"},
        BadSuite{"a world that is not there", "../../../../WORLD", "nowhere.yaml",
                 "4: field 'groups[0].world': "},
        BadSuite{"not YAML (yaml-cpp marks the line where the list should have closed)", "seeds: 2",
                 "seeds: [2", "11: not valid YAML: end of sequence flow not found"}));

TEST(SuiteErrorTest, AnOverrideIsCheckedByTheParameterReaderItself) {
  const std::string message =
      LoadError(ReplaceFirst(GoodSuite(), "[100, 200]", "[100, 1e9]"));
  // The parameter reader's own words, and where the value stands in the suite.
  EXPECT_TRUE(Contains(message, "with joint.kappa_d_N_per_s = 1e9 is rejected: field "
                                "'joint.kappa_d_N_per_s': value 1e9 is out of range, expected in [1e-06, 100000]"));
  const std::string unknown =
      LoadError(ReplaceFirst(GoodSuite(), "joint.kappa_d_N_per_s:", "joint.kapa_d_N_per_s:"));
  EXPECT_TRUE(Contains(unknown, "field 'joint.kapa_d_N_per_s': unknown field"));
}

// The error's parts, for a caller that wants them: the suite file, the line, the field, the value
// as written and what was expected.
TEST(SuiteErrorTest, TheErrorCarriesItsParts) {
  const std::string path = Write(ReplaceFirst(GoodSuite(), "mass: 0.2", "mass: 1.5"));
  try {
    LoadSuite(path);
    ADD_FAILURE() << "accepted mass: 1.5";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 11);
    EXPECT_EQ(e.field(), "groups[0].perturb.mass");
    EXPECT_EQ(e.value(), "1.5");
    EXPECT_EQ(e.expected(), "in [0, 0.9]");
  }
  // An override the parameter reader rejects: the value where the suite gives it, and what the
  // parameter reader expected.
  const std::string grid = Write(ReplaceFirst(GoodSuite(), "[100, 200]", "[100, 1e9]"));
  try {
    LoadSuite(grid);
    ADD_FAILURE() << "accepted kappa_d 1e9";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 8);
    EXPECT_EQ(e.field(), "groups[0].grid.joint.kappa_d_N_per_s[1]");
    EXPECT_EQ(e.value(), "1e9");
    EXPECT_EQ(e.expected(), "in [1e-06, 100000]");
  }
}

TEST(SuiteErrorTest, AMissingWorldSaysWhichFileIsMissing) {
  const std::string message = LoadError(ReplaceFirst(GoodSuite(), "../../../../WORLD", "nowhere.yaml"));
  EXPECT_TRUE(Contains(message, "nowhere.yaml: cannot open file"));
}

}  // namespace
}  // namespace ajar::bench
