#pragma once
// `ajar bench` and `ajar summary`: headless sweeps over a suite file (bench/suites/README.md).
//
//   ajar bench [SUITE.yaml] [--out FILE.jsonl] [--jobs N] [--resume [--rerun-crashed] | --force]
//              [--isolate] [--shard i/N] [--quiet]
//   ajar bench [SUITE.yaml] --speedup [--jobs N]
//   ajar summary FILE.jsonl... [--by KEY,...] [--worst N] [--json]
//
// `ajar bench` runs the suite's episodes (without SUITE, bench/suites/default.yaml) on N threads
// (default: all cores), appends one JSON line per episode to the output as it finishes, shows its
// progress on stderr and prints the summary table (bench/summary.h) of the whole output file on
// stdout. `--speedup` runs the suite's first episodes with 1 job and then with N (at least 2) and
// prints the episodes per second of each and their ratio. `ajar summary` prints the table of one
// suite's JSON lines, from one run or from its shards' files together.
// Exit codes (cli_conventions.h): 1 an unusable suite, world or output file (one another process
// is writing too); 2 a bad command line, including a --shard that is no shard, a --resume of
// another suite's or shard's file and an output that holds lines without --resume or --force;
// 128 + the signal when SIGINT or SIGTERM stopped the sweep (the file is resumable).
#include <CLI/CLI.hpp>

#include <string>
#include <utility>
#include <vector>

#include "suite_runner.h"

namespace ajar::bench {

/// One sweep of a suite into a JSON-lines file, as `ajar bench` runs it.
struct SuiteSweepRequest {
  std::string command = "ajar bench";  ///< names the messages on stderr
  std::string out_path;
  OutputMode mode = OutputMode::kNew;  ///< --resume, --force or neither
  bool rerun_crashed = false;          ///< with kResume
  Shard shard;
  SweepOptions options;
  bool quiet = false;  ///< no progress, no counts on stderr
};

/// Runs the episodes of `suite` in `request.shard` that the output does not hold yet (kResume)
/// into `request.out_path` (locked, its inputs file beside it), the progress and counts on stderr.
/// Returns 0, or 128 + the signal that stopped it (the file is resumable). Throws UsageError (a
/// file that holds lines without --resume or --force, another suite's file), std::runtime_error
/// (an output that cannot be written or is locked by another process).
int RunSuiteSweep(const Suite& suite, const SuiteSweepRequest& request);

class BenchCommand {
 public:
  /// Adds `bench` to `app` (which must outlive this object).
  /// `program`: the name the rerun commands of the table's worst episodes call.
  BenchCommand(CLI::App* app, std::string program);
  BenchCommand(const BenchCommand&) = delete;
  BenchCommand& operator=(const BenchCommand&) = delete;

  bool parsed() const { return command_->parsed(); }
  /// Runs the parsed command; returns the exit code. Throws ConfigError or
  /// geometry::ModelError for an unusable suite or world, std::runtime_error for an unwritable
  /// output.
  int Run() const;

 private:
  int RunSpeedup(const struct Suite& suite) const;

  CLI::App* command_ = nullptr;
  std::string suite_path_;
  std::string out_path_;
  int jobs_ = 1;
  bool resume_ = false;
  bool force_ = false;
  bool rerun_crashed_ = false;
  bool isolate_ = false;
  std::string shard_;
  bool quiet_ = false;
  bool speedup_ = false;
  std::string plugin_path_;  // --controller-plugin; empty: the suite's laws
  std::string program_;
};

class SummaryCommand {
 public:
  /// Adds `summary` to `app` (which must outlive this object).
  /// `program`: the name the rerun commands of the worst episodes call.
  SummaryCommand(CLI::App* app, std::string program);
  SummaryCommand(const SummaryCommand&) = delete;
  SummaryCommand& operator=(const SummaryCommand&) = delete;

  bool parsed() const { return command_->parsed(); }
  /// Runs the parsed command; returns the exit code. Throws ConfigError for files that are
  /// not one suite's JSON lines, std::runtime_error for an unreadable one.
  int Run() const;

 private:
  CLI::App* command_ = nullptr;
  std::vector<std::string> paths_;
  bool json_ = false;
  std::string by_;  // --by; empty: the default pooling
  int worst_ = 3;
  std::string program_;
};

}  // namespace ajar::bench
