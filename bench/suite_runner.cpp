#include "suite_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <mutex>
#include <fstream>
#include <memory>
#include <thread>

#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "ajar/config/world_file.h"
#include "ajar/robot/builtin_controllers.h"
#include "episode_process.h"
#include "result_json.h"
#include "summary.h"

#ifndef AJAR_GIT_COMMIT
#define AJAR_GIT_COMMIT "unknown"
#endif

namespace ajar::bench {
namespace {

using nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// A count of decimal digits only, at most max.
std::optional<long> ParseCount(const std::string& text, long max) {
  if (text.empty() || text.size() > 9) return std::nullopt;
  long value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + (c - '0');
  }
  if (value > max) return std::nullopt;
  return value;
}

// The suite's value of a grid override: a number or true/false as such, anything else a string.
ordered_json OverrideValue(const std::string& text) {
  if (text == "true" || text == "false") return text == "true";
  const ordered_json number = ordered_json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (number.is_number()) return number;
  return text;
}

// A random mechanism's kind, variant, one-line description and drawn values, as it was drawn
// (the values it ran with are the record's `perturbed`).
ordered_json RandomMechanismJson(const SuiteMechanism& mechanism, const config::WorldSpec& world) {
  const scenario::RandomMechanism& m = *mechanism.random;
  const config::MechanismSpec& s = m.spec;
  // The handle's place relative to the robot base: along gravity and across it.
  const Eigen::Vector3d up = world.gravity_W.norm() > 0 ? Eigen::Vector3d(-world.gravity_W.normalized())
                                                        : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d p_BH_W = s.p_WH - world.robot.X_WB.translation();
  const double height = p_BH_W.dot(up);
  ordered_json drawn{
      {"handle_radius_m", m.handle_radius_m},
      {"handle_distance_m", (p_BH_W - height * up).norm()},
      {"handle_height_m", height},
      {"mass_kg", m.mass_kg},
      {"damping", s.damping},
      {"friction", s.friction},
      {"spring_stiffness", s.spring_stiffness},
      {"spring_preload", s.spring_preload},
      {"target", s.target},
      {"time_limit_s", s.time_limit_s},
      {"required_force_N", m.required_force_N},
      {"initial_direction_error_deg", m.initial_direction_error_deg},
      {"attempt", m.attempt},
  };
  return {{"seed", std::to_string(m.seed)},
          {"kind", scenario::ToString(m.kind)},
          {"variant", m.variant},
          {"describe", scenario::DescribeInOneLine(m)},
          {"ranges_file", mechanism.random_ranges_path.empty()
                              ? ordered_json(nullptr)
                              : ordered_json(mechanism.random_ranges_path)},
          {"drawn", drawn}};
}

}  // namespace

std::optional<Shard> ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  constexpr long kMaxShards = 1000000;
  const std::optional<long> index = ParseCount(text.substr(0, slash), kMaxShards);
  const std::optional<long> count = ParseCount(text.substr(slash + 1), kMaxShards);
  if (!index || !count || *count < 1 || *index >= *count) return std::nullopt;
  return Shard{static_cast<int>(*index), static_cast<int>(*count)};
}

std::optional<Shard> ShardFromSlurm(const std::function<const char*(const char*)>& getenv) {
  const char* id = getenv("SLURM_ARRAY_TASK_ID");
  const char* count = getenv("SLURM_ARRAY_TASK_COUNT");
  if (id == nullptr || count == nullptr) return std::nullopt;
  const char* min = getenv("SLURM_ARRAY_TASK_MIN");
  const char* step = getenv("SLURM_ARRAY_TASK_STEP");
  constexpr long kMax = 100000000;
  const std::optional<long> i = ParseCount(id, kMax), n = ParseCount(count, kMax);
  const std::optional<long> first = min ? ParseCount(min, kMax) : 0L;
  const std::optional<long> stride = step ? ParseCount(step, kMax) : 1L;
  const std::string got = std::string("SLURM_ARRAY_TASK_ID=") + id + ", SLURM_ARRAY_TASK_COUNT=" +
                          count + (min ? std::string(", SLURM_ARRAY_TASK_MIN=") + min : "") +
                          (step ? std::string(", SLURM_ARRAY_TASK_STEP=") + step : "");
  if (!i || !n || !first || !stride || *stride < 1 || *n < 1 || *i < *first ||
      (*i - *first) % *stride != 0 || (*i - *first) / *stride >= *n)
    throw UsageError("the Slurm job array's variables make no shard i/N (" + got +
                     "): give --shard i/N");
  return Shard{static_cast<int>((*i - *first) / *stride), static_cast<int>(*n)};
}

