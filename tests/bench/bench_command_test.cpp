// `ajar bench` and `ajar summary` as a user meets them: exit codes, messages, the table.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <map>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <csignal>
#include <random>
#include <set>
#include <sstream>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "ajar/robot/controller_plugin.h"
#include "suite_files.h"
#include "summary.h"
#include "test_text.h"

namespace ajar::bench {
namespace {

using test_support::Contains;
using testing::ReadFile;
using testing::TestDir;
using testing::WriteFile;

struct Output {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs `ajar <args>` in `dir` with `env` ("NAME=value ..." or "") before it.
Output Ajar(const std::filesystem::path& dir, const std::string& args, const std::string& env = "") {
  const std::string err_path = (dir / "stderr.txt").string();
  const std::string command = "cd '" + dir.string() + "' && " + env + " " + AJAR_BINARY + " " + args +
                              " 2>'" + err_path + "'";
  Output result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) result.out += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = ReadFile(err_path);
  return result;
}

// A user's controller from a shared library (--controller-plugin): every episode runs it, and a
// plugin that sends NaN, or cannot be used at all, fails each episode with its reason while the
// sweep goes on (the reason also on stderr for the one that cannot be used).
TEST(BenchCliTest, AControllerPluginRunsEveryEpisodeAndABadOneNeverCrashesTheSweep) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "tiny.yaml", testing::TinySuite());
  const Output hold = Ajar(dir, "bench tiny.yaml --quiet --out hold.jsonl --controller-plugin " +
                                    std::string(AJAR_TEST_PLUGIN_HOLD));
  EXPECT_EQ(hold.exit_code, 0) << hold.err;
  const Output nan = Ajar(dir, "bench tiny.yaml --quiet --out nan.jsonl --controller-plugin " +
                                   std::string(AJAR_TEST_PLUGIN_NAN));
  EXPECT_EQ(nan.exit_code, 0) << nan.err;
  std::istringstream lines(ReadFile((dir / "nan.jsonl").string()));
  int count = 0;
  for (std::string line; std::getline(lines, line); ++count) {
    const nlohmann::json record = nlohmann::json::parse(line);
    EXPECT_EQ(record["controller"], "hold");
    EXPECT_EQ(record["reason"], "controller-error: non-finite joint command");
  }
  EXPECT_EQ(count, 4);
  EXPECT_EQ(Ajar(dir, "bench tiny.yaml --quiet --out joint.jsonl").exit_code, 0);
  const auto first_record = [&dir](const char* file) {
    const std::string text = ReadFile((dir / file).string());
    return nlohmann::json::parse(text.substr(0, text.find('\n')));
  };
  EXPECT_EQ(first_record("hold.jsonl")["reason"], "time-limit");
  EXPECT_NE(first_record("hold.jsonl")["suite_hash"], first_record("joint.jsonl")["suite_hash"])
      << "--resume must not mix a plugin's episodes with the law's";

  for (const auto& [file, reason] :
       {std::pair<std::string, std::string>{"abi.jsonl", "built for controller plugin ABI version " +
                                           std::to_string(robot::kControllerPluginAbiVersion + 1)},
        std::pair<std::string, std::string>{"no_entry.jsonl", "has no entry point ajar_controller_plugin_v1"}}) {
    const std::string plugin =
        file == "abi.jsonl" ? AJAR_TEST_PLUGIN_WRONG_ABI : AJAR_TEST_PLUGIN_NO_ENTRY_POINT;
    const Output bad = Ajar(dir, "bench tiny.yaml --quiet --out " + file + " --controller-plugin " + plugin);
    EXPECT_EQ(bad.exit_code, 0) << bad.err;
    EXPECT_TRUE(Contains(bad.err, reason)) << bad.err;
    EXPECT_TRUE(Contains(bad.err, "every episode ends controller-error")) << bad.err;
    std::istringstream bad_lines(ReadFile((dir / file).string()));
    int bad_count = 0;
    for (std::string line; std::getline(bad_lines, line); ++bad_count) {
      const nlohmann::json record = nlohmann::json::parse(line);
      EXPECT_FALSE(record["success"].get<bool>());
      const std::string why = record["reason"].get<std::string>();
      EXPECT_EQ(why.rfind("controller-error: make threw: controller plugin '" + plugin + "': ", 0), 0u) << why;
      EXPECT_TRUE(Contains(why, reason));
    }
    EXPECT_EQ(bad_count, 4) << file;
  }
}

