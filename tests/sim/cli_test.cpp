// The `ajar` program as a user meets it: exit codes, JSON output, messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <tuple>
#include <vector>

#include "ajar/config/world_file.h"
#include "ajar/controller/joint_limit_quality.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"
#include "test_text.h"
#include "test_worlds.h"

namespace {

using ajar::test_support::IsPng;

struct Output {
  int exit_code = -1;
  std::string text;  // stdout and stderr
};

// `environment`: "NAME=value ..." put before the command.
Output Ajar(const std::string& args, const std::string& environment = "") {
  const std::string command = environment + " " + std::string(AJAR_BINARY) + " " + args + " 2>&1";
  Output out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) out.text += buffer.data();
  const int status = pclose(pipe);
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

std::string World() { return ajar::sim::testing::DefaultWorldPath(); }

// The field of a JSON object printed on one line, as text ("true", "4.886").
std::string JsonField(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return "";
  const std::size_t begin = at + key.size() + 3;
  return json.substr(begin, json.find_first_of(",}", begin) - begin);
}

// The field `key` of a JSON object printed on one line, as a number (nan when it is absent).
double JsonNumber(const std::string& json, const std::string& key) {
  const std::string text = JsonField(json, key);
  return text.empty() ? std::nan("") : std::stod(text);
}

// `text` cut into its lines (without the newlines).
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

// printf into a std::string, for the lines the summary prints.
template <typename... Args>
std::string Format(const char* format, Args... args) {
  std::array<char, 512> buffer{};
  std::snprintf(buffer.data(), buffer.size(), format, args...);
  return buffer.data();
}

// A fresh scratch folder for one test.
std::filesystem::path ScratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ajar_cli_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(CliTest, RunJsonPrintsOneObjectWithTheOutcome) {
  const Output out = Ajar("run --world " + World() + " --start grasped --mechanism sash --json");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_EQ(out.text.front(), '{');
  EXPECT_EQ(std::count(out.text.begin(), out.text.end(), '\n'), 1);
  for (const char* key : {"\"success\":true", "\"reason\":\"target-reached\"", "\"opening\":",
                          "\"target\":0.25", "\"time_s\":", "\"peak_force_N\":",
                          "\"perp_force_ratio\":", "\"max_estimate_error_deg\":", "\"sim_time_s\":",
                          "\"wall_time_s\":", "\"controller\":\"joint\"", "\"mechanism\":\"sash\""})
    EXPECT_NE(out.text.find(key), std::string::npos) << key << " in " << out.text;
  // The values: the world as given, the sash's task (worlds/default.yaml: 0.25 m, a slide), the
  // target reached (the opening is at least the target, the handle travelled at least that far),
  // no contact, and on the handle from the start all simulated time is the task's, one step a ms.
  EXPECT_EQ(JsonField(out.text, "world"), "\"" + World() + "\"");
  EXPECT_EQ(JsonField(out.text, "opening_unit"), "\"m\"");
  const double opening = JsonNumber(out.text, "opening");
  EXPECT_GE(opening, 0.25);
  EXPECT_LT(opening, 0.26);
  EXPECT_GE(JsonNumber(out.text, "handle_travel_m"), opening - 1e-9);
  EXPECT_EQ(JsonNumber(out.text, "arm_contact_time_s"), 0.0);
  EXPECT_EQ(JsonField(out.text, "first_contact"), "\"\"");
  const double time_s = JsonNumber(out.text, "time_s");
  EXPECT_GT(time_s, 0.0);
  EXPECT_LT(time_s, 5.0);  // the task's time limit
  EXPECT_EQ(JsonNumber(out.text, "sim_time_s"), time_s);
  EXPECT_NEAR(JsonNumber(out.text, "steps") * 0.001, time_s, 1e-9);
  EXPECT_GT(JsonNumber(out.text, "peak_force_N"), 0.0);
  const double perp = JsonNumber(out.text, "perp_force_ratio");
  EXPECT_GE(perp, 0.0);
  EXPECT_LE(perp, 1.0);
  // The force figures' order: the 99th percentile at most the peak; the share above the joint
  // law's 60 N limit a fraction; the mean force across the motion at most the peak.
  const double p99 = JsonNumber(out.text, "p99_force_N");
  EXPECT_GT(p99, 0.0);
  EXPECT_LE(p99, JsonNumber(out.text, "peak_force_N"));
  const double above = JsonNumber(out.text, "force_above_limit_share");
  EXPECT_GE(above, 0.0);
  EXPECT_LE(above, 1.0);
  const double across = JsonNumber(out.text, "mean_perp_force_N");
  EXPECT_GE(across, 0.0);
  EXPECT_LE(across, JsonNumber(out.text, "peak_force_N"));
  EXPECT_GE(JsonNumber(out.text, "max_estimate_error_deg"), 0.0);
  EXPECT_GT(JsonNumber(out.text, "wall_time_s"), 0.0);
  EXPECT_EQ(out.text.find("\"plan_time_ms\""), std::string::npos) << out.text;  // no approach
  EXPECT_EQ(out.text.find("\"base_travel_m\""), std::string::npos) << out.text;  // no base
}

// The baseline cannot lift the sash: the robot gives up before the time limit, the sash shut.
TEST(CliTest, AFailedEpisodeIsAResultNotAnError) {
  const Output out = Ajar("run --world " + World() + " --start grasped --mechanism sash --controller follow --json");
  EXPECT_EQ(out.exit_code, 0) << out.text;
  EXPECT_NE(out.text.find("\"success\":false"), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("\"reason\":\"blocked\""), std::string::npos) << out.text;
  EXPECT_EQ(JsonField(out.text, "controller"), "\"follow\"");
  EXPECT_LT(std::abs(JsonNumber(out.text, "opening")), 1e-3) << out.text;
  EXPECT_LT(JsonNumber(out.text, "time_s"), 5.0) << out.text;
  const Output human = Ajar("run --world " + World() + " --start grasped --mechanism sash --controller follow");
  EXPECT_EQ(human.exit_code, 0) << human.text;
  EXPECT_EQ(human.text.rfind("FAILED: did not open on 'sash' with the follow controller (blocked)\n", 0), 0u)
      << human.text;
}

// The summary is the JSON's numbers in four lines: what happened, how far in how long, the
// handle force, the force across the motion and the estimate.
TEST(CliTest, HumanSummarySaysWhatHappened) {
  const std::string args = "run --world " + World() + " --start grasped --mechanism drawer";
  const Output out = Ajar(args);
  EXPECT_EQ(out.exit_code, 0) << out.text;
  const Output json = Ajar(args + " --json");  // the same episode (runs are deterministic)
  ASSERT_EQ(json.exit_code, 0) << json.text;
  const std::vector<std::string> lines = Lines(out.text);
  ASSERT_EQ(lines.size(), 4u) << out.text;
  EXPECT_EQ(lines[0], "SUCCESS: opened on 'drawer' with the joint controller (target-reached)");
  // The wall time and the speed-up differ from run to run: the line up to them.
  EXPECT_EQ(lines[1].rfind(Format("  opening %.3f of 0.300 m in %.3f s simulated (",
                                  JsonNumber(json.text, "opening"), JsonNumber(json.text, "time_s")),
                           0),
            0u)
      << lines[1] << "\n" << json.text;
  EXPECT_NE(lines[1].find(" s wall, "), std::string::npos) << lines[1];
  EXPECT_EQ(lines[1].substr(lines[1].size() - 12), "x real time)") << lines[1];
  EXPECT_EQ(lines[2], Format("  peak handle force %.1f N, 99th percentile %.1f N, above the "
                             "controller's limit in %.2f%% of the steps",
                             JsonNumber(json.text, "peak_force_N"),
                             JsonNumber(json.text, "p99_force_N"),
                             100 * JsonNumber(json.text, "force_above_limit_share")))
      << json.text;
  EXPECT_EQ(lines[3], Format("  force across the motion %.1f%% (mean %.2f N), estimate error at "
                             "most %.2f deg",
                             100 * JsonNumber(json.text, "perp_force_ratio"),
                             JsonNumber(json.text, "mean_perp_force_N"),
                             JsonNumber(json.text, "max_estimate_error_deg")))
      << json.text;
}

TEST(CliTest, ListNamesEveryMechanismFirstOnItsLine) {
  const Output out = Ajar("list --world " + World());
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_EQ(out.text, "cupboard_door revolute\ndrawer prismatic\nsash prismatic\n");
}

TEST(CliTest, ListNamesTheKitchenCrankContinuous) {
  const Output out = Ajar("list --world " + ajar::sim::testing::KitchenWorldPath());
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_EQ(out.text.rfind("cupboard_left revolute\n", 0), 0u) << out.text;
  EXPECT_NE(out.text.find("\ncupboard_right revolute\n"), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("\ncrank continuous\n"), std::string::npos) << out.text;
}

TEST(CliTest, RobotCheckReportsTheChainTheFilteredPairsAndTheStiffnessBound) {
  const std::string data = ajar::sim::testing::SourcePath("tests/data/iiwa_spheres/");
  Output out = Ajar("robot check --world " + data + "config/world.yaml");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_NE(out.text.find("iiwa_link_0 -> iiwa_link_ee, 7 joints"), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("filtered iiwa_link_5 ~ iiwa_link_7: srdf (User, line 6)"),
            std::string::npos)
      << out.text;
  EXPECT_NE(out.text.find("usable: yes"), std::string::npos) << out.text;
  // At 4x the shipped stiffness the flange's joint is bounded, and the report says so.
  out = Ajar("robot check " + data + "urdf/iiwa_spheres.urdf --base-link iiwa_link_0 --ee-link "
             "iiwa_link_ee --params " + ajar::sim::testing::SourcePath("worlds/params/default.yaml"));
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_NE(out.text.find("filtered iiwa_link_5 ~ iiwa_link_7: default"), std::string::npos)
      << out.text;  // no SRDF and no home: the pair overlaps at zero, all the check knows
  // A URDF without its chain's ends is a usage error; a link the URDF lacks, the input's.
  EXPECT_EQ(Ajar("robot check " + data + "urdf/iiwa_spheres.urdf").exit_code, 2);
  out = Ajar("robot check " + data + "urdf/iiwa_spheres.urdf --base-link iiwa_link_0 --ee-link "
             "no_such_link");
  EXPECT_EQ(out.exit_code, 1) << out.text;
  EXPECT_NE(out.text.find("no_such_link"), std::string::npos) << out.text;
}

TEST(CliTest, RobotCheckShowsATool) {
  const std::string data = ajar::sim::testing::SourcePath("tests/data/iiwa_spheres/");
  const std::string urdf = "robot check " + data + "urdf/iiwa_spheres.urdf --base-link iiwa_link_0 "
                           "--ee-link iiwa_link_ee ";
  Output out = Ajar(urdf + "--tool parallel_jaw");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_NE(out.text.find("tool: parallel_jaw on iiwa_link_ee"), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("with iiwa_link_ee, parallel_jaw_base, parallel_jaw_left_finger, "
                          "parallel_jaw_right_finger, parallel_jaw_tcp"),
            std::string::npos)
      << out.text;
  // The world form shows the world's tool.
  out = Ajar("robot check --world " + data + "config/world_hand.yaml");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_NE(out.text.find("tool: parallel_jaw on iiwa_link_ee"), std::string::npos) << out.text;
  // A name ajar does not ship, without a grasp link, is a usage error; a grasp link the tool's
  // URDF lacks, the input's.
  EXPECT_EQ(Ajar(urdf + "--tool claw").exit_code, 2);
  out = Ajar(urdf + "--tool " +
             ajar::sim::testing::SourcePath("worlds/robots/tools/parallel_jaw.urdf") +
             " --tool-grasp-link nope");
  EXPECT_EQ(out.exit_code, 1) << out.text;
  EXPECT_NE(out.text.find("grasp link 'nope' is not a link of the tool"), std::string::npos)
      << out.text;
}

TEST(CliTest, RunDefaultsToTheKitchensFirstMechanismFromHome) {
  const Output out = Ajar("run --json");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_NE(out.text.find("\"mechanism\":\"cupboard_left\""), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("kitchen.yaml\""), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("\"success\":true"), std::string::npos) << out.text;
  for (const char* key : {"\"plan_time_ms\":", "\"approach_time_s\":", "\"path_clearance_m\":"})
    EXPECT_NE(out.text.find(key), std::string::npos) << key << " in " << out.text;
  // The approach took planning and simulated time before the hand-over, and kept the parameter
  // file's 2 cm from the kitchen (worlds/params/default.yaml, approach.world_clearance_m).
  EXPECT_GT(JsonNumber(out.text, "plan_time_ms"), 0.0);
  const double approach_s = JsonNumber(out.text, "approach_time_s");
  EXPECT_GT(approach_s, 0.0);
  EXPECT_GT(JsonNumber(out.text, "path_clearance_m"), 0.02);
  EXPECT_NEAR(JsonNumber(out.text, "sim_time_s"), approach_s + JsonNumber(out.text, "time_s"), 1e-9);
  EXPECT_EQ(JsonNumber(out.text, "target"), 80 * M_PI / 180);  // worlds/kitchen.yaml: target_deg 80
  EXPECT_EQ(JsonField(out.text, "opening_unit"), "\"rad\"");
  // On the handle from the start: no approach to report.
  const Output grasped = Ajar("run --start grasped --json");
  ASSERT_EQ(grasped.exit_code, 0) << grasped.text;
  EXPECT_EQ(grasped.text.find("\"plan_time_ms\""), std::string::npos) << grasped.text;
}

TEST(CliTest, AStartFromHomeNeedsAHome) {
  const std::filesystem::path dir = ScratchDir("no_home");
  const Output no_home =
      Ajar("run --world " + ajar::test_support::WriteWorldWithoutHome(World(), dir) + " --mechanism sash");
  EXPECT_EQ(no_home.exit_code, 2) << no_home.text;
  EXPECT_NE(no_home.text.find("has no robot.home_deg; pass --start grasped"), std::string::npos)
      << no_home.text;
  const Output sideways = Ajar("run --start sideways");
  EXPECT_EQ(sideways.exit_code, 2) << sideways.text;
  EXPECT_NE(sideways.text.find("--start: sideways not in {home,grasped}"), std::string::npos)
      << sideways.text;
}

TEST(CliTest, BadArgumentsGiveUsageAndExitCode2) {
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"run --bogus", "The following argument was not expected: --bogus"},
           {"run --controller magic", "--controller: magic not in {joint,follow,cartesian}"},
           {"", "A subcommand is required"},
           {"fly", "A subcommand is required"},
           {"run --world /nonexistent.yaml", "--world: File does not exist: /nonexistent.yaml"}}) {
    const Output out = Ajar(args);
    EXPECT_EQ(out.exit_code, 2) << "ajar " << args << ": " << out.text;
    EXPECT_NE(out.text.find(says), std::string::npos) << "ajar " << args << ": " << out.text;
    EXPECT_NE(out.text.find("Run with --help for more information."), std::string::npos)
        << "ajar " << args << ": " << out.text;
  }
  const Output out = Ajar("run --world " + World() + " --start grasped --mechanism oven");
  EXPECT_EQ(out.exit_code, 2) << out.text;
  EXPECT_NE(out.text.find("no mechanism 'oven'"), std::string::npos) << out.text;
}