std::string DefaultOutputPath(const Suite& suite, const Shard& shard) {
  if (shard.count == 1) return "bench-" + suite.name + ".jsonl";
  return "bench-" + suite.name + ".shard-" + std::to_string(shard.index) + "-of-" +
         std::to_string(shard.count) + ".jsonl";
}

ordered_json EpisodeRecord(const Suite& suite, const SuiteEpisode& e,
                           const sim::EpisodeResult& result) {
  const SuiteGroup& group = suite.groups.at(static_cast<std::size_t>(e.group));
  const SuiteMechanism& mechanism = group.mechanisms.at(static_cast<std::size_t>(e.mechanism));
  const config::MechanismSpec& spec =
      mechanism.world->mechanisms.at(static_cast<std::size_t>(mechanism.index));
  ordered_json overrides = ordered_json::object();
  for (const ParamOverride& o : group.settings.at(static_cast<std::size_t>(e.setting)).overrides)
    overrides[o.path] = OverrideValue(o.value);
  ordered_json record{
      {"schema_version", kEpisodeSchemaVersion},
      {"ajar_version", AJAR_VERSION},
      {"git_commit", AJAR_GIT_COMMIT},
      {"suite", suite.name},
      {"suite_hash", suite.hash},
      {"suite_episodes", suite.episodes.size()},
      {"id", e.id},
      // Seeds are 64-bit: as strings, which a reader in double precision (JavaScript, jq) does
      // not round.
      {"seed", std::to_string(e.seed)},
      {"sensor_seed", std::to_string(e.sensor_seed)},
      {"group", group.name},
      {"world", group.world},
      {"mechanism", mechanism.name},
      {"controller", EpisodeControllerName(suite, e)},
      {"mechanism_type", config::ToString(spec.type)},
      {"handle_radius_m", spec.handle_radius_m()},
      {"overrides", overrides},
      {"perturbed",
       {{"mass_kg", e.values.mass_kg},
        {"damping", e.values.damping},
        {"friction", e.values.friction},
        {"spring_stiffness", e.values.spring_stiffness},
        {"spring_preload", e.values.spring_preload}}},
  };
  // Added fields (bench/suites/README.md): where to run it again, the limit it ran under, and for
  // a random mechanism what was drawn.
  record["world_file"] = std::filesystem::absolute(mechanism.world->path).lexically_normal().string();
  if (!group.params.empty())
    record["params_file"] = std::filesystem::absolute(group.params).lexically_normal().string();
  record["start"] = sim::ToString(group.start);
  // The limit of the law that ran (the mobile manipulator's is its own section's; a plugin's
  // its own, or none).
  const std::optional<double> limit =
      suite.custom_controller
          ? suite.custom_controller->force_limit_N
          : robot::BuiltinController(e.controller,
                                     group.settings.at(static_cast<std::size_t>(e.setting)).params)
                .force_limit_N;
  record["force_limit_N"] = limit ? ordered_json(*limit) : ordered_json(nullptr);
  if (mechanism.random) record["random_mechanism"] = RandomMechanismJson(mechanism, *mechanism.world);
  const nlohmann::json outcome = ToJson(result);  // named: items() must not outlive it
  for (const auto& [key, value] : outcome.items())
    if (key != "world" && key != "mechanism" && key != "controller") record[key] = value;
  return record;
}

std::string InputsFilePath(const std::string& out_path) { return out_path + ".inputs.json"; }

void WriteInputsFile(const std::string& out_path, const Suite& suite) {
  ordered_json files = ordered_json::array();
  for (const InputFile& f : suite.inputs) files.push_back({{"path", f.path}, {"hash", f.hash}});
  const ordered_json inputs{{"suite", suite.name},
                            {"suite_hash", suite.hash},
                            {"ajar_version", AJAR_VERSION},
                            {"schema_version", kEpisodeSchemaVersion},
                            {"files", files}};
  WriteFileDurably(InputsFilePath(out_path), inputs.dump(2) + "\n");
}

