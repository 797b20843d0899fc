// A seeded mutation fuzzer for the readers of `ajar bench`, `ajar summary` and `ajar replay`
// (issue 20): every mutation of a suite, of a sweep's JSON lines and of a trace is read or
// rejected with the reader's own error (ConfigError, a URDF's ModelError, ReplayError); nothing
// else escapes, nothing crashes. The budgets are fixed, so the test's work is too.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "ajar/config/world_file.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/sim/trace_writer.h"
#include "replay.h"
#include "suite.h"
#include "suite_files.h"
#include "suite_runner.h"
#include "summary.h"
#include "text_mutation.h"

namespace ajar::bench {
namespace {

using nlohmann::ordered_json;
using testing::ReadFile;
using testing::TestDir;
using testing::WriteFile;

// `count` mutants of `original` (1 to 3 edits each, seeded), each given to `read`, which must
// return or throw one of the readers' own errors. Returns how many were rejected.
int Fuzz(const std::string& original, std::uint64_t seed, int count,
         const std::function<void(const std::string&)>& read) {
  std::mt19937_64 rng(seed);
  int rejected = 0;
  for (int k = 0; k < count; ++k) {
    std::string text = original;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) text = test_support::Mutate(text, &rng);
    try {
      read(text);
    } catch (const ConfigError&) {  // a URDF's ModelError too
      ++rejected;
    } catch (const ReplayError&) {
      ++rejected;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "mutant " << k << " escaped as " << typeid(e).name() << ": " << e.what()
                    << "\n--- mutant ---\n" << text;
    }
  }
  return rejected;
}

// The shipped default suite, beside a copy of the worlds it names (../../worlds/...).
TEST(InputFuzzTest, Suites) {
  const std::filesystem::path dir = TestDir();
  std::filesystem::copy(testing::SourcePath("worlds"), dir / "worlds",
                        std::filesystem::copy_options::recursive);
  std::filesystem::create_directories(dir / "bench" / "suites");
  const std::string path = (dir / "bench" / "suites" / "mutant.yaml").string();
  const int rejected = Fuzz(ReadFile(testing::SourcePath("bench/suites/default.yaml")), 11, 120,
                            [&path](const std::string& text) {
                              WriteFile(path, text);
                              LoadSuite(path);
                            });
  EXPECT_GT(rejected, 120 / 4);  // the mutations bite
}

// A sweep's lines (records of the tiny suite with made-up outcomes): `ajar summary`'s whole path,
// reading, pooling, the table, its JSON and the rerun commands.
TEST(InputFuzzTest, JsonLines) {
  const std::filesystem::path dir = TestDir();
  const Suite suite = LoadSuite(WriteFile(dir / "tiny.yaml", testing::TinySuite()));
  std::string original;
  for (const SuiteEpisode& e : suite.episodes) {
    sim::EpisodeResult result;
    result.success = e.id % 2 == 0;
    result.reason = result.success ? "target-reached" : "time-limit";
    result.time_s = 1.5 + static_cast<double>(e.id);
    result.peak_force_N = 20.0 + static_cast<double>(e.id);
    original += EpisodeRecord(suite, e, result).dump() + "\n";
  }
  const std::string path = (dir / "mutant.jsonl").string();
  const int rejected = Fuzz(original, 12, 300, [&path](const std::string& text) {
    WriteFile(path, text);
    std::ostringstream warnings;
    std::vector<ordered_json> records = ReadSweepRecords({path}, "ajar summary", warnings);
    for (const ordered_json& r : records) {
      std::string note;
      RerunCommand(r, "ajar", &note);
    }
    if (records.empty()) return;
    const Summary summary = Summarize(std::move(records));
    FormatSummary(summary);
    SummaryToJson(summary).dump();
  });
  EXPECT_GT(rejected, 0);
}

// A short trace of a real episode (the default world's sash): the replay's reading, its world and
// its data.
TEST(InputFuzzTest, Traces) {
  const std::filesystem::path dir = TestDir();
  const config::WorldSpec world = config::LoadWorldFile(testing::SourcePath("worlds/default.yaml"));
  const int index = *world.FindMechanism("sash");
  sim::EpisodeOptions options;
  options.start = sim::EpisodeStart::kGrasped;
  const std::string trace_path = (dir / "trace.csv").string();
  {
    sim::TraceWriter trace(trace_path, static_cast<int>(world.robot.seed_posture_rad.size()));
    trace.Describe(world, index, options);
    int step = 0;
    options.observer = [&trace, &step](const sim::StepSample& sample) {
      if (step++ % 50 == 0) trace.Write(sample);  // every 50th step: a short file
    };
    trace.Finish(sim::RunEpisode(world, index, options));
  }
  const int rejected = Fuzz(ReadFile(trace_path), 13, 200, [](const std::string& text) {
    std::istringstream in(text);
    const Trace trace = ReadTrace(in, "mutant.csv");
    const ReplayWorld replay_world = LoadReplayWorld(trace);
    BuildReplayData(trace, replay_world, ReplayOptions{});
  });
  EXPECT_GT(rejected, 200 / 4);
}

}  // namespace
}  // namespace ajar::bench