TEST(CliTest, RandomMechanismRunsTheDrawnMechanismWithTheRobotAlone) {
  const Output out = Ajar("run --world " + World() + " --start grasped --random-mechanism 1 --json");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_EQ(out.text.front(), '{');
  EXPECT_NE(out.text.find("\"mechanism\":\"random_1\""), std::string::npos) << out.text;
  // Seed 1 draws a side door (a hinge: radians), which the joint law opens.
  EXPECT_EQ(JsonField(out.text, "success"), "true") << out.text;
  EXPECT_EQ(JsonField(out.text, "reason"), "\"target-reached\"") << out.text;
  EXPECT_EQ(JsonField(out.text, "opening_unit"), "\"rad\"") << out.text;
  EXPECT_GE(JsonNumber(out.text, "opening"), JsonNumber(out.text, "target")) << out.text;
  const Output human = Ajar("run --world " + World() + " --start grasped --random-mechanism 1");
  EXPECT_EQ(human.exit_code, 0) << human.text;
  const std::vector<std::string> lines = Lines(human.text);
  ASSERT_EQ(lines.size(), 5u) << human.text;
  EXPECT_EQ(lines[0], "random mechanism random_1: side-door, hinge left");
  EXPECT_EQ(lines[1], "SUCCESS: opened on 'random_1' with the joint controller (target-reached)");
  // A hinge's opening in degrees.
  EXPECT_EQ(lines[2].rfind(Format("  opening %.3f of %.3f deg in ",
                                  JsonNumber(out.text, "opening") * 180 / M_PI,
                                  JsonNumber(out.text, "target") * 180 / M_PI),
                           0),
            0u)
      << lines[2];
}