namespace {

// Why the output's episodes (of suite hash `hash`) are not `suite`'s: what changed since the
// inputs file beside the output was written, as far as it tells.
std::string WhatChanged(const std::string& out_path, const std::string& hash, const Suite& suite) {
  const std::string path = InputsFilePath(out_path);
  std::ifstream in(path, std::ios::binary);
  const ordered_json inputs = ordered_json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!in || !inputs.is_object() || inputs.value("suite_hash", std::string()) != hash ||
      !inputs.contains("files") || !inputs["files"].is_array())
    return "no " + path + " of that run tells which input changed";
  std::vector<std::string> changes;
  const std::string version = inputs.value("ajar_version", std::string());
  if (version != AJAR_VERSION)
    changes.push_back("ajar's version (" + version + ", now " AJAR_VERSION ")");
  if (inputs.value("schema_version", 0) != kEpisodeSchemaVersion)
    changes.push_back("the JSON lines' schema version");
  std::vector<InputFile> before;
  for (const ordered_json& f : inputs["files"])
    if (f.is_object())
      before.push_back({f.value("path", std::string()), f.value("hash", std::string())});
  for (const std::string& change : InputChanges(before, suite.inputs)) changes.push_back(change);
  if (changes.empty()) return "the episodes themselves (the suite's groups, grid or seeds) changed";
  std::string text = "since its first lines were written: ";
  for (std::size_t i = 0; i < changes.size(); ++i) text += (i ? "; " : "") + changes[i];
  return text;
}

bool Crashed(const ordered_json& r) {
  const auto reason = r.find("reason");
  return reason != r.end() && reason->is_string() &&
         reason->get<std::string>().rfind("crashed: ", 0) == 0;
}

}  // namespace

ResumeState PrepareResume(SweepOutput* output, const Suite& suite, const Shard& shard,
                          bool rerun_crashed) {
  const std::string& path = output->path();
  ResumeState state;
  const JsonLines lines = ReadJsonLines(path);
  std::set<long> dropped = {lines.bad_lines.begin(), lines.bad_lines.end()};
  for (long number : lines.bad_lines)
    state.notes.push_back(path + ":" + std::to_string(number) +
                          ": not a JSON object (a line of ajar bench): dropped");
  for (std::size_t k = 0; k < lines.records.size(); ++k) {
    const ordered_json& r = lines.records[k];
    const long number = lines.line_numbers[k];
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const auto hash = r.find("suite_hash");
    const auto id = r.find("id");
    const bool has_id = id != r.end() && id->is_number_integer() && id->get<long>() >= 0 &&
                        id->get<long>() < static_cast<long>(suite.episodes.size());
    if (hash == r.end() || !hash->is_string() || !has_id) {
      dropped.insert(number);
      state.notes.push_back(where + "no episode of a suite (no suite_hash or no valid id): dropped");
      continue;
    }
    if (*hash != suite.hash)
      throw UsageError(where + "this file holds episodes of another suite (suite_hash " +
                       hash->dump() + ", " + suite.path + " has \"" + suite.hash + "\"; " +
                       WhatChanged(path, hash->get<std::string>(), suite) +
                       "): resume it with its own suite and inputs, or give another --out (or "
                       "--force to start it again)");
    const long value = id->get<long>();
    if (!shard.Holds(value))
      throw UsageError(where + "episode " + std::to_string(value) + " is not of shard " +
                       std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                       ": resume a shard's file with its own --shard");
    if (rerun_crashed && Crashed(r)) {
      dropped.insert(number);
      state.notes.push_back(where + "episode " + std::to_string(value) + " crashed (" +
                            r["reason"].get<std::string>() + "): dropped, it runs again");
      continue;
    }
    if (!state.done.insert(value).second) {
      dropped.insert(number);
      state.notes.push_back(where + "episode " + std::to_string(value) +
                            " is there a second time: dropped");
    }
  }
  if (lines.torn_tail)
    state.notes.push_back(path + ": a torn last line (a run killed while writing it) cut off; its "
                          "episode runs again");
  if (!dropped.empty() || lines.torn_tail) {
    std::ifstream in(path, std::ios::binary);
    std::string kept, line;
    for (long number = 1; std::getline(in, line) && !in.eof(); ++number)
      if (dropped.count(number) == 0) kept += line + '\n';
    if (in.bad()) throw std::runtime_error(path + ": read error");
    output->Replace(kept);
  }
  return state;
}

namespace {

// Writes the sweep's lines and keeps its figures. Not thread-safe: the threads call it under
// their lock.
class LineWriter {
 public:
  LineWriter(std::FILE* out, Progress* progress, SweepStats* stats)
      : out_(out), progress_(progress), stats_(stats) {}

