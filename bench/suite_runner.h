#pragma once
// Running a suite's episodes (`ajar bench`): on N threads, one JSON line per episode appended and
// flushed as it finishes; shards (`--shard i/N`: ids with id mod N == i) and `--resume` (skip the
// ids a file already holds, after cutting a line torn by a kill).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <functional>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "progress.h"
#include "suite.h"

namespace ajar::bench {

/// The JSON lines' layout; bump it when a field changes meaning or goes (bench/suites/README.md).
inline constexpr int kEpisodeSchemaVersion = 1;

/// A command-line problem found after parsing (a bad shard, a resume of another suite's file):
/// exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `--shard i/N`: the episodes with id mod count == index.
struct Shard {
  int index = 0;
  int count = 1;
  bool Holds(long id) const { return id % count == index; }
};
/// "i/N" with 0 <= i < N, decimal digits only; nullopt otherwise.
std::optional<Shard> ParseShard(const std::string& text);
/// The shard of a Slurm job array task: SLURM_ARRAY_TASK_ID minus SLURM_ARRAY_TASK_MIN (0 when
/// unset) of SLURM_ARRAY_TASK_COUNT; nullopt when SLURM_ARRAY_TASK_ID or _COUNT is unset. Throws
/// UsageError naming the variables when they are set but make no shard (say --array=0-9:2, whose
/// ids are not consecutive). `getenv` is for tests.
std::optional<Shard> ShardFromSlurm(const std::function<const char*(const char*)>& getenv);

/// The file `ajar bench` writes without --out: bench-<suite name>.jsonl, or
/// bench-<suite name>.shard-<i>-of-<N>.jsonl for a shard.
std::string DefaultOutputPath(const Suite& suite, const Shard& shard);

/// Episode `e`'s JSON line (without the newline): schema_version, ajar_version, git_commit, suite,
/// suite_hash, suite_episodes, id, seed, sensor_seed, group, world (as the suite names it), mechanism,
/// controller, overrides, perturbed, then the fields of bench::ToJson(result) but its world (the
/// resolved path), mechanism and controller.
nlohmann::ordered_json EpisodeRecord(const Suite& suite, const SuiteEpisode& e,
                                     const sim::EpisodeResult& result);

/// Gets `path` ready for --resume and returns the ids it holds. A torn last line (a kill during
/// its write) is cut off the file, and its episode runs again. Throws UsageError if the file holds
/// another suite's episodes (another suite_hash) or ids outside `shard`, ConfigError if it is
/// not a file of JSON lines or holds an id twice. A missing file holds nothing.
std::set<long> PrepareResume(const std::string& path, const Suite& suite, const Shard& shard,
                             bool* cut_torn_line);

struct SweepStats {
  long episodes = 0;
  double wall_s = 0;       ///< from the first start to the last line written
  double episodes_s = 0;   ///< the episodes' own run times, summed over threads
  /// The CPU time the episodes' threads spent on them, summed: unlike the wall times it does not
  /// grow when other programs take the cores, only when the threads slow each other down.
  double episodes_cpu_s = 0;
  double writing_s = 0;    ///< making, writing and flushing the JSON lines
};

/// Runs the episodes `ids` of `suite` on `jobs` threads (the next id to the next free thread, in
/// order) and appends each one's line to `out`, flushed, as it finishes: a kill loses at most the
/// episodes running. An episode that throws is a failed line of its own (RunSuiteEpisode); what
/// else throws (an output file that cannot be written) is thrown again once the other threads have
/// finished their episodes.
SweepStats RunSweep(const Suite& suite, const std::vector<long>& ids, int jobs, std::FILE* out,
                    Progress* progress);

}  // namespace ajar::bench