TEST(CliTest, DescribePrintsTheRangesAndAPastableMechanism) {
  const Output out = Ajar("run --world " + World() + " --start grasped --random-mechanism 12 --describe");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  for (const char* text : {"# Random mechanism ranges", "side_door: handle_radius_m [0.25, 0.6]",
                           "max_force_share 0.6", "# Seed 12: ", "\nmechanisms:\n  - name: random_12\n",
                           "    handle:\n      point_m: [", "    task: {"})
    EXPECT_NE(out.text.find(text), std::string::npos) << text << " in " << out.text;
  // The same seed prints the same text.
  EXPECT_EQ(Ajar("run --world " + World() + " --start grasped --random-mechanism 12 --describe").text, out.text);
  // Pasted under a robot it is a world file.
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "ajar_cli_random.yaml";
  std::ofstream(path) << "gravity_m_per_s2: [0, 0, -9.81]\ntime_step_s: 0.001\n"
                      << "params: " << ajar::sim::testing::SourcePath("worlds/params/default.yaml") << "\n"
                      << "robot:\n  model: lwr4\n  base_pose: {xyz_m: [0, 0, 0], rpy_deg: [0, 0, 0]}\n"
                      << "  seed_posture_deg: [0, 40, 0, 70, 0, -20, 0]\n"
                      << out.text;
  const Output list = Ajar("list --world " + path.string());
  EXPECT_EQ(list.exit_code, 0) << list.text;
  EXPECT_EQ(list.text.rfind("random_12 ", 0), 0u) << list.text;
  std::filesystem::remove(path);
}