TEST(BenchCliTest, AControllerPluginNeedsOneControllerPerGroup) {
  const std::filesystem::path dir = TestDir();
  std::string two = testing::TinySuite();
  two.replace(two.find("controllers: [joint]"), 20, "controllers: [joint, follow]");
  WriteFile(dir / "two.yaml", two);
  const Output out = Ajar(dir, "bench two.yaml --quiet --controller-plugin " +
                                   std::string(AJAR_TEST_PLUGIN_HOLD));
  EXPECT_EQ(out.exit_code, 1);
  EXPECT_TRUE(Contains(out.err, "group 'sash' lists 2 controllers; a controller plugin replaces them"))
      << out.err;
}

TEST(BenchCliTest, MisuseIsExitTwoWithTheFlagNamed) {
  const std::filesystem::path dir = TestDir();
  const std::string suite = WriteFile(dir / "tiny.yaml", testing::TinySuite());
  for (const char* shard : {"3/2", "a/b", "-1/2", "1/0", "2"}) {
    const Output out = Ajar(dir, "bench tiny.yaml --shard " + std::string(shard));
    EXPECT_EQ(out.exit_code, 2) << shard;
    EXPECT_TRUE(Contains(out.err, "--shard")) << shard;
  }
  for (const char* args : {"bench tiny.yaml --jobs 0", "bench tiny.yaml --jobs many", "bench missing.yaml",
                           "bench tiny.yaml --speedup --resume", "summary", "summary missing.jsonl",
                           "bench tiny.yaml --colour"})
    EXPECT_EQ(Ajar(dir, args).exit_code, 2) << args;
  EXPECT_FALSE(std::filesystem::exists(dir / "bench-tiny.jsonl")) << "nothing runs on misuse";
}

TEST(BenchCliTest, SlurmVariablesThatMakeNoShardAreMisuse) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "tiny.yaml", testing::TinySuite());
  const Output out = Ajar(dir, "bench tiny.yaml", "SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_COUNT=2");
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_TRUE(Contains(out.err, "SLURM_ARRAY_TASK_ID=5, SLURM_ARRAY_TASK_COUNT=2"));
}

TEST(BenchCliTest, ABadSuiteIsExitOneNamingFileLineAndField) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "bad.yaml", test_support::ReplaceFirst(testing::TinySuite(), "[joint]", "[cartesian]"));
  const Output out = Ajar(dir, "bench bad.yaml");
  EXPECT_EQ(out.exit_code, 1);
  EXPECT_TRUE(Contains(out.err, "bad.yaml:6: field 'groups[0].controllers[0]': controller 'cartesian'"));
}

TEST(BenchCliTest, ResumingAnotherSuitesFileIsRefused) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "tiny.yaml", testing::TinySuite());
  const std::string old = "{\"suite\":\"tiny\",\"suite_hash\":\"0123456789abcdef\",\"id\":0}\n";
  WriteFile(dir / "old.jsonl", old);
  const Output out = Ajar(dir, "bench tiny.yaml --out old.jsonl --resume --quiet");
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_TRUE(Contains(out.err, "old.jsonl:1: this file holds episodes of another suite"));
  EXPECT_EQ(ReadFile((dir / "old.jsonl").string()), old) << "the file is left as it was";
}

TEST(BenchCliTest, BenchPrintsTheTableThatSummaryPrintsOfItsFile) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "two.yaml", test_support::ReplaceFirst(testing::TinySuite(), "[200, 300]", "[200]"));
  const Output bench = Ajar(dir, "bench two.yaml --quiet --jobs 2");
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  EXPECT_EQ(bench.err, "");
  EXPECT_TRUE(Contains(bench.out, "suite tiny ("));
  EXPECT_TRUE(Contains(bench.out, ": 2 of 2 episodes"));
  EXPECT_TRUE(Contains(bench.out, "joint.kappa_d_N_per_s=200"));
  const Output summary = Ajar(dir, "summary bench-tiny.jsonl");
  EXPECT_EQ(summary.exit_code, 0);
  EXPECT_EQ(summary.out, bench.out);
  const Output json = Ajar(dir, "summary bench-tiny.jsonl --json");
  EXPECT_EQ(json.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(json.out)["rows"][0]["n"], 2);
}