  // `line` (with its newline) of an episode that ran `run_s` wall and `cpu_s` CPU seconds; the
  // line took `making_s` to make.
  void Write(const std::string& line, double run_s, double cpu_s, double making_s) {
    const Clock::time_point t0 = Clock::now();
    const bool written = std::fputs(line.c_str(), out_) >= 0 && std::fflush(out_) == 0;
    last_written_ = Clock::now();
    if (written && Seconds(last_sync_, last_written_) >= kSyncEveryS) Sync();
    stats_->episodes_s += run_s;
    stats_->episodes_cpu_s += cpu_s;
    stats_->writing_s += making_s + Seconds(t0, Clock::now());
    ++stats_->episodes;
    if (!written) throw std::runtime_error("cannot write the output file (disk full?)");
    if (progress_) progress_->EpisodeDone();
  }
  // Flushes and syncs the output to the disk.
  void Sync() {
    if (std::fflush(out_) != 0 || fsync(fileno(out_)) != 0)
      throw std::runtime_error("cannot write the output file (disk full?)");
    last_sync_ = Clock::now();
  }
  Clock::time_point last_written() const { return last_written_; }

 private:
  static constexpr double kSyncEveryS = 10;
  std::FILE* out_;
  Progress* progress_;
  SweepStats* stats_;
  Clock::time_point last_written_ = Clock::now();
  Clock::time_point last_sync_ = Clock::now();
};

void RunThreads(const Suite& suite, const std::vector<long>& ids, int jobs, LineWriter* writer) {
  std::mutex lock;  // guards everything below it, the writer and the progress
  std::size_t next = 0;
  std::exception_ptr error;
  const auto worker = [&] {
    for (;;) {
      std::size_t k = 0;
      {
        const std::lock_guard<std::mutex> hold(lock);
        if (error || next == ids.size() || StopSignal() != 0) return;
        k = next++;
      }
      const SuiteEpisode& e = suite.episodes.at(static_cast<std::size_t>(ids[k]));
      try {
        const Clock::time_point t0 = Clock::now();
        const double cpu0_s = ThreadCpuSeconds();
        const sim::EpisodeResult result = RunSuiteEpisode(suite, e);
        const double cpu_s = ThreadCpuSeconds() - cpu0_s;
        const Clock::time_point t1 = Clock::now();
        const std::string line = EpisodeRecord(suite, e, result).dump() + "\n";
        const Clock::time_point t2 = Clock::now();
        const std::lock_guard<std::mutex> hold(lock);  // the wait for it is not writing
        writer->Write(line, Seconds(t0, t1), cpu_s, Seconds(t1, t2));
      } catch (...) {
        const std::lock_guard<std::mutex> hold(lock);
        if (!error) error = std::current_exception();
        return;
      }
    }
  };
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(ids.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

void RunProcesses(const Suite& suite, const std::vector<long>& ids, int jobs, LineWriter* writer,
                  SweepStats* stats) {
  std::vector<std::unique_ptr<EpisodeProcess>> running;
  std::size_t next = 0;
  for (;;) {
    while (StopSignal() == 0 && static_cast<int>(running.size()) < jobs && next < ids.size())
      running.push_back(std::make_unique<EpisodeProcess>(
          suite, suite.episodes.at(static_cast<std::size_t>(ids[next++]))));
    if (StopSignal() != 0) {
      stats->dropped += static_cast<long>(running.size());
      running.clear();  // kills them
      return;
    }
    if (running.empty()) return;
    std::vector<pollfd> fds;
    for (const auto& p : running) fds.push_back({p->fd(), POLLIN, 0});
    // A stop signal interrupts the wait (EINTR); the timeout bounds a signal that came just
    // before it.
    if (poll(fds.data(), fds.size(), 1000) < 0 && errno != EINTR)
      throw std::runtime_error(std::string("cannot wait for the episodes: ") + std::strerror(errno));
    for (std::size_t i = fds.size(); i-- > 0;) {
      if (fds[i].revents == 0 || !running[i]->Read()) continue;
      const Clock::time_point t0 = Clock::now();
      const std::string line = running[i]->Finish();
      if (line.find("\"reason\":\"crashed: ") != std::string::npos) ++stats->crashed;
      writer->Write(line, running[i]->wall_s(), running[i]->cpu_s(), Seconds(t0, Clock::now()));
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
}

}  // namespace

SweepStats RunSweep(const Suite& suite, const std::vector<long>& ids, const SweepOptions& options,
                    std::FILE* out, Progress* progress) {
  SweepStats stats;
  const Clock::time_point start = Clock::now();
  LineWriter writer(out, progress, &stats);
  std::exception_ptr error;
  try {
    if (options.isolate) RunProcesses(suite, ids, std::max(1, options.jobs), &writer, &stats);
    else RunThreads(suite, ids, options.jobs, &writer);
    writer.Sync();
  } catch (...) {
    error = std::current_exception();
  }
  if (progress) progress->Finish();
  stats.wall_s = Seconds(start, writer.last_written());
  stats.stopped_by = StopSignal();
  if (error) std::rethrow_exception(error);
  return stats;
}

}  // namespace ajar::bench