// --random-ranges FILE draws from the user's ranges: a file with drawers only draws drawers, says so
// in --describe, and names itself in the trace for `ajar replay`; a bad file is exit 1 naming it.
TEST(CliTest, RandomRangesDrawFromTheUsersFile) {
  const std::filesystem::path dir = ScratchDir("random_ranges");
  std::ifstream in(ajar::sim::testing::SourcePath("worlds/random_mechanisms.yaml"));
  std::string ranges((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* kind : {"side_door", "flap_door", "sash", "crank"}) {
    const std::string field = std::string("weight_") + kind + ": ";
    const std::size_t at = ranges.find(field) + field.size();
    ranges.replace(at, ranges.find(' ', at) - at, "0");
  }
  const std::string file = (dir / "drawers.yaml").string();
  std::ofstream(file) << ranges;
  const std::string run = "run --world " + World() + " --start grasped --random-mechanism 12 ";
  const Output shipped = Ajar(run + "--describe");
  EXPECT_TRUE(ajar::test_support::Contains(shipped.text, "# Seed 12: side-door"));
  const Output drawers = Ajar(run + "--random-ranges " + file + " --describe");
  ASSERT_EQ(drawers.exit_code, 0) << drawers.text;
  EXPECT_TRUE(ajar::test_support::Contains(drawers.text, "kind weights: side_door 0, flap_door 0, drawer 0.25, sash 0, crank 0;"));
  EXPECT_TRUE(ajar::test_support::Contains(drawers.text, "# Seed 12: drawer, pulled horizontally"));
  const std::string trace = (dir / "trace.csv").string();
  const Output ran = Ajar(run + "--random-ranges " + file + " --trace " + trace);
  ASSERT_EQ(ran.exit_code, 0) << ran.text;
  std::ifstream trace_in(trace);
  const std::string trace_text((std::istreambuf_iterator<char>(trace_in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(ajar::test_support::Contains(trace_text, "# random_mechanism_seed: 12\n# random_ranges: " + file + "\n"));
  std::ofstream(file) << ajar::test_support::ReplaceFirst(ranges, "max_attempts: 200", "max_attempts: 0");
  const Output bad = Ajar(run + "--random-ranges " + file);
  EXPECT_EQ(bad.exit_code, 1) << bad.text;
  EXPECT_TRUE(ajar::test_support::Contains(bad.text, file + ":"));
  EXPECT_TRUE(ajar::test_support::Contains(bad.text, ": field 'checks.max_attempts': value 0 is out of range"));
  EXPECT_EQ(Ajar("run --world " + World() + " --random-ranges " + file).exit_code, 2);  // needs a seed
  std::filesystem::remove_all(dir);
}

TEST(CliTest, BadRandomMechanismArgumentsExit2) {
  const std::string seed = "ajar run: --random-mechanism: expected a seed of decimal digits in [0, "
                           "18446744073709551615], got ";
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"--random-mechanism abc", seed + "'abc'"},
           {"--random-mechanism -1", seed + "'-1'"},
           {"--random-mechanism 18446744073709551616", seed + "'18446744073709551616'"},
           {"--random-mechanism 1.5", seed + "'1.5'"},
           {"--random-mechanism 3 --mechanism sash", "--mechanism excludes --random-mechanism"},
           {"--describe", "--describe requires --random-mechanism"},
           {"--random-mechanism 3 --describe --json", "--json excludes --describe"}}) {
    const Output out = Ajar("run --world " + World() + " " + args);
    EXPECT_EQ(out.exit_code, 2) << "ajar run " << args << ": " << out.text;
    EXPECT_NE(out.text.find(says), std::string::npos) << "ajar run " << args << ": " << out.text;
  }
  const Output out = Ajar("run --world " + World() + " --start grasped --random-mechanism 12abc");
  EXPECT_NE(out.text.find("--random-mechanism: expected a seed of decimal digits"), std::string::npos)
      << out.text;
}

TEST(CliTest, BadWorldFileNamesFileAndFieldAndExits1) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "ajar_cli_bad.yaml";
  std::ofstream(path) << "gravity_m_per_s2: [0, 0, -9.81]\ntime_step_s: fast\n";
  const Output out = Ajar("run --world " + path.string());
  EXPECT_EQ(out.exit_code, 1) << out.text;
  EXPECT_NE(out.text.find(path.string() + ":2: field 'time_step_s'"), std::string::npos) << out.text;
  std::filesystem::remove(path);
}

// A CSV as `ajar plot quality` and `ajar tune-zone` write it: '# key: value' lines, a header row,
// then rows whose fields hold no comma (a quoted field loses its quotes).
struct Csv {
  std::map<std::string, std::string> meta;
  std::vector<std::string> columns;
  std::vector<std::map<std::string, std::string>> rows;
};

Csv ReadCsv(const std::filesystem::path& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  const auto fields = [](const std::string& text) {
    std::vector<std::string> out;
    std::stringstream stream(text);
    std::string field;
    while (std::getline(stream, field, ',')) {
      if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
        field = field.substr(1, field.size() - 2);
      out.push_back(field);
    }
    if (!text.empty() && text.back() == ',') out.emplace_back();
    return out;
  };
  while (std::getline(in, line)) {
    if (line.rfind("# ", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos)
        csv.meta[line.substr(2, colon - 2)] = line.substr(std::min(colon + 2, line.size()));
    } else if (csv.columns.empty()) {
      csv.columns = fields(line);
    } else {
      const std::vector<std::string> values = fields(line);
      std::map<std::string, std::string> row;
      for (std::size_t i = 0; i < csv.columns.size() && i < values.size(); ++i)
        row[csv.columns[i]] = values[i];
      csv.rows.push_back(row);
    }
  }
  return csv;
}

// matplotlib absent: the CSV is there, the figure cannot be. CI has it (scripts/install-deps.sh).
bool MatplotlibMissing(const Output& out) {
  return out.exit_code == 1 && out.text.find("matplotlib is missing") != std::string::npos;
}