// `ajar plot sweep` over a real sweep's file: the CSVs and a figure per group; a group it does not
// have is an input error, a file that is not there a misuse.
TEST(BenchCliTest, PlotSweepDrawsAFigurePerGroupOfTheSweepsFile) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "tiny.yaml", testing::TinySuite());
  ASSERT_EQ(Ajar(dir, "bench tiny.yaml --quiet --jobs 2").exit_code, 0);
  const Output plot = Ajar(dir, "plot sweep bench-tiny.jsonl --out-dir figures --prefix t");
  if (plot.exit_code == 1 && Contains(plot.err, "matplotlib is missing"))
    GTEST_SKIP() << "matplotlib is missing: " << plot.err;
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_TRUE(test_support::IsPng(dir / "figures" / "t_sash.png")) << plot.out;
  const std::string cells = ReadFile((dir / "figures" / "t_cells.csv").string());
  EXPECT_TRUE(Contains(cells, "# group sash: axes=joint.kappa_d_N_per_s; fixed=\n"));
  EXPECT_TRUE(Contains(cells, "\nsash,sash,sash,joint,joint.kappa_d_N_per_s,200,,,2,"));
  const std::string episodes = ReadFile((dir / "figures" / "t_episodes.csv").string());
  EXPECT_TRUE(Contains(episodes, "\n3,sash,sash,sash,joint,prismatic,"));

  const Output unknown = Ajar(dir, "plot sweep bench-tiny.jsonl --group door");
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_TRUE(Contains(unknown.err, "--group: no group 'door' in the sweep (it has sash)"));
  const Output missing = Ajar(dir, "plot sweep none.jsonl");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(Contains(missing.err, "none.jsonl")) << missing.err;
}

// Issue 7, "Sweep integrity": a sweep killed with SIGKILL at a random moment (seeded) and resumed
// ends with exactly one line per episode and the same summary as an uninterrupted run.
TEST(BenchCliTest, ASweepKilledAtRandomAndResumedEqualsAnUninterruptedOne) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "kill.yaml", test_support::ReplaceFirst(testing::TinySuite(), "seeds: 2", "seeds: 6"));
  const Output whole = Ajar(dir, "bench kill.yaml --quiet --jobs 2 --out whole.jsonl");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const int episodes = 12;  // 2 settings x 6 seeds
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> delay_ms(20, 600);
  int interrupted = 0;  // trials the kill caught mid-sweep (the test must bite)
  for (int trial = 0; trial < 3; ++trial) {
    SCOPED_TRACE(trial);
    const std::string out = "killed" + std::to_string(trial) + ".jsonl";
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      if (chdir(dir.c_str()) != 0) _exit(127);
      execl(AJAR_BINARY, AJAR_BINARY, "bench", "kill.yaml", "--quiet", "--jobs", "2", "--out",
            out.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    std::istringstream before(ReadFile((dir / out).string()));
    int lines_before = 0;
    for (std::string line; std::getline(before, line);) ++lines_before;
    if (lines_before < episodes) ++interrupted;
    const Output resumed = Ajar(dir, "bench kill.yaml --quiet --jobs 2 --resume --out " + out);
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    std::istringstream lines(ReadFile((dir / out).string()));
    std::set<int> ids;
    int count = 0;
    for (std::string line; std::getline(lines, line);) {
      ++count;
      ids.insert(nlohmann::json::parse(line)["id"].get<int>());
    }
    EXPECT_EQ(count, episodes);
    EXPECT_EQ(static_cast<int>(ids.size()), episodes);
    EXPECT_EQ(Ajar(dir, "summary " + out).out, Ajar(dir, "summary whole.jsonl").out);
  }
  EXPECT_GT(interrupted, 0);
}

// Runs each worst episode's command of `ajar summary FILE --json` (run in `dir`) with --json, and
// checks that it gives the line's episode again: its outcome and metrics, exactly. Returns how many
// distinct episodes it ran.
int RerunWorstEpisodes(const std::filesystem::path& dir, const std::string& file) {
  const Output summary = Ajar(dir, "summary " + file + " --json");
  EXPECT_EQ(summary.exit_code, 0) << summary.err;
  const nlohmann::json s = nlohmann::json::parse(summary.out);
  std::map<long, nlohmann::json> lines;
  for (const auto& r : ReadJsonLines((dir / file).string()).records)
    lines[r["id"].get<long>()] = nlohmann::json::parse(r.dump());
  std::set<long> done;
  for (const auto& list : s["worst"]) {
    for (const auto& w : list["episodes"]) {
      const long id = w["id"].get<long>();
      if (!done.insert(id).second) continue;
      const std::string command = w["command"].get<std::string>();
      SCOPED_TRACE("episode " + std::to_string(id) + ": " + command);
      EXPECT_EQ(w["note"], "");
      EXPECT_EQ(command.rfind(std::string(AJAR_BINARY) + " run ", 0), 0u);
      const std::string args = command.substr(std::string(AJAR_BINARY).size() + 1);
      const Output rerun = Ajar(dir, args + " --json");
      EXPECT_EQ(rerun.exit_code, 0) << rerun.err;
      if (rerun.exit_code != 0) continue;
      const nlohmann::json again = nlohmann::json::parse(rerun.out);
      const nlohmann::json& line = lines.at(id);
      for (const char* key : {"success", "reason", "opening", "time_s", "peak_force_N",
                              "perp_force_ratio", "max_estimate_error_deg", "handle_travel_m",
                              "steps"})
        EXPECT_EQ(again[key], line[key]) << key;
    }
  }
  return static_cast<int>(done.size());
}

