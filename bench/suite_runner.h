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
#include "sweep_output.h"

namespace ajar::bench {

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

/// The file beside a sweep's output that lists its inputs (Suite::inputs) as the run that began
/// it found them: `<out>.inputs.json`. --resume names from it the inputs that changed.
std::string InputsFilePath(const std::string& out_path);
/// Writes InputsFilePath(out_path): the suite's hash, ajar's version, the schema version and each
/// input file's path and hash. Throws std::runtime_error when it cannot be written.
void WriteInputsFile(const std::string& out_path, const Suite& suite);

/// What --resume found in the output file.
struct ResumeState {
  std::set<long> done;             ///< the ids the file holds: not run again
  std::vector<std::string> notes;  ///< what was dropped from the file and why, one a line
};

/// Gets `output` ready for --resume and returns the ids it holds. Lines its episodes run again are
/// dropped from the file (SweepOutput::Replace), each said in the notes with its line number: a
/// torn last line (a kill during its write), a line that is not a JSON object or names no episode
/// of the suite (a disk's damage), an id there twice (the later), and with `rerun_crashed` the
/// lines of crashed episodes (reason `crashed: ...`). Throws UsageError if the file holds another
/// suite's episodes (another suite_hash: naming the input files that changed since the file's
/// first lines, from InputsFilePath, or ajar's version) or ids outside `shard`. An empty file
/// holds nothing.
ResumeState PrepareResume(SweepOutput* output, const Suite& suite, const Shard& shard,
                          bool rerun_crashed);

struct SweepStats {
  long episodes = 0;
  double wall_s = 0;       ///< from the first start to the last line written
  double episodes_s = 0;   ///< the episodes' own run times, summed over threads
  /// The CPU time the episodes' threads spent on them, summed: unlike the wall times it does not
  /// grow when other programs take the cores, only when the threads slow each other down.
  double episodes_cpu_s = 0;
  double writing_s = 0;    ///< making, writing and flushing the JSON lines
  long crashed = 0;        ///< isolated episodes whose process crashed (their lines say how)
  long dropped = 0;        ///< episodes stopped by StopSignal() before their line was written
  int stopped_by = 0;      ///< the signal that stopped the sweep (StopSignal()), 0: it ran out
};

struct SweepOptions {
  int jobs = 1;  ///< episodes at once
  /// Each episode in a process of its own (EpisodeProcess), `jobs` of them at once: a crash is
  /// the episode's line, not the sweep's end. Otherwise `jobs` threads of this process.
  bool isolate = false;
};

/// Runs the episodes `ids` of `suite` (the next id to the next free thread or process, in order)
/// and appends each one's line to `out`, flushed, as it finishes, and synced to the disk at least
/// every 10 s and at the end: a kill loses at most the episodes running. An episode that throws
/// is a failed line of its own (RunSuiteEpisode); what else throws (an output file that cannot be
/// written) is thrown again once the running episodes have finished. When StopSignal() is set,
/// no episode starts; threads finish theirs, isolated episodes are killed and dropped.
SweepStats RunSweep(const Suite& suite, const std::vector<long>& ids, const SweepOptions& options,
                    std::FILE* out, Progress* progress);

}  // namespace ajar::bench