TEST(CliTest, PlotQualityMapsFAroundTheStartGraspOfTheMobileRobot) {
  const std::filesystem::path dir = ScratchDir("plot_quality");
  const Output out = Ajar("plot quality --world " + ajar::sim::testing::MobileWorldPath() +
                          " --mechanism drawer --range 0.1 --resolution 0.02 --csv " +
                          (dir / "map.csv").string() + " --out " + (dir / "map.png").string());
  const Csv csv = ReadCsv(dir / "map.csv");
  const std::vector<std::string> columns{"dx_m", "dy_m", "x_m", "y_m", "reachable", "F",
                                         "min_limit_margin_deg", "q0_rad", "q1_rad", "q2_rad",
                                         "q3_rad", "q4_rad", "q5_rad"};
  EXPECT_EQ(csv.columns, columns) << out.text;
  ASSERT_EQ(csv.rows.size(), 11u * 11u) << out.text;  // -0.1 .. 0.1 m in 0.02 m steps, both axes
  EXPECT_EQ(csv.meta.at("mechanism"), "drawer");
  EXPECT_EQ(csv.meta.at("has_base"), "1");
  EXPECT_EQ(csv.meta.count("outline platform"), 1u);
  EXPECT_EQ(csv.meta.count("outline zone"), 1u);

  // The centre cell is the start grasp: F there is eq. (9) at the episode's own start.
  const ajar::config::WorldSpec world =
      ajar::config::LoadWorldFile(ajar::sim::testing::MobileWorldPath());
  const ajar::config::MechanismSpec& drawer = world.mechanisms[*world.FindMechanism("drawer")];
  const ajar::geometry::KinematicChain chain = ajar::robot::LoadRobotChain(world.robot);
  const auto start = ajar::robot::SolveStartGrasp(
      chain, world.robot, drawer.p_WH, ajar::robot::StartGraspSeed(chain, world.robot, drawer.p_WH));
  ASSERT_TRUE(start.has_value());
  const double F_start = ajar::controller::JointLimitQuality(start->q, chain.limits());
  const std::map<std::string, std::string>& centre = csv.rows[5 * 11 + 5];
  EXPECT_EQ(std::stod(centre.at("dx_m")), 0.0);
  EXPECT_EQ(std::stod(centre.at("dy_m")), 0.0);
  EXPECT_NEAR(std::stod(centre.at("x_m")), drawer.p_WH.x(), 1e-6);
  EXPECT_EQ(centre.at("reachable"), "1");
  EXPECT_NEAR(std::stod(centre.at("F")), F_start, 1e-8);
  EXPECT_NEAR(std::stod(csv.meta.at("F_start")), F_start, 1e-8);
  // Every cell of this small map is in reach, and F is eq. (9)'s range.
  for (const auto& row : csv.rows) {
    EXPECT_EQ(row.at("reachable"), "1") << row.at("dx_m") << " " << row.at("dy_m");
    EXPECT_LE(std::stod(row.at("F")), 0.0);
    EXPECT_GE(std::stod(row.at("F")), -0.125);
  }

  if (MatplotlibMissing(out)) GTEST_SKIP() << "matplotlib is missing: " << out.text;
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_TRUE(IsPng(dir / "map.png"));
  std::filesystem::remove_all(dir);
}

TEST(CliTest, PlotQualityMapsTheStationaryArmWithoutABase) {
  const std::filesystem::path dir = ScratchDir("plot_quality_lwr");
  const Output out = Ajar("plot quality --world " + ajar::sim::testing::KitchenWorldPath() +
                          " --range 0.04 --out " + (dir / "lwr.png").string());
  const Csv csv = ReadCsv(dir / "lwr.csv");  // next to --out without --csv
  EXPECT_EQ(csv.meta.at("mechanism"), "cupboard_left") << out.text;
  EXPECT_EQ(csv.meta.at("has_base"), "0");
  EXPECT_EQ(csv.meta.count("outline zone"), 0u);
  EXPECT_EQ(csv.rows.size(), 25u);
  EXPECT_EQ(csv.columns.back(), "q6_rad");  // seven joints
  if (MatplotlibMissing(out)) GTEST_SKIP() << "matplotlib is missing: " << out.text;
  EXPECT_EQ(out.exit_code, 0) << out.text;
  EXPECT_TRUE(IsPng(dir / "lwr.png"));
  std::filesystem::remove_all(dir);
}

TEST(CliTest, PlotQualityWithoutPythonSaysSoAndExits1AfterWritingTheCsv) {
  const std::filesystem::path dir = ScratchDir("plot_quality_nopython");
  const Output out = Ajar("plot quality --range 0.02 --out " + (dir / "q.png").string(),
                          "AJAR_PYTHON=/nonexistent/python3");
  EXPECT_EQ(out.exit_code, 1) << out.text;
  EXPECT_NE(out.text.find("cannot run the Python interpreter '/nonexistent/python3'"),
            std::string::npos) << out.text;
  EXPECT_NE(out.text.find("python3-matplotlib"), std::string::npos) << out.text;
  EXPECT_TRUE(std::filesystem::exists(dir / "q.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "q.png"));
  std::filesystem::remove_all(dir);
}

TEST(CliTest, BadPlotQualityArgumentsExit2NamingTheFlag) {
  const std::string mobile = " --world " + ajar::sim::testing::MobileWorldPath();
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"plot", "subcommand"},
           {"plot quality --range -1", "--range: expected a half-width in (0, 2] m, got -1"},
           {"plot quality --range nan", "--range"},
           {"plot quality --resolution 0", "--resolution: expected a spacing"},
           {"plot quality --resolution 0.5", "--resolution"},
           {"plot quality --resolution 0.001", "more than 100 cells"},
           {"plot quality --range abc", "--range"},
           {"plot quality" + mobile + " --mechanism oven", "no mechanism 'oven'"}}) {
    const Output out = Ajar(args);
    EXPECT_EQ(out.exit_code, 2) << "ajar " << args << ": " << out.text;
    EXPECT_NE(out.text.find(says), std::string::npos) << "ajar " << args << ": " << out.text;
  }
}