// Issue 22: a sweep of random mechanisms over a two-axis grid. Its lines name each mechanism's
// kind, variant and drawn values; `ajar summary` pools them per kind and setting, lists the worst
// episodes, and each printed command runs its episode again, exactly.
TEST(BenchCliTest, RandomSweepIsPooledPerKindAndItsWorstEpisodesRunAgain) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "random.yaml",
            "name: random\n"
            "groups:\n"
            "  - name: random\n"
            "    world: " + testing::SourcePath("worlds/default.yaml") + "\n"
            "    random_mechanisms: {first_seed: 0, count: 12}\n"
            "    grid:\n"
            "      estimator.window_size: [50, 100]\n"
            "      joint.kappa_d_N_per_s: [200, 300]\n"
            "    seeds: 1\n");
  const Output bench = Ajar(dir, "bench random.yaml --quiet --jobs 2");
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  const std::vector<nlohmann::ordered_json> records = ReadJsonLines((dir / "bench-random.jsonl").string()).records;
  ASSERT_EQ(records.size(), 48u);
  std::set<std::string> kinds;
  for (const auto& r : records) {
    const auto& m = r["random_mechanism"];
    kinds.insert(m["kind"].get<std::string>());
    EXPECT_FALSE(m["variant"].get<std::string>().empty());
    EXPECT_EQ(m["describe"].get<std::string>().rfind(m["kind"].get<std::string>() + ", " +
                                                     m["variant"].get<std::string>(), 0), 0u);
    // As drawn, and as the world's mechanism has it (from the body's frame: rounding apart).
    EXPECT_NEAR(m["drawn"]["handle_radius_m"].get<double>(), r["handle_radius_m"].get<double>(),
                1e-12);
    EXPECT_EQ(m["drawn"]["mass_kg"], r["perturbed"]["mass_kg"]);  // no perturbation
    EXPECT_TRUE(m["ranges_file"].is_null());
    EXPECT_EQ(r["start"], "grasped");
    EXPECT_EQ(r["force_limit_N"], 60.0);
    EXPECT_EQ(r["world_file"], std::filesystem::path(testing::SourcePath("worlds/default.yaml"))
                                   .lexically_normal().string());
  }
  EXPECT_GE(kinds.size(), 3u);

  const Output summary = Ajar(dir, "summary bench-random.jsonl --json");
  ASSERT_EQ(summary.exit_code, 0) << summary.err;
  const nlohmann::json s = nlohmann::json::parse(summary.out);
  EXPECT_EQ(s["by"], "kind");
  EXPECT_EQ(s["rows"].size(), 4 * kinds.size());
  int n = 0;
  for (const auto& row : s["rows"]) n += row["n"].get<int>();
  EXPECT_EQ(n, 48);
  EXPECT_EQ(s["worst"].size(), 3u);
  EXPECT_GE(RerunWorstEpisodes(dir, "bench-random.jsonl"), 3);

  const Output text = Ajar(dir, "summary bench-random.jsonl");
  EXPECT_TRUE(Contains(text.out, "\nworst episodes (each with the command that runs it again):\n"));
  EXPECT_EQ(nlohmann::json::parse(Ajar(dir, "summary bench-random.jsonl --by mechanism --json").out)
                ["rows"].size(), 48u);
  EXPECT_EQ(Ajar(dir, "summary bench-random.jsonl --by kind,handle_radius_m:0.1").exit_code, 0);
  const Output bad = Ajar(dir, "summary bench-random.jsonl --by kind,");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, "expected FIELD or FIELD:WIDTH")) << bad.err;
  const Output unknown = Ajar(dir, "summary bench-random.jsonl --by nothing:1");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(Contains(unknown.err, "no episode's line has a field 'nothing'")) << unknown.err;
}

// A world's mechanism, perturbed: the rerun command sets the values it ran with, and its overrides.
TEST(BenchCliTest, APerturbedWorldMechanismsWorstEpisodesRunAgain) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "tiny.yaml", testing::TinySuite());
  ASSERT_EQ(Ajar(dir, "bench tiny.yaml --quiet --jobs 2").exit_code, 0);
  const Output summary = Ajar(dir, "summary bench-tiny.jsonl");
  EXPECT_TRUE(Contains(summary.out, " --mechanism sash --start grasped --controller joint --set "
                                    "joint.kappa_d_N_per_s=")) << summary.out;
  EXPECT_TRUE(Contains(summary.out, " --perturbed mass_kg=")) << summary.out;
  EXPECT_GE(RerunWorstEpisodes(dir, "bench-tiny.jsonl"), 2);
}

