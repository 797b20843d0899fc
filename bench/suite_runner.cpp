#include "suite_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include <time.h>

#include "ajar/config/world_file.h"
#include "ajar/robot/builtin_controllers.h"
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
  return {{"seed", m.seed},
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
      {"seed", e.seed},
      {"sensor_seed", e.sensor_seed},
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

std::set<long> PrepareResume(const std::string& path, const Suite& suite, const Shard& shard,
                             bool* cut_torn_line) {
  *cut_torn_line = false;
  std::set<long> done;
  if (!std::filesystem::exists(path)) return done;
  const JsonLines lines = ReadJsonLines(path);
  long number = 0;
  for (const ordered_json& r : lines.records) {
    ++number;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const auto hash = r.find("suite_hash");
    if (hash == r.end() || !hash->is_string() || *hash != suite.hash)
      throw UsageError(where + "this file holds episodes of another suite (suite_hash " +
                       (hash == r.end() ? std::string("missing") : hash->dump()) + ", " +
                       suite.path + " has \"" + suite.hash +
                       "\"): resume it with its own suite, or give another --out");
    const auto id = r.find("id");
    if (id == r.end() || !id->is_number_integer() || id->get<long>() < 0 ||
        id->get<long>() >= static_cast<long>(suite.episodes.size()))
      throw ConfigError(where + "no episode id of this suite (field 'id')");
    const long value = id->get<long>();
    if (!shard.Holds(value))
      throw UsageError(where + "episode " + std::to_string(value) + " is not of shard " +
                       std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                       ": resume a shard's file with its own --shard");
    if (!done.insert(value).second)
      throw ConfigError(where + "episode " + std::to_string(value) + " is there twice");
  }
  if (lines.torn_tail) {
    std::filesystem::resize_file(path, lines.complete_bytes);
    *cut_torn_line = true;
  }
  return done;
}

SweepStats RunSweep(const Suite& suite, const std::vector<long>& ids, int jobs, std::FILE* out,
                    Progress* progress) {
  std::mutex lock;  // guards everything below it, the output and the progress
  std::size_t next = 0;
  std::exception_ptr error;
  SweepStats stats;
  const Clock::time_point start = Clock::now();
  Clock::time_point last_written = start;

  const auto worker = [&] {
    for (;;) {
      std::size_t k = 0;
      {
        const std::lock_guard<std::mutex> hold(lock);
        if (error || next == ids.size()) return;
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
        bool written = false;
        {
          const std::lock_guard<std::mutex> hold(lock);
          const Clock::time_point t3 = Clock::now();  // the wait for the lock is not writing
          written = std::fputs(line.c_str(), out) >= 0 && std::fflush(out) == 0;
          last_written = Clock::now();
          stats.episodes_s += Seconds(t0, t1);
          stats.episodes_cpu_s += cpu_s;
          stats.writing_s += Seconds(t1, t2) + Seconds(t3, last_written);
          ++stats.episodes;
          if (written && progress) progress->EpisodeDone();
        }
        if (!written) throw std::runtime_error("cannot write the output file (disk full?)");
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
  if (progress) progress->Finish();
  stats.wall_s = Seconds(start, last_written);
  if (error) std::rethrow_exception(error);
  return stats;
}

}  // namespace ajar::bench