TEST(CliTest, TuneZoneWritesOneRowPerSettingThatAgreesWithRun) {
  const std::filesystem::path dir = ScratchDir("tune_zone");
  const Output out = Ajar("tune-zone --world " + ajar::sim::testing::MobileWorldPath() +
                          " --mechanisms drawer --margins 0.1 --gains 0.3,0 --jobs 2 --quiet "
                          "--out-dir " + dir.string());
  const Csv csv = ReadCsv(dir / "tune_zone.csv");
  EXPECT_EQ(csv.meta.at("axes"), "mobile.zone.margin_m,mobile.base.repulsion.gain_m_per_s");
  const std::vector<std::string> columns{
      "setting", "mobile.zone.margin_m", "mobile.base.repulsion.gain_m_per_s", "episodes",
      "measured", "successes", "success_rate", "success_low", "success_high", "entered",
      "entered_share", "entered_low", "entered_high", "median_depth_m", "worst_depth_m",
      "p5_arm_base_distance_m", "min_arm_base_distance_m", "median_base_travel_m",
      "median_time_to_open_s", "p5_joint_margin_deg", "min_joint_margin_deg",
      "median_peak_force_N", "max_peak_force_N", "pareto", "qualifies", "recommended",
      "failures"};
  EXPECT_EQ(csv.columns, columns) << out.text;
  ASSERT_EQ(csv.rows.size(), 2u) << out.text;
  // In setting order: the gains as given.
  EXPECT_EQ(csv.rows[0].at("mobile.base.repulsion.gain_m_per_s"), "0.3");
  EXPECT_EQ(csv.rows[1].at("mobile.base.repulsion.gain_m_per_s"), "0");
  for (const auto& row : csv.rows) {
    EXPECT_EQ(row.at("mobile.zone.margin_m"), "0.1");
    EXPECT_EQ(row.at("episodes"), "1");
  }
  EXPECT_TRUE(out.text.find("Recommended: ") != std::string::npos ||
              out.text.find("No setting qualifies") != std::string::npos)
      << out.text;

  // margin 0.1 m and gain 0.3 m/s are the shipped parameters: `ajar run` is the same episode.
  const Output run = Ajar("run --world " + ajar::sim::testing::MobileWorldPath() +
                          " --start grasped --mechanism drawer --json");
  ASSERT_EQ(run.exit_code, 0) << run.text;
  const std::map<std::string, std::string>& shipped = csv.rows[0];
  EXPECT_EQ(shipped.at("successes"), JsonField(run.text, "success") == "true" ? "1" : "0");
  if (JsonField(run.text, "success") == "true") {
    EXPECT_NEAR(std::stod(shipped.at("median_time_to_open_s")),
                std::stod(JsonField(run.text, "time_s")), 1e-6);
  }
  EXPECT_NEAR(std::stod(shipped.at("min_arm_base_distance_m")),
              std::stod(JsonField(run.text, "min_arm_base_distance_m")), 1e-6);
  EXPECT_NEAR(std::stod(shipped.at("median_base_travel_m")),
              std::stod(JsonField(run.text, "base_travel_m")), 1e-6);
  // The sweep's lines are `ajar bench`'s, of the suite it wrote beside them.
  EXPECT_TRUE(std::filesystem::exists(dir / "tune_zone.suite.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir / "tune_zone.jsonl.inputs.json"));

  if (MatplotlibMissing(out)) GTEST_SKIP() << "matplotlib is missing: " << out.text;
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_TRUE(IsPng(dir / "tune_zone.png"));
  std::filesystem::remove_all(dir);
}

// A suite of random mechanisms: the held-out check runs the recommendation on the seeds after the
// training ones; the shards' lines summarized with --lines give the unsharded run's table.
TEST(CliTest, TuneZoneOverASuiteChecksItsRecommendationOnHeldOutSeedsAndShards) {
  const std::filesystem::path dir = ScratchDir("tune_zone_suite");
  const std::string suite = (dir / "s.yaml").string();
  std::ofstream(suite) << "name: s\ngroups:\n  - name: close\n    world: "
                       << ajar::sim::testing::MobileWorldPath()
                       << "\n    random_mechanisms: {first_seed: 0, count: 2}\n"
                          "    random_ranges: "
                       << ajar::sim::testing::SourcePath("worlds/random_mechanisms_mobile.yaml")
                       << "\n    seeds: 1\n";
  const std::string common = "tune-zone --suite " + suite +
                             " --margins 0.05 --gains 0.1,0.6 --min-success 0 --max-entered 1 "
                             "--min-clearance 0 --min-joint-margin -90 --jobs 2 --quiet";
  const Output out = Ajar(common + " --held-out 2 --out-dir " + (dir / "one").string());
  EXPECT_NE(out.text.find("Recommended: "), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("held out (random)"), std::string::npos) << out.text;
  const Csv check = ReadCsv(dir / "one" / "tune_zone_check.csv");
  ASSERT_EQ(check.rows.size(), 3u) << out.text;
  EXPECT_EQ(check.rows[0].at("set"), "training (all)");
  EXPECT_EQ(check.rows[2].at("set"), "held out (random)");
  EXPECT_EQ(check.rows[2].at("episodes"), "2");
  // The held-out mechanisms are seeds 2 and 3, neither of the training's.
  std::ifstream held((dir / "one" / "tune_zone_held_out.jsonl").string());
  std::string line, names;
  while (std::getline(held, line)) names += JsonField(line, "mechanism") + " ";
  EXPECT_NE(names.find("random_2"), std::string::npos) << names;
  EXPECT_NE(names.find("random_3"), std::string::npos) << names;
  EXPECT_EQ(names.find("random_0"), std::string::npos) << names;

  const std::string shards = (dir / "shards").string();
  for (const char* shard : {"0/2", "1/2"}) {
    const Output part = Ajar(common + " --shard " + shard + " --out-dir " + shards);
    ASSERT_EQ(part.exit_code, 0) << part.text;
  }
  const Output joined = Ajar(common + " --held-out 0 --out-dir " + shards + " --lines " + shards +
                             "/tune_zone.shard-0-of-2.jsonl --lines " + shards +
                             "/tune_zone.shard-1-of-2.jsonl");
  const Csv a = ReadCsv(dir / "one" / "tune_zone.csv");
  const Csv b = ReadCsv(dir / "shards" / "tune_zone.csv");
  ASSERT_EQ(a.rows.size(), 2u) << out.text;
  ASSERT_EQ(b.rows.size(), 2u) << joined.text;
  EXPECT_EQ(a.columns, b.columns);
  for (std::size_t i = 0; i < 2; ++i)
    for (const std::string& column : a.columns)
      EXPECT_EQ(a.rows[i].at(column), b.rows[i].at(column)) << column;
  // Lines of another suite are refused.
  const Output other = Ajar("tune-zone --suite " + suite + " --margins 0.1 --gains 0.1,0.6 "
                            "--out-dir " + shards + " --lines " + shards +
                            "/tune_zone.shard-0-of-2.jsonl");
  EXPECT_EQ(other.exit_code, 2) << other.text;
  EXPECT_NE(other.text.find("another suite"), std::string::npos) << other.text;
  std::filesystem::remove_all(dir);
}

TEST(CliTest, BadTuneZoneArgumentsExit2NamingTheFlagAndValue) {
  const std::filesystem::path dir = ScratchDir("tune_zone_bad");
  const std::string mobile = "tune-zone --out-dir " + dir.string() + " --world " +
                             ajar::sim::testing::MobileWorldPath();
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {mobile + " --margins -0.1", "--margins: expected a comma-separated list of numbers "
                                        "in [0, 2] m, got '-0.1'"},
           {mobile + " --margins ''", "--margins: expected a comma-separated list of numbers in "
                                      "[0, 2] m, got an empty list"},
           {mobile + " --margins 0.1,,0.2", "--margins"},
           {mobile + " --margins 0.1,0.1", "--margins: '0.1' appears twice"},
           {mobile + " --gains abc", "--gains: expected a comma-separated list of numbers in [0, "
                                     "10] m/s, got 'abc'"},
           {mobile + " --gains nan", "got 'nan'"},
           {mobile + " --gains 0.3,inf", "got 'inf'"},
           {mobile + " --min-clearance -1", "--min-clearance"},
           {mobile + " --min-joint-margin nan", "--min-joint-margin: expected a finite angle"},
           {mobile + " --jobs 0", "--jobs"},
           {mobile + " --mechanisms drawer,oven", "--mechanisms: world "},
           {mobile + " --mechanisms drawer,", "--mechanisms: expected a comma-separated list of "
                                              "names, got an empty entry"},
           {mobile + " --vary mobile.zone.margin_m", "--vary: expected PATH=v1,v2"},
           {mobile + " --margins 0.1 --vary mobile.zone.margin_m=0.1",
            "mobile.zone.margin_m is varied twice"},
           {mobile + " --shard 2/2", "--shard"},
           {"tune-zone --out-dir " + dir.string() + " --world " +
                ajar::sim::testing::KitchenWorldPath(),
            "has no mobile base"}}) {
    const Output out = Ajar(args);
    EXPECT_EQ(out.exit_code, 2) << "ajar " << args << ": " << out.text;
    EXPECT_NE(out.text.find(says), std::string::npos) << "ajar " << args << ": " << out.text;
  }
  std::filesystem::remove_all(dir);
}

