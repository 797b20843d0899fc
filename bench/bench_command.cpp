#include "bench_command.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <set>
#include <thread>

#include "ajar/controller/config_error.h"
#include "ajar/robot/controller_plugin.h"
#include "cli_conventions.h"
#include "suite.h"
#include "suite_runner.h"
#include "summary.h"

namespace ajar::bench {
namespace {

// `--speedup` times this many of the suite's first episodes, after one untimed to warm the caches.
constexpr long kSpeedupEpisodes = 30;

struct FileCloser {  // --speedup's scratch file
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

int DefaultJobs() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

std::string ShardText(const Shard& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

}  // namespace

int RunSuiteSweep(const Suite& suite, const SuiteSweepRequest& r) {
  const std::string& out_path = r.out_path;
  const Shard& shard = r.shard;
  const bool resume = r.mode == OutputMode::kResume;
  const char* command = r.command.c_str();
  SweepOutput out(out_path, r.mode);
  const ResumeState resumed =
      resume ? PrepareResume(&out, suite, shard, r.rerun_crashed) : ResumeState{};
  if (out.regular()) WriteInputsFile(out_path, suite);
  std::vector<long> ids;
  long in_shard = 0;
  for (const SuiteEpisode& e : suite.episodes) {
    if (!shard.Holds(e.id)) continue;
    ++in_shard;
    if (resumed.done.count(e.id) == 0) ids.push_back(e.id);
  }
  const SweepOptions& options = r.options;
  for (const std::string& note : resumed.notes) std::cerr << command << ": " << note << "\n";
  if (!r.quiet) {
    const int threads =
        std::min<int>(options.jobs, static_cast<int>(std::max<std::size_t>(1, ids.size())));
    std::fprintf(
        stderr, "%s: suite %s (%s): %ld episodes%s, %zu to run on %d %s%s, to %s\n",
        command, suite.name.c_str(), suite.path.c_str(), in_shard,
        shard.count > 1
            ? (" in shard " + ShardText(shard) + " of " + std::to_string(suite.episodes.size()))
                  .c_str()
            : "",
        ids.size(), threads, options.isolate ? "process" : "job",
        threads == 1 ? "" : (options.isolate ? "es" : "s"), out_path.c_str());
    if (resume)
      std::fprintf(stderr, "%s: resuming: %zu episodes already there\n", command,
                   resumed.done.size());
  }
  Progress progress(in_shard, in_shard - static_cast<long>(ids.size()),
                    Progress::ModeFor(stderr, r.quiet), stderr, command);
  InstallStopHandlers();
  const SweepStats stats = RunSweep(suite, ids, options, out.file(), &progress);
  if (stats.crashed > 0)
    std::fprintf(stderr, "%s: %ld episode%s crashed (reason crashed: ...); --resume "
                 "keeps them, --resume --rerun-crashed runs them again\n",
                 command, stats.crashed, stats.crashed == 1 ? "" : "s");
  if (stats.stopped_by != 0) {
    std::fprintf(stderr,
                 "%s: stopped by %s: %ld episodes written, %ld running ones dropped; "
                 "%s holds whole lines: continue with --resume\n",
                 command, SignalName(stats.stopped_by).c_str(), stats.episodes, stats.dropped,
                 out_path.c_str());
    return 128 + stats.stopped_by;
  }
  if (!r.quiet && stats.episodes > 0)
    std::fprintf(stderr,
                 "%s: %ld episodes in %.1f s (%.2f/s); JSON lines %.2f ms, %.3f%% of the "
                 "episodes' time\n",
                 command, stats.episodes, stats.wall_s, stats.episodes / stats.wall_s,
                 1e3 * stats.writing_s, 100 * stats.writing_s / stats.episodes_s);
  return 0;
}

BenchCommand::BenchCommand(CLI::App* app, std::string program)
    : suite_path_(AJAR_DEFAULT_SUITE), jobs_(DefaultJobs()), program_(std::move(program)) {
  command_ = app->add_subcommand(
      "bench", "Run a suite of episodes (bench/suites/README.md) in parallel, one JSON line per "
               "episode, and print its summary table");
  command_->add_option("suite", suite_path_, "Suite file (default: " AJAR_DEFAULT_SUITE ")")
      ->check(CLI::ExistingFile);
  command_->add_option("--out", out_path_,
                       "JSON-lines output (default: bench-<suite name>.jsonl in the current "
                       "directory, bench-<suite name>.shard-<i>-of-<N>.jsonl for a shard); "
                       "one that holds lines needs --resume or --force");
  command_->add_option("--jobs", jobs_, "Episodes run at once (default: the cores, here " +
                                            std::to_string(DefaultJobs()) + ")")
      ->check(CLI::Range(1, 4096));
  CLI::Option* speedup = command_->add_flag(
      "--speedup", speedup_,
      "Time the suite's first " + std::to_string(kSpeedupEpisodes) +
          " episodes with 1 job, then with --jobs (at least 2); print episodes/s and the ratio");
  CLI::Option* resume = command_->add_flag(
      "--resume", resume_,
      "Keep the output's episodes and run only the others (after a crash or kill); the output "
      "must be of this suite, its inputs unchanged");
  resume->excludes(speedup);
  command_->add_flag("--force", force_, "Overwrite an output file that holds lines already")
      ->excludes(resume)
      ->excludes(speedup);
  command_->add_flag("--rerun-crashed", rerun_crashed_,
                     "With --resume: run the episodes whose process crashed again (by default "
                     "their lines are kept)")
      ->needs(resume);
  command_->add_flag("--isolate", isolate_,
                     "Run each episode in a process of its own, so that a crash is the episode's "
                     "line (reason crashed: SIGSEGV, say), not the sweep's end (always with "
                     "--controller-plugin)");
  command_->add_option("--shard", shard_,
                       "Run only the episodes with id mod N == i (default from SLURM_ARRAY_TASK_ID "
                       "and SLURM_ARRAY_TASK_COUNT when set)")
      ->type_name("i/N")
      ->check([](const std::string& text) {
        return ParseShard(text) ? std::string()
                                : "expected i/N with whole numbers 0 <= i < N, got '" + text + "'";
      })
      ->excludes(speedup);
  command_->add_flag("--quiet", quiet_, "No progress on stderr");
  command_
      ->add_option(
          "--controller-plugin", plugin_path_,
          "Run every episode with the controller of this shared library "
          "(ajar/robot/controller_plugin.h) instead of its group's law; the suite's groups "
          "must list one controller each")
      ->check(CLI::ExistingFile);
}

int BenchCommand::Run() const {
  try {
    Shard shard;
    if (!shard_.empty()) shard = *ParseShard(shard_);
    else if (const std::optional<Shard> slurm = ShardFromSlurm(std::getenv)) shard = *slurm;
    Suite suite = LoadSuite(suite_path_);
    if (!plugin_path_.empty()) {
      // A plugin that cannot be used fails every episode with its reason: the sweep still runs
      // and writes its lines (issue 9), and says so first.
      std::string load_error;
      UseController(&suite, robot::LoadControllerPluginOrFailing(plugin_path_, &load_error));
      if (!load_error.empty())
        std::cerr << "ajar bench: " << load_error << ": every episode ends controller-error\n";
    }
    if (speedup_) return RunSpeedup(suite);
    const std::string out_path = out_path_.empty() ? DefaultOutputPath(suite, shard) : out_path_;
    SuiteSweepRequest request;
    request.command = "ajar bench";
    request.out_path = out_path;
    request.mode = resume_ ? OutputMode::kResume : force_ ? OutputMode::kForce : OutputMode::kNew;
    request.rerun_crashed = rerun_crashed_;
    request.shard = shard;
    request.options.jobs = jobs_;
    request.options.isolate = isolate_ || suite.custom_controller.has_value();
    request.quiet = quiet_;
    if (const int stopped = RunSuiteSweep(suite, request); stopped != 0) return stopped;
    std::vector<nlohmann::ordered_json> records =
        ReadSweepRecords({out_path}, "ajar bench", std::cerr);
    if (records.empty()) std::cerr << "ajar bench: no episodes in " << out_path << ": no table\n";
    else {
      SummaryOptions summary;
      summary.program = program_;
      std::cout << FormatSummary(Summarize(std::move(records), summary));
    }
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "ajar bench: " << e.what() << "\n";
    return kExitUsage;
  }
}

int BenchCommand::RunSpeedup(const Suite& suite) const {
  const long count = std::min<long>(kSpeedupEpisodes, static_cast<long>(suite.episodes.size()));
  std::vector<long> ids;
  for (long id = 0; id < count; ++id) ids.push_back(id);
  const File sink(std::tmpfile());
  if (!sink) throw std::runtime_error("cannot open a temporary file for the JSON lines");
  SweepOptions options;
  options.isolate = isolate_ || suite.custom_controller.has_value();
  RunSweep(suite, {0}, options, sink.get(), nullptr);  // warm-up: file caches, first allocations
  const int many = std::max(2, jobs_);
  double rate[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const int jobs = k == 0 ? 1 : many;
    double load[1] = {0};
    getloadavg(load, 1);
    options.jobs = jobs;
    const SweepStats stats = RunSweep(suite, ids, options, sink.get(), nullptr);
    rate[k] = stats.episodes / stats.wall_s;
    std::printf(
        "%d job%s: %ld episodes of suite %s in %.2f s, %.3f episodes/s (CPU %.1f ms an "
        "episode; load average %.2f before)\n",
        jobs, jobs == 1 ? "" : "s", stats.episodes, suite.name.c_str(), stats.wall_s, rate[k],
        1e3 * stats.episodes_cpu_s / stats.episodes, load[0]);
  }
  std::printf("speed-up from 1 to %d jobs: %.2fx\n", many, rate[1] / rate[0]);
  return 0;
}

SummaryCommand::SummaryCommand(CLI::App* app, std::string program)
    : program_(std::move(program)) {
  command_ = app->add_subcommand(
      "summary",
      "Print the summary table of `ajar bench` JSON lines: one run's, or its shards' together");
  command_->add_option("files", paths_, "JSON-lines files of one suite")
      ->required()
      ->check(CLI::ExistingFile);
  command_->add_option("--by", by_,
                       "Rows per group, controller, setting and these keys: kind, variant, "
                       "mechanism, or a field of the lines, FIELD:WIDTH to bin a number "
                       "(kind,handle_radius_m:0.1). Default: a random mechanism by its kind, a "
                       "world's mechanism by its name; 'mechanism': a row per mechanism")
      ->type_name("KEY,...")
      ->check([](const std::string& text) {
        std::string error;
        return ParsePoolKeys(text, &error) ? std::string() : error;
      });
  command_->add_option("--worst", worst_,
                       "Episodes named in each list of worst episodes (largest peak force, longest "
                       "time to open, failures), each with the command that runs it again; 0: no "
                       "lists (default 3)")
      ->check(CLI::Range(0, 1000));
  command_->add_flag("--json", json_, "Print the table as one JSON object");
}

int SummaryCommand::Run() const {
  std::vector<nlohmann::ordered_json> records = ReadSweepRecords(paths_, "ajar summary", std::cerr);
  if (records.empty()) {
    std::cerr << "ajar summary: no episodes in the files given\n";
    return kExitInputError;
  }
  SummaryOptions options;
  options.program = program_;
  options.worst = worst_;
  if (!by_.empty()) {
    std::string error;
    options.by = *ParsePoolKeys(by_, &error);
  }
  Summary summary;
  try {
    summary = Summarize(std::move(records), options);
  } catch (const ConfigError& e) {
    if (by_.empty() || std::string(e.what()).rfind("--by", 0) != 0) throw;
    std::cerr << "ajar summary: " << e.what() << "\n";
    return kExitUsage;
  }
  if (json_) std::cout << SummaryToJson(summary).dump() << "\n";
  else std::cout << FormatSummary(summary);
  return 0;
}

}  // namespace ajar::bench