// A random mechanism perturbed by its group: the command sets the values that differ from the draw.
TEST(BenchCliTest, APerturbedRandomMechanismsWorstEpisodesRunAgain) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "perturbed.yaml",
            "name: perturbed\n"
            "groups:\n"
            "  - name: random\n"
            "    world: " + testing::SourcePath("worlds/default.yaml") + "\n"
            "    random_mechanisms: {first_seed: 3, count: 3}\n"
            "    seeds: 1\n"
            "    perturb: {mass: 0.2, friction: 0.3}\n");
  ASSERT_EQ(Ajar(dir, "bench perturbed.yaml --quiet --jobs 2").exit_code, 0);
  const Output summary = Ajar(dir, "summary bench-perturbed.jsonl");
  EXPECT_TRUE(Contains(summary.out, " --perturbed mass_kg=")) << summary.out;
  EXPECT_TRUE(Contains(summary.out, " --perturbed friction=")) << summary.out;
  EXPECT_FALSE(Contains(summary.out, " --perturbed damping=")) << summary.out;  // as drawn
  EXPECT_GE(RerunWorstEpisodes(dir, "bench-perturbed.jsonl"), 3);
}

// `ajar run --set` and `--perturbed` check what they are given, as a suite's grid does.
TEST(BenchCliTest, RunSetAndPerturbedAreChecked) {
  const std::filesystem::path dir = TestDir();
  const std::string world = "--world " + testing::SourcePath("worlds/default.yaml") +
                            " --start grasped --mechanism sash --json ";
  const Output bad_path = Ajar(dir, "run " + world + "--set kappa");
  EXPECT_EQ(bad_path.exit_code, 2);
  EXPECT_TRUE(Contains(bad_path.err, "--set: expected PATH=VALUE")) << bad_path.err;
  const Output bad_value = Ajar(dir, "run " + world + "--set joint.kappa_d_N_per_s=-5");
  EXPECT_EQ(bad_value.exit_code, 2);
  EXPECT_TRUE(Contains(bad_value.err, "joint.kappa_d_N_per_s = -5")) << bad_value.err;
  const Output unknown = Ajar(dir, "run " + world + "--set joint.no_such=1");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(Contains(unknown.err, "no_such")) << unknown.err;
  const Output bad_key = Ajar(dir, "run " + world + "--perturbed volume=3");
  EXPECT_EQ(bad_key.exit_code, 2);
  EXPECT_TRUE(Contains(bad_key.err, "--perturbed: expected KEY=VALUE")) << bad_key.err;
  EXPECT_EQ(Ajar(dir, "run " + world + "--perturbed mass_kg=0").exit_code, 2);
  // A lighter sash (4 kg against the world's 5 kg) is lifted sooner.
  const auto time = [&](const std::string& extra) {
    const Output out = Ajar(dir, "run " + world + extra);
    EXPECT_EQ(out.exit_code, 0) << out.err;
    return nlohmann::json::parse(out.out)["time_s"].get<double>();
  };
  EXPECT_LT(time("--perturbed mass_kg=4"), time(""));
}

// Issue 22's bars on a made-up sweep of 300 random mechanisms x 6 settings (the lines `ajar bench`
// writes for it; tests/bench/suite_files.h): `ajar plot sweep` writes figures of at most 4000 px
// a side, a heat map per kind and the drawn values' figure, in under a minute.
TEST(BenchCliTest, PlotSweepOfThreeHundredRandomMechanismsIsBoundedInSize) {
  const std::filesystem::path dir = TestDir();
  std::string text;
  for (const auto& r : testing::SyntheticRandomSweep(300)) text += r.dump() + "\n";
  WriteFile(dir / "big.jsonl", text);
  const auto start = std::chrono::steady_clock::now();
  const Output plot = Ajar(dir, "plot sweep big.jsonl --out-dir figures");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (plot.exit_code == 1 && Contains(plot.err, "matplotlib is missing"))
    GTEST_SKIP() << "matplotlib is missing: " << plot.err;
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_LT(seconds, 60.0);
  int pngs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "figures")) {
    if (entry.path().extension() != ".png") continue;
    ++pngs;
    const auto [width, height] = test_support::PngSize(entry.path());
    EXPECT_GT(width, 0) << entry.path();
    EXPECT_LE(width, 4000) << entry.path();
    EXPECT_LE(height, 4000) << entry.path();
  }
  EXPECT_EQ(pngs, 2);  // big_random.png (five kinds) and big_random_drawn.png
  EXPECT_TRUE(test_support::IsPng(dir / "figures" / "big_random.png")) << plot.out;
  EXPECT_TRUE(test_support::IsPng(dir / "figures" / "big_random_drawn.png")) << plot.out;
  const Output summary = Ajar(dir, "summary big.jsonl");
  const std::string table = summary.out.substr(0, summary.out.find("\nworst episodes"));
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 33);  // 30 rows: 5 kinds x 6 settings
}

}  // namespace
}  // namespace ajar::bench