// `ajar run --trace` then `ajar plot trace`: the trace says what it is of, the four figures.
TEST(CliTest, PlotTraceDrawsTheFourFiguresOfARunsTrace) {
  const std::filesystem::path dir = ScratchDir("plot_trace");
  const std::string trace = (dir / "sash.csv").string();
  const Output run = Ajar("run --world " + World() + " --start grasped --mechanism sash --trace " + trace);
  ASSERT_EQ(run.exit_code, 0) << run.text;
  const Csv csv = ReadCsv(trace);
  EXPECT_EQ(csv.meta.at("mechanism"), "sash");
  EXPECT_EQ(csv.meta.at("opening_unit"), "m");  // a sash slides
  EXPECT_EQ(csv.meta.at("controller"), "joint");
  EXPECT_EQ(std::stod(csv.meta.at("target")), 0.25);
  EXPECT_EQ(std::stod(csv.meta.at("force_limit_N")), 60.0);  // worlds/params/default.yaml
  EXPECT_EQ(csv.meta.at("has_base"), "0");
  EXPECT_TRUE(std::filesystem::path(csv.meta.at("world")).is_absolute()) << csv.meta.at("world");
  EXPECT_EQ(std::filesystem::path(csv.meta.at("params")).filename(), "default.yaml");
  // The footer: how it ended.
  EXPECT_EQ(csv.meta.at("success"), "1");
  EXPECT_EQ(csv.meta.at("reason"), "target-reached");
  EXPECT_GT(std::stod(csv.meta.at("time_s")), 0.0);
  EXPECT_EQ(csv.columns.front(), "time_s");
  EXPECT_EQ(csv.columns.back(), "estimate_valid");
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_EQ(csv.rows.back().at("estimate_valid"), "1");  // moving when it reached the target

  const Output out = Ajar("plot trace " + trace + " --out-dir " + (dir / "figures").string() +
                          " --prefix s");
  if (MatplotlibMissing(out)) GTEST_SKIP() << "matplotlib is missing: " << out.text;
  ASSERT_EQ(out.exit_code, 0) << out.text;
  for (const char* figure : {"opening", "force", "estimate", "top_view"})
    EXPECT_TRUE(IsPng(dir / "figures" / (std::string("s_") + figure + ".png"))) << figure;
  // Without --out-dir and --prefix: next to the trace, named after it.
  const Output beside = Ajar("plot trace " + trace);
  ASSERT_EQ(beside.exit_code, 0) << beside.text;
  EXPECT_TRUE(IsPng(dir / "sash_top_view.png")) << beside.text;
  std::filesystem::remove_all(dir);
}

// `ajar run --trace` then `ajar replay`: one HTML page with the data and the viewer inline; misuse
// is exit 2 (a missing trace too: it is named on the command line), a file that is not a trace 1.
// The page in a browser: tests/replay/replay_e2e.test.mjs.
TEST(CliTest, ReplayWritesOnePageAndRejectsMisuse) {
  const std::filesystem::path dir = ScratchDir("replay");
  const std::string trace = (dir / "drawer.csv").string();
  const Output run = Ajar("run --world " + World() + " --mechanism drawer --trace " + trace);
  ASSERT_EQ(run.exit_code, 0) << run.text;
  const std::string html = (dir / "drawer.html").string();
  const Output out = Ajar("replay " + trace + " --out " + html);
  if (out.exit_code == 1 && out.text.find("viewer bundle") != std::string::npos)
    GTEST_SKIP() << "the viewer was not built: " << out.text;
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_EQ(out.text.rfind("wrote " + html, 0), 0u) << out.text;
  std::ifstream in(html);
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("<script type=\"application/json\" id=\"ajar-replay-data\">{"), std::string::npos);
  EXPECT_NE(page.find("\"reason\":\"target-reached\""), std::string::npos);
  // Nothing to fetch: it opens offline.
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);

  const std::string not_trace = (dir / "not_trace.csv").string();
  std::ofstream(not_trace) << "time_s,opening\n0.001,0\n";
  for (const auto& [args, code, says] : std::vector<std::tuple<std::string, int, std::string>>{
           {"replay /nonexistent/trace.csv --out " + html, 2, "/nonexistent/trace.csv"},
           {"replay --out " + html, 2, "trace is required"},
           {"replay " + trace, 2, "--out is required"},
           {"replay " + trace + " --out " + html + " --rate 0", 2, "--rate: expected a rate in (0, 1000] Hz, got 0"},
           {"replay " + not_trace + " --out " + html, 1, "lacks the '# world: ...' line"},
           {"replay " + trace + " --out /nonexistent/dir/x.html", 1, "--out: cannot write"}}) {
    const Output bad = Ajar(args);
    EXPECT_EQ(bad.exit_code, code) << "ajar " << args << ": " << bad.text;
    EXPECT_NE(bad.text.find(says), std::string::npos) << "ajar " << args << ": " << bad.text;
  }
  std::filesystem::remove_all(dir);
}

