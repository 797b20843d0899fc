// Shards, resume and the sweep's JSON lines (bench/suite_runner.h). The sweeps run the four short
// episodes of testing::TinySuite().
#include "suite_runner.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "ajar/config/world_file.h"
#include "suite_files.h"
#include "summary.h"
#include "test_text.h"

namespace ajar::bench {
namespace {

using nlohmann::ordered_json;
using test_support::Contains;
using testing::ReadFile;
using testing::TestDir;
using testing::WriteFile;

TEST(ShardTest, ParsesIOfNAndNothingElse) {
  const std::optional<Shard> s = ParseShard("1/3");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 1);
  EXPECT_EQ(s->count, 3);
  EXPECT_TRUE(s->Holds(4));
  EXPECT_FALSE(s->Holds(3));
  EXPECT_TRUE(ParseShard("0/1"));
  for (const char* bad : {"3/2", "2/2", "a/b", "-1/2", "1/0", "1", "1/", "/2", "1/2/3", " 1/2", "1/2x", "+1/2", ""})
    EXPECT_FALSE(ParseShard(bad)) << bad;
}

TEST(ShardTest, SlurmArrayTasksAreShardsFromTheArraysFirstIdAndStep) {
  const auto env = [](std::map<std::string, std::string> vars) {
    return [vars = std::move(vars)](const char* name) -> const char* {
      const auto it = vars.find(name);
      return it == vars.end() ? nullptr : it->second.c_str();
    };
  };
  EXPECT_FALSE(ShardFromSlurm(env({})));
  EXPECT_FALSE(ShardFromSlurm(env({{"SLURM_ARRAY_TASK_ID", "3"}})));
  const std::optional<Shard> s = ShardFromSlurm(env({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}));
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 3);
  EXPECT_EQ(s->count, 4);
  // --array=1-4: ids 1..4 are shards 0..3; --array=0-6:2: ids 0, 2, 4, 6 are shards 0..3.
  EXPECT_EQ(ShardFromSlurm(env({{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "4"},
                                {"SLURM_ARRAY_TASK_MIN", "1"}}))->index, 3);
  EXPECT_EQ(ShardFromSlurm(env({{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "4"},
                                {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_STEP", "2"}}))->index, 2);
  EXPECT_THROW(ShardFromSlurm(env({{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})),
               UsageError);
  EXPECT_THROW(ShardFromSlurm(env({{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})),
               UsageError);
}

TEST(ShardTest, EachShardHasItsOwnDefaultFile) {
  Suite suite;
  suite.name = "paper";
  EXPECT_EQ(DefaultOutputPath(suite, Shard{}), "bench-paper.jsonl");
  EXPECT_EQ(DefaultOutputPath(suite, Shard{2, 5}), "bench-paper.shard-2-of-5.jsonl");
}

// Runs the episodes of `suite` in `shard` not in `done` on `jobs` threads, appending to `path`.
void Sweep(const Suite& suite, const std::string& path, int jobs, Shard shard = {},
           const std::set<long>& done = {}) {
  std::vector<long> ids;
  for (const SuiteEpisode& e : suite.episodes)
    if (shard.Holds(e.id) && done.count(e.id) == 0) ids.push_back(e.id);
  std::FILE* out = std::fopen(path.c_str(), "ab");
  ASSERT_NE(out, nullptr);
  SweepOptions options;
  options.jobs = jobs;
  const SweepStats stats = RunSweep(suite, ids, options, out, nullptr);
  std::fclose(out);
  EXPECT_EQ(stats.episodes, static_cast<long>(ids.size()));
}

// --resume's preparation of `path` (see PrepareResume): the ids kept; its notes in *notes.
std::set<long> Resume(const std::string& path, const Suite& suite, Shard shard = {},
                      std::vector<std::string>* notes = nullptr, bool rerun_crashed = false) {
  SweepOutput output(path, OutputMode::kResume);
  ResumeState state = PrepareResume(&output, suite, shard, rerun_crashed);
  if (notes) *notes = state.notes;
  return state.done;
}

// The file's records by id, without the wall-clock field (the only one allowed to differ).
std::map<long, std::string> ById(const std::string& path) {
  std::map<long, std::string> lines;
  for (ordered_json r : ReadJsonLines(path).records) {
    const long id = r["id"].get<long>();
    r.erase("wall_time_s");
    EXPECT_TRUE(lines.emplace(id, r.dump()).second) << "episode " << id << " twice in " << path;
  }
  return lines;
}

TEST(SweepTest, JobsAndShardsChangeNothingButTheWallClock) {
  const std::filesystem::path dir = TestDir();
  const Suite suite = LoadSuite(WriteFile(dir / "tiny.yaml", testing::TinySuite()));
  ASSERT_EQ(suite.episodes.size(), 4u);
  const std::string one = (dir / "one.jsonl").string(), two = (dir / "two.jsonl").string();
  const std::string shard0 = (dir / "s0.jsonl").string(), shard1 = (dir / "s1.jsonl").string();
  Sweep(suite, one, 1);
  Sweep(suite, two, 2);
  Sweep(suite, shard0, 1, Shard{0, 2});
  Sweep(suite, shard1, 1, Shard{1, 2});

  const std::map<long, std::string> reference = ById(one);
  ASSERT_EQ(reference.size(), 4u);
  EXPECT_EQ(ById(two), reference);
  std::map<long, std::string> shards = ById(shard0);
  EXPECT_EQ(shards.size(), 2u);
  for (const auto& [id, line] : shards) EXPECT_EQ(id % 2, 0);
  for (const auto& entry : ById(shard1)) shards.insert(entry);
  EXPECT_EQ(shards, reference);

  // Each line names what it ran: the seed, the overrides, the perturbed values, the outcome.
  const ordered_json first = ReadJsonLines(one).records.front();
  for (const char* key : {"schema_version", "ajar_version", "git_commit", "suite_hash", "id", "seed",
                          "sensor_seed", "overrides", "perturbed", "success", "peak_force_N", "wall_time_s"})
    EXPECT_TRUE(first.contains(key)) << key;
  EXPECT_EQ(first["suite"], "tiny");
  EXPECT_EQ(first["world"], testing::SourcePath("worlds/default.yaml"));

  // The summary of the two shards' files is the unsharded run's, byte for byte.
  std::vector<ordered_json> both = ReadJsonLines(shard0).records;
  for (const ordered_json& r : ReadJsonLines(shard1).records) both.push_back(r);
  EXPECT_EQ(FormatSummary(Summarize(both)), FormatSummary(Summarize(ReadJsonLines(one).records)));
  EXPECT_EQ(SummaryToJson(Summarize(both)).dump(), SummaryToJson(Summarize(ReadJsonLines(one).records)).dump());
}

// Issue 7: an episode that cannot run at all (here its robot's URDF is gone once the suite was read)
// is a failed line of its own, `error: ...`, and the sweep goes on to the next episode.
TEST(SweepTest, AnEpisodeThatThrowsIsAFailedLineAndTheSweepGoesOn) {
  const std::filesystem::path dir = TestDir();
  Suite suite = LoadSuite(WriteFile(dir / "tiny.yaml", testing::TinySuite()));
  SuiteMechanism& mechanism = suite.groups.at(0).mechanisms.at(0);
  auto broken = std::make_shared<config::WorldSpec>(*mechanism.world);
  broken->robot.urdf_path = (dir / "gone.urdf").string();
  mechanism.world = broken;
  const std::string path = (dir / "out.jsonl").string();
  Sweep(suite, path, 2);
  const std::vector<ordered_json> records = ReadJsonLines(path).records;
  ASSERT_EQ(records.size(), 4u);
  for (const ordered_json& r : records) {
    EXPECT_FALSE(r["success"].get<bool>());
    const std::string reason = r["reason"].get<std::string>();
    EXPECT_EQ(reason.rfind("error: ", 0), 0u) << reason;
    EXPECT_TRUE(Contains(reason, "gone.urdf"));
  }
  EXPECT_EQ(Summarize(records).successes, 0);
}

TEST(SweepTest, ResumeAfterAKillRunsTheTornAndTheMissingEpisodesOnce) {
  const std::filesystem::path dir = TestDir();
  const Suite suite = LoadSuite(WriteFile(dir / "tiny.yaml", testing::TinySuite()));
  const std::string full = (dir / "full.jsonl").string();
  Sweep(suite, full, 2);
  // A kill: one whole line, then half of the next.
  const std::string text = ReadFile(full);
  const std::size_t first_end = text.find('\n') + 1;
  const std::string killed = WriteFile(dir / "killed.jsonl", text.substr(0, first_end + 40));

  std::vector<std::string> notes;
  const std::set<long> done = Resume(killed, suite, {}, &notes);
  EXPECT_EQ(notes, std::vector<std::string>{killed + ": a torn last line (a run killed while "
                                            "writing it) cut off; its episode runs again"});
  EXPECT_EQ(done.size(), 1u);
  EXPECT_EQ(ReadFile(killed), text.substr(0, first_end));  // the torn line is gone
  Sweep(suite, killed, 2, Shard{}, done);

  EXPECT_EQ(ById(killed), ById(full));  // each id once, the same lines
  EXPECT_EQ(FormatSummary(Summarize(ReadJsonLines(killed).records)),
            FormatSummary(Summarize(ReadJsonLines(full).records)));
  const std::set<long> all = Resume(killed, suite, {}, &notes);
  EXPECT_TRUE(notes.empty());
  EXPECT_EQ(all.size(), 4u);
}

// A line that is no JSON object, one without an id and an episode there twice (a file written
// before the lock, or a disk's damage) are dropped with their line numbers, and their episodes run
// again; crashed episodes are kept unless asked.
TEST(SweepTest, ResumeDropsCorruptAndRepeatedLinesAndCrashedOnesWhenAsked) {
  const std::filesystem::path dir = TestDir();
  const Suite suite = LoadSuite(WriteFile(dir / "tiny.yaml", testing::TinySuite()));
  const auto line = [&suite](long id, const std::string& reason) {
    sim::EpisodeResult result;
    result.reason = reason;
    return EpisodeRecord(suite, suite.episodes.at(static_cast<std::size_t>(id)), result).dump() + "\n";
  };
  const std::string path = WriteFile(dir / "out.jsonl", line(0, "time-limit") + "\x01garbage\n" +
                                                            "{\"suite_hash\":\"" + suite.hash + "\"}\n" +
                                                            line(1, "crashed: SIGSEGV") + line(0, "time-limit"));
  std::vector<std::string> notes;
  EXPECT_EQ(Resume(path, suite, {}, &notes), (std::set<long>{0, 1}));
  EXPECT_EQ(notes, (std::vector<std::string>{
                       path + ":2: not a JSON object (a line of ajar bench): dropped",
                       path + ":3: no episode of a suite (no suite_hash or no valid id): dropped",
                       path + ":5: episode 0 is there a second time: dropped"}));
  EXPECT_EQ(ReadFile(path), line(0, "time-limit") + line(1, "crashed: SIGSEGV"));
  EXPECT_EQ(Resume(path, suite, {}, &notes, /*rerun_crashed=*/true), std::set<long>{0});
  EXPECT_EQ(notes, std::vector<std::string>{path + ":2: episode 1 crashed (crashed: SIGSEGV): "
                                                   "dropped, it runs again"});
  EXPECT_EQ(ReadFile(path), line(0, "time-limit"));
}

TEST(SweepTest, ResumeRefusesAnotherSuitesOrShardsFile) {
  const std::filesystem::path dir = TestDir();
  const Suite suite = LoadSuite(WriteFile(dir / "tiny.yaml", testing::TinySuite()));
  const Suite other = LoadSuite(WriteFile(
      dir / "other.yaml", test_support::ReplaceFirst(testing::TinySuite(), "seeds: 2", "seeds: 1")));
  // A line of `other` (no episode needs to run: the record of a made-up result).
  const std::string path = WriteFile(dir / "other.jsonl",
                                     EpisodeRecord(other, other.episodes[0], sim::EpisodeResult{}).dump() + "\n");
  try {
    Resume(path, suite);
    ADD_FAILURE() << "resumed another suite's file";
  } catch (const UsageError& e) {
    EXPECT_TRUE(Contains(e.what(), "other.jsonl:1: this file holds episodes of another suite"));
    EXPECT_TRUE(Contains(e.what(), "no " + path + ".inputs.json of that run tells which input changed"))
        << e.what();
  }
  // With the inputs file of the run that wrote it, the message says what changed: here no
  // input, the episodes themselves.
  WriteInputsFile(path, other);
  try {
    Resume(path, suite);
    ADD_FAILURE() << "resumed another suite's file";
  } catch (const UsageError& e) {
    EXPECT_TRUE(Contains(e.what(), "the episodes themselves (the suite's groups, grid or seeds) changed"))
        << e.what();
  }
  const std::string mine = WriteFile(dir / "mine.jsonl",
                                     EpisodeRecord(suite, suite.episodes[1], sim::EpisodeResult{}).dump() + "\n");
  EXPECT_THROW(Resume(mine, suite, Shard{0, 2}), UsageError);  // id 1 is shard 1's
  EXPECT_EQ(Resume(mine, suite, Shard{1, 2}), std::set<long>{1});
  EXPECT_TRUE(Resume((dir / "absent.jsonl").string(), suite).empty());
}

// One sweep writes a file at a time; a run's lines are not overwritten without --force.
TEST(SweepOutputTest, ASecondWriterAndAnUnaskedOverwriteAreRefused) {
  const std::filesystem::path dir = TestDir();
  const std::string path = (dir / "out.jsonl").string();
  {
    SweepOutput first(path, OutputMode::kNew);
    std::fputs("{\"id\":0}\n", first.file());
    first.Checkpoint();
    try {
      SweepOutput second(path, OutputMode::kResume);
      ADD_FAILURE() << "two writers";
    } catch (const std::runtime_error& e) {
      EXPECT_TRUE(Contains(e.what(), path + ": another process (a second ajar bench?) is writing it"))
          << e.what();
    }
  }
  try {
    SweepOutput again(path, OutputMode::kNew);
    ADD_FAILURE() << "overwrote a run";
  } catch (const UsageError& e) {
    EXPECT_TRUE(Contains(e.what(), "give --resume to continue it, --force to overwrite it"));
  }
  EXPECT_EQ(ReadFile(path), "{\"id\":0}\n");
  { SweepOutput forced(path, OutputMode::kForce); }
  EXPECT_EQ(ReadFile(path), "");
  { SweepOutput fresh(path, OutputMode::kNew); }  // an empty file holds no run
}

// The lines are the same bit for bit whether the episodes run in threads or in processes of their
// own, on any number of them (the wall clock aside).
TEST(SweepTest, IsolatedEpisodesGiveTheThreadsLines) {
  const std::filesystem::path dir = TestDir();
  const Suite suite = LoadSuite(WriteFile(dir / "tiny.yaml", testing::TinySuite()));
  const std::string threads = (dir / "threads.jsonl").string();
  Sweep(suite, threads, 2);
  for (int jobs : {1, 2}) {
    const std::string path = (dir / ("isolated" + std::to_string(jobs) + ".jsonl")).string();
    std::FILE* out = std::fopen(path.c_str(), "wb");
    ASSERT_NE(out, nullptr);
    SweepOptions options;
    options.jobs = jobs;
    options.isolate = true;
    const SweepStats stats = RunSweep(suite, {0, 1, 2, 3}, options, out, nullptr);
    std::fclose(out);
    EXPECT_EQ(stats.episodes, 4);
    EXPECT_EQ(stats.crashed, 0);
    EXPECT_EQ(ById(path), ById(threads)) << jobs;
  }
}

}  // namespace
}  // namespace ajar::bench