namespace ajar::bench {
namespace {

// The lines of `path`, each parsed.
std::vector<nlohmann::json> Lines(const std::filesystem::path& path) {
  std::vector<nlohmann::json> out;
  std::istringstream lines(ReadFile(path.string()));
  for (std::string line; std::getline(lines, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

// Issue 20: a plugin that raises SIGSEGV on its first update, or throws out of its noexcept
// Update(), swept over four episodes: four lines, each `crashed: ...`, exit 0. --resume keeps
// them; --resume --rerun-crashed runs them again.
TEST(BenchCliTest, APluginThatCrashesOnItsFirstUpdateGivesALinePerEpisode) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "tiny.yaml", testing::TinySuite());
  for (const auto& [plugin, reason] :
       {std::pair<std::string, std::string>{AJAR_TEST_PLUGIN_SEGV_UPDATE, "crashed: SIGSEGV"},
        std::pair<std::string, std::string>{AJAR_TEST_PLUGIN_THROWING_UPDATE,
                                            "crashed: uncaught exception: this plugin throws in Update()"}}) {
    SCOPED_TRACE(plugin);
    const std::string args = "bench tiny.yaml --jobs 2 --out crash.jsonl --controller-plugin " + plugin;
    const Output out = Ajar(dir, args + " --force");
    EXPECT_EQ(out.exit_code, 0) << out.err;
    EXPECT_TRUE(Contains(out.err, "4 episodes crashed")) << out.err;
    const std::vector<nlohmann::json> lines = Lines(dir / "crash.jsonl");
    ASSERT_EQ(lines.size(), 4u);
    std::set<int> ids;
    for (const nlohmann::json& r : lines) {
      ids.insert(r["id"].get<int>());
      EXPECT_EQ(r["reason"], reason);
      EXPECT_FALSE(r["success"].get<bool>());
      EXPECT_EQ(r["controller"], "hold");
    }
    EXPECT_EQ(ids, (std::set<int>{0, 1, 2, 3}));
    const std::string before = ReadFile((dir / "crash.jsonl").string());
    const Output resumed = Ajar(dir, args + " --resume");
    EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_TRUE(Contains(resumed.err, "0 to run")) << resumed.err;
    EXPECT_EQ(ReadFile((dir / "crash.jsonl").string()), before);
    const Output rerun = Ajar(dir, args + " --resume --rerun-crashed");
    EXPECT_EQ(rerun.exit_code, 0) << rerun.err;
    EXPECT_TRUE(Contains(rerun.err, "4 to run")) << rerun.err;
    EXPECT_TRUE(Contains(rerun.err, "crash.jsonl:1: episode")) << rerun.err;
    EXPECT_EQ(Lines(dir / "crash.jsonl").size(), 4u);
  }
}

// A run's output is not overwritten unasked, and two sweeps never write one file.
TEST(BenchCliTest, AnOutputIsOverwrittenOnlyWithForceAndWrittenByOneSweep) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "tiny.yaml", testing::TinySuite());
  ASSERT_EQ(Ajar(dir, "bench tiny.yaml --quiet").exit_code, 0);
  const std::string first = ReadFile((dir / "bench-tiny.jsonl").string());
  const Output again = Ajar(dir, "bench tiny.yaml --quiet");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_TRUE(Contains(again.err, "bench-tiny.jsonl holds the lines of a run already: give --resume "
                                  "to continue it, --force to overwrite it, or another --out"))
      << again.err;
  EXPECT_EQ(ReadFile((dir / "bench-tiny.jsonl").string()), first);
  EXPECT_EQ(Ajar(dir, "bench tiny.yaml --quiet --force --resume").exit_code, 2);
  EXPECT_EQ(Ajar(dir, "bench tiny.yaml --quiet --rerun-crashed").exit_code, 2);
  // Another process holding the file's lock: a second sweep.
  const int fd = open((dir / "bench-tiny.jsonl").c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX), 0);
  const Output locked = Ajar(dir, "bench tiny.yaml --quiet --resume");
  close(fd);
  EXPECT_EQ(locked.exit_code, 1);
  EXPECT_TRUE(Contains(locked.err, "another process (a second ajar bench?) is writing it")) << locked.err;
  const Output forced = Ajar(dir, "bench tiny.yaml --quiet --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(Lines(dir / "bench-tiny.jsonl").size(), 4u);
}

// A garbage line in the middle: `ajar summary` names it, skips it and prints the table of the
// others; --resume drops it.
TEST(BenchCliTest, ACorruptMiddleLineIsSkippedWithItsNumberNeverFatal) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "tiny.yaml", testing::TinySuite());
  ASSERT_EQ(Ajar(dir, "bench tiny.yaml --quiet --out good.jsonl").exit_code, 0);
  const std::string text = ReadFile((dir / "good.jsonl").string());
  const std::size_t second = text.find('\n') + 1;
  WriteFile(dir / "bad.jsonl", text.substr(0, second) + "\x01\x02 not json {\n" + text.substr(second));
  const Output summary = Ajar(dir, "summary bad.jsonl");
  EXPECT_EQ(summary.exit_code, 0) << summary.err;
  EXPECT_TRUE(Contains(summary.err, "bad.jsonl:2: not a JSON object (a line of ajar bench): skipped"))
      << summary.err;
  EXPECT_TRUE(Contains(summary.err, "1 corrupt line skipped; the table is of the other 4 episodes"));
  EXPECT_EQ(summary.out, Ajar(dir, "summary good.jsonl").out);
  const Output resumed = Ajar(dir, "bench tiny.yaml --quiet --resume --out bad.jsonl");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(Contains(resumed.err, "bad.jsonl:2: not a JSON object (a line of ajar bench): dropped"));
  EXPECT_EQ(ReadFile((dir / "bad.jsonl").string()), text);
}