TEST(CliTest, PlotTraceRejectsWhatIsNotATraceNamingIt) {
  const std::filesystem::path dir = ScratchDir("plot_trace_bad");
  const std::string not_trace = (dir / "not_trace.csv").string();
  std::ofstream(not_trace) << "# opening_unit: m\ntime_s,opening,x\n0.001,0,1\n";
  // Every column the figures need, but no row.
  const std::string header_only = (dir / "header_only.csv").string();
  std::string columns = "time_s,opening";
  for (const char* vector : {"f_WH_N", "tangent_W", "p_WH_m", "d_hat_W", "explore_W"})
    for (const char* axis : {"_x", "_y", "_z"}) columns += std::string(",") + vector + axis;
  std::ofstream(header_only) << "# opening_unit: m\n" << columns << ",base_x_m,base_y_m\n";
  for (const auto& [args, code, says] : std::vector<std::tuple<std::string, int, std::string>>{
           {"plot trace /nonexistent/trace.csv", 1, "/nonexistent/trace.csv: no such file"},
           {"plot trace " + not_trace, 1,
            "not a trace of `ajar run --trace` (ajar/sim/trace_writer.h): it lacks the columns "
            "f_WH_N_x, f_WH_N_y"},
           {"plot trace " + header_only, 1, "has no rows"},
           {"plot trace", 2, "trace is required"},
           {"plot trace " + not_trace + " --bogus", 2, "--bogus"},
           {"plot trace " + not_trace + " --prefix a/b", 2, "--prefix: expected a file-name"}}) {
    const Output out = Ajar(args);
    EXPECT_EQ(out.exit_code, code) << "ajar " << args << ": " << out.text;
    EXPECT_NE(out.text.find(says), std::string::npos) << "ajar " << args << ": " << out.text;
  }
  std::filesystem::remove_all(dir);
}

// The dead-band on the 5 kg sash under realistic noise: with it the estimate is held until the
// sash moves, without it the estimate follows the noise (always "valid") and the sash stays shut.
TEST(CliTest, PlotDeadbandRunsWithAndWithoutTheDeadbandAndReplaysTheEstimator) {
  const std::filesystem::path dir = ScratchDir("plot_deadband");
  const Output out = Ajar("plot deadband --world " + World() + " --mechanism sash --out " +
                          (dir / "db.png").string());
  const Csv csv = ReadCsv(dir / "db.csv");
  ASSERT_EQ(csv.meta.count("run deadband"), 1u) << out.text;
  EXPECT_EQ(csv.meta.at("deadband_m_per_s"), "0.003");
  EXPECT_NE(csv.meta.at("faults").find("realistic.yaml"), std::string::npos);
  const auto run_field = [&](const std::string& run, const std::string& key) {
    std::stringstream items(csv.meta.at("run " + run));
    std::string item;
    while (items >> item)
      if (item.rfind(key + "=", 0) == 0) return item.substr(key.size() + 1);
    return std::string();
  };
  std::map<std::string, long> rows, valid;
  const double deadband_m_per_s = 0.003;
  for (const auto& row : csv.rows) {
    const std::string& run = row.at("run");
    ++rows[run];
    valid[run] += row.at("estimate_valid") == "1";
    // The replayed estimator is the controller's, on every step.
    EXPECT_EQ(row.at("replay_agrees"), "1") << run << " at " << row.at("time_s");
    // Its filtered speed decides validity against the dead-band (away from the rounding).
    const double speed = std::stod(row.at("speed_m_per_s"));
    if (run == "deadband" && std::abs(speed - deadband_m_per_s) > 1e-6) {
      EXPECT_EQ(row.at("estimate_valid") == "1", speed > deadband_m_per_s) << row.at("time_s");
    }
  }
  for (const std::string run : {"deadband", "no_deadband"}) {
    EXPECT_EQ(std::stol(run_field(run, "steps")), rows[run]) << run;
    EXPECT_EQ(std::stol(run_field(run, "valid_steps")), valid[run]) << run;
    EXPECT_EQ(std::stol(run_field(run, "replay_agreement")), rows[run]) << run;
  }
  EXPECT_EQ(valid["no_deadband"], rows["no_deadband"]);  // noise is never exactly zero
  EXPECT_GE(valid["no_deadband"], valid["deadband"]);
  EXPECT_LT(valid["deadband"], rows["deadband"]);  // at rest at the start, the estimate is held
  EXPECT_EQ(run_field("deadband", "success"), "1");
  // Without it the sash stays shut: the robot gives up, or the time runs out.
  EXPECT_EQ(run_field("no_deadband", "success"), "0");
  EXPECT_NE(run_field("no_deadband", "reason"), "target-reached");
  EXPECT_NE(out.text.find("equals the controller's on " + std::to_string(rows["deadband"]) +
                          " of " + std::to_string(rows["deadband"]) + " steps"),
            std::string::npos) << out.text;
  if (MatplotlibMissing(out)) GTEST_SKIP() << "matplotlib is missing: " << out.text;
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_TRUE(IsPng(dir / "db.png"));
  std::filesystem::remove_all(dir);
}

TEST(CliTest, BadPlotDeadbandArgumentsExit2NamingTheFlag) {
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"plot deadband --world " + World() + " --mechanism oven", "no mechanism 'oven'"},
           {"plot deadband --faults /nonexistent.yaml", "--faults"},
           {"plot deadband --seed abc", "--seed"}}) {
    const Output out = Ajar(args);
    EXPECT_EQ(out.exit_code, 2) << "ajar " << args << ": " << out.text;
    EXPECT_NE(out.text.find(says), std::string::npos) << "ajar " << args << ": " << out.text;
  }
}

}  // namespace
