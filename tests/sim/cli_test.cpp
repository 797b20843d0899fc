// The `ajar` program as a user meets it: exit codes, JSON output, messages.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include "test_worlds.h"

namespace {

struct Output {
  int exit_code = -1;
  std::string text;  // stdout and stderr
};

Output Ajar(const std::string& args) {
  const std::string command = std::string(AJAR_BINARY) + " " + args + " 2>&1";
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

TEST(CliTest, RunJsonPrintsOneObjectWithTheOutcome) {
  const Output out = Ajar("run --world " + World() + " --mechanism sash --json");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_EQ(out.text.front(), '{');
  EXPECT_EQ(std::count(out.text.begin(), out.text.end(), '\n'), 1);
  for (const char* key : {"\"success\":true", "\"reason\":\"target-reached\"", "\"opening\":",
                          "\"target\":0.25", "\"time_s\":", "\"peak_force_N\":",
                          "\"perp_force_ratio\":", "\"max_estimate_error_deg\":", "\"sim_time_s\":",
                          "\"wall_time_s\":", "\"controller\":\"joint\"", "\"mechanism\":\"sash\""})
    EXPECT_NE(out.text.find(key), std::string::npos) << key << " in " << out.text;
}

TEST(CliTest, AFailedEpisodeIsAResultNotAnError) {
  const Output out = Ajar("run --world " + World() + " --mechanism sash --controller follow --json");
  EXPECT_EQ(out.exit_code, 0) << out.text;
  EXPECT_NE(out.text.find("\"success\":false"), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("\"reason\":\"time-limit\""), std::string::npos) << out.text;
}

TEST(CliTest, HumanSummarySaysWhatHappened) {
  const Output out = Ajar("run --world " + World() + " --mechanism drawer");
  EXPECT_EQ(out.exit_code, 0) << out.text;
  EXPECT_NE(out.text.find("SUCCESS"), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("drawer"), std::string::npos) << out.text;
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

TEST(CliTest, RunDefaultsToTheKitchensFirstMechanism) {
  const Output out = Ajar("run --json");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_NE(out.text.find("\"mechanism\":\"cupboard_left\""), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("kitchen.yaml\""), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("\"success\":true"), std::string::npos) << out.text;
}

TEST(CliTest, BadArgumentsGiveUsageAndExitCode2) {
  for (const std::string args : {"run --bogus", "run --controller magic", "", "fly",
                                 "run --world /nonexistent.yaml"}) {
    const Output out = Ajar(args);
    EXPECT_EQ(out.exit_code, 2) << "ajar " << args << ": " << out.text;
    EXPECT_FALSE(out.text.empty()) << args;
  }
  const Output out = Ajar("run --world " + World() + " --mechanism oven");
  EXPECT_EQ(out.exit_code, 2) << out.text;
  EXPECT_NE(out.text.find("no mechanism 'oven'"), std::string::npos) << out.text;
}

TEST(CliTest, RandomMechanismRunsTheDrawnMechanismWithTheRobotAlone) {
  const Output out = Ajar("run --world " + World() + " --random-mechanism 1 --json");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_EQ(out.text.front(), '{');
  EXPECT_NE(out.text.find("\"mechanism\":\"random_1\""), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("\"success\":"), std::string::npos) << out.text;
  const Output human = Ajar("run --world " + World() + " --random-mechanism 1");
  EXPECT_EQ(human.exit_code, 0) << human.text;
  EXPECT_EQ(human.text.rfind("random mechanism random_1: ", 0), 0u) << human.text;
}

TEST(CliTest, DescribePrintsTheRangesAndAPastableMechanism) {
  const Output out = Ajar("run --world " + World() + " --random-mechanism 12 --describe");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  for (const char* text : {"# Random mechanism ranges", "side_door: handle_radius_m [0.25, 0.6]",
                           "max_force_share 0.6", "# Seed 12: ", "\nmechanisms:\n  - name: random_12\n",
                           "    handle:\n      point_m: [", "    task: {"})
    EXPECT_NE(out.text.find(text), std::string::npos) << text << " in " << out.text;
  // The same seed prints the same text.
  EXPECT_EQ(Ajar("run --world " + World() + " --random-mechanism 12 --describe").text, out.text);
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

TEST(CliTest, BadRandomMechanismArgumentsExit2) {
  for (const std::string args : {"--random-mechanism abc", "--random-mechanism -1",
                                 "--random-mechanism 18446744073709551616", "--random-mechanism 1.5",
                                 "--random-mechanism 3 --mechanism sash", "--describe",
                                 "--random-mechanism 3 --describe --json"}) {
    const Output out = Ajar("run --world " + World() + " " + args);
    EXPECT_EQ(out.exit_code, 2) << "ajar run " << args << ": " << out.text;
    EXPECT_FALSE(out.text.empty()) << args;
  }
  const Output out = Ajar("run --world " + World() + " --random-mechanism 12abc");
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

}  // namespace