// The cabinet's carcass box (its URDF) changed after the first lines were written: --resume
// refuses, naming the file.
TEST(BenchCliTest, ResumeNamesTheInputFileThatChanged) {
  const std::filesystem::path dir = TestDir();
  std::filesystem::copy(testing::SourcePath("worlds"), dir / "worlds",
                        std::filesystem::copy_options::recursive);
  WriteFile(dir / "cabinet.yaml",
            "name: cabinet\ngroups:\n  - name: door\n    world: worlds/kitchen.yaml\n"
            "    mechanisms: [cupboard_right]\n    seeds: 1\n");
  ASSERT_EQ(Ajar(dir, "bench cabinet.yaml --quiet --out c.jsonl").exit_code, 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "c.jsonl.inputs.json"));
  EXPECT_EQ(Ajar(dir, "bench cabinet.yaml --quiet --out c.jsonl --resume").exit_code, 0);
  const std::filesystem::path urdf = dir / "worlds" / "furniture" / "cabinet_door.urdf";
  const std::string text = ReadFile(urdf.string());
  const std::size_t box = text.find("<box size=\"0.40 ");  // the carcass, 0.40 m deep
  ASSERT_NE(box, std::string::npos);
  WriteFile(urdf, text.substr(0, box + 11) + "0.41" + text.substr(box + 15));
  const Output out = Ajar(dir, "bench cabinet.yaml --quiet --out c.jsonl --resume");
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_TRUE(Contains(out.err, "c.jsonl:1: this file holds episodes of another suite")) << out.err;
  EXPECT_TRUE(Contains(out.err, "since its first lines were written: changed: " +
                                    std::filesystem::absolute(urdf).lexically_normal().string()))
      << out.err;
}

// SIGTERM (a batch system's cancel) or SIGINT: no episode starts, the running ones finish
// (threads) or are dropped (processes), the file holds whole lines, the exit code is 128 + the
// signal, and --resume completes it to the uninterrupted run's lines.
TEST(BenchCliTest, ASignalStopsTheSweepAndLeavesAResumableFile) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "stop.yaml", test_support::ReplaceFirst(testing::TinySuite(), "seeds: 2", "seeds: 6"));
  ASSERT_EQ(Ajar(dir, "bench stop.yaml --quiet --out whole.jsonl").exit_code, 0);
  for (const auto& [flags, signal] : {std::pair<std::string, int>{"", SIGTERM},
                                      std::pair<std::string, int>{"--isolate", SIGINT}}) {
    SCOPED_TRACE(flags);
    const std::string out = "stopped" + std::to_string(signal) + ".jsonl";
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      if (chdir(dir.c_str()) != 0 || freopen("stderr.txt", "w", stderr) == nullptr) _exit(127);
      if (flags.empty())
        execl(AJAR_BINARY, AJAR_BINARY, "bench", "stop.yaml", "--quiet", "--jobs", "1", "--out",
              out.c_str(), static_cast<char*>(nullptr));
      else
        execl(AJAR_BINARY, AJAR_BINARY, "bench", "stop.yaml", "--quiet", "--jobs", "1", "--out",
              out.c_str(), flags.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    // The signal once the first line is there (the sweep has 12 episodes: it is mid-sweep).
    int status = 0;
    bool ended = false;
    while (ReadFile((dir / out).string()).find('\n') == std::string::npos &&
           !(ended = waitpid(pid, &status, WNOHANG) == pid))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_FALSE(ended) << "the sweep ended before its first line";
    kill(pid, signal);
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
    const std::string err = ReadFile((dir / "stderr.txt").string());
    EXPECT_TRUE(Contains(err, "stopped by " + std::string(signal == SIGTERM ? "SIGTERM" : "SIGINT")))
        << err;
    const std::string text = ReadFile((dir / out).string());
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n');
    const std::size_t lines = Lines(dir / out).size();
    EXPECT_GE(lines, 1u);
    EXPECT_LT(lines, 12u);
    const Output resumed = Ajar(dir, "bench stop.yaml --quiet --resume --out " + out + " " + flags);
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_EQ(Lines(dir / out).size(), 12u);
    EXPECT_EQ(Ajar(dir, "summary " + out).out, Ajar(dir, "summary whole.jsonl").out);
  }
}

// Every failure an exit code and one message: a trace or a sweep's output on a full disk, a
// summary to a full standard output.
TEST(BenchCliTest, AFullDiskIsExitOneWithAMessage) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "tiny.yaml", testing::TinySuite());
  const Output trace = Ajar(dir, "run --world " + testing::SourcePath("worlds/default.yaml") +
                                     " --mechanism sash --start grasped --trace /dev/full");
  EXPECT_EQ(trace.exit_code, 1);
  EXPECT_TRUE(Contains(trace.err, "cannot write the trace file '/dev/full' (disk full?)")) << trace.err;
  const Output bench = Ajar(dir, "bench tiny.yaml --quiet --out /dev/full");
  EXPECT_EQ(bench.exit_code, 1);
  EXPECT_TRUE(Contains(bench.err, "disk full")) << bench.err;
  ASSERT_EQ(Ajar(dir, "bench tiny.yaml --quiet --out t.jsonl").exit_code, 0);
  const Output summary = Ajar(dir, "summary t.jsonl >/dev/full");
  EXPECT_EQ(summary.exit_code, 1);
  EXPECT_TRUE(Contains(summary.err, "ajar: cannot write the standard output")) << summary.err;
}

// Seeds are strings of digits in the lines (exact in any JSON reader), the suite's own.
TEST(BenchCliTest, SeedsAreWrittenAsStrings) {
  const std::filesystem::path dir = TestDir();
  WriteFile(dir / "tiny.yaml", test_support::ReplaceFirst(testing::TinySuite(), "seeds: 2",
                                                          "seeds: [18446744073709551615, 1]"));
  ASSERT_EQ(Ajar(dir, "bench tiny.yaml --quiet").exit_code, 0);
  for (const nlohmann::json& r : Lines(dir / "bench-tiny.jsonl")) {
    ASSERT_TRUE(r["seed"].is_string());
    ASSERT_TRUE(r["sensor_seed"].is_string());
    EXPECT_EQ(r["schema_version"], 2);
    const std::string seed = r["seed"].get<std::string>();
    EXPECT_TRUE(seed == "18446744073709551615" || seed == "1") << seed;
    EXPECT_EQ(r["sensor_seed"].get<std::string>().find_first_not_of("0123456789"), std::string::npos);
  }
}

// The help says what the program does.
TEST(BenchCliTest, TheHelpTextsAreTrue) {
  const std::filesystem::path dir = TestDir();
  const Output run = Ajar(dir, "run --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_TRUE(Contains(run.out, "home (robot.home_deg; plan the approach, reach the handle, grasp "
                                "it; the default)"))
      << run.out;
  EXPECT_FALSE(Contains(run.out, "grasped (the default")) << run.out;
  const Output bench = Ajar(dir, "bench --help");
  for (const char* flag : {"--force", "--resume", "--rerun-crashed", "--isolate", "--shard"})
    EXPECT_TRUE(Contains(bench.out, flag)) << flag;
  EXPECT_TRUE(Contains(bench.out, "one that holds lines needs --resume or --force")) << bench.out;
}

// No run's output is tracked (the README's main job writes bench-default.jsonl at the root).
TEST(BenchCliTest, NoRunOutputIsTrackedInGit) {
  if (!std::filesystem::exists(testing::SourcePath(".git"))) GTEST_SKIP() << "not a git checkout";
  const std::string command =
      "git -C '" + testing::SourcePath("") + "' ls-files -- '*.jsonl' '*.inputs.json' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string files;
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) files += buffer.data();
  const int status = pclose(pipe);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) GTEST_SKIP() << "no git: " << files;
  EXPECT_EQ(files, "");
}

}  // namespace
}  // namespace ajar::bench
