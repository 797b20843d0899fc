#include "tune_zone.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "ajar/config/world_file.h"
#include "ajar/config/yaml_reader.h"
#include "bench_command.h"
#include "cli_conventions.h"
#include "plot_script.h"
#include "suite.h"
#include "suite_runner.h"
#include "sweep_output.h"

namespace ajar::bench {
namespace {

namespace fs = std::filesystem;

// The world-file ranges of the two default axes (worlds/README.md, `mobile.zone.margin_m` and
// `mobile.base.repulsion.gain_m_per_s`).
constexpr double kMaxMargin_m = 2.0;
constexpr double kMaxGain_m_per_s = 10.0;
constexpr const char* kMarginPath = "mobile.zone.margin_m";
constexpr const char* kGainPath = "mobile.base.repulsion.gain_m_per_s";

std::vector<std::string> SplitAtCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ',')) parts.push_back(part);
  if (!text.empty() && text.back() == ',') parts.emplace_back();
  return parts;
}

std::string Trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

std::string Joined(const std::vector<std::string>& parts, const std::string& between) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : between) + p;
  return out;
}

// A path (absolute or relative to the file `from`) relative to the folder `dir` when the two share
// their first folder (a checkout moved whole keeps working), else absolute.
std::string RelativeTo(const std::string& from, const std::string& path, const std::string& dir) {
  const fs::path absolute = fs::absolute(config::ResolvePath(from, path)).lexically_normal();
  const fs::path folder = fs::absolute(dir).lexically_normal();
  const auto first = [](const fs::path& p) {
    auto it = p.begin();
    return ++it == p.end() ? fs::path() : *it;  // past the root
  };
  if (first(absolute) != first(folder)) return absolute.generic_string();
  return absolute.lexically_relative(folder).generic_string();
}

std::string Optional(const char* format, const std::optional<double>& value) {
  return value ? Formatted(format, *value) : "";
}

// ---------------------------------------------------------------------------------------------
// The JSON lines, per setting.

// The number `field` of `record`; throws ConfigError naming the line when it is missing.
double Number(const nlohmann::ordered_json& record, const char* field) {
  const auto it = record.find(field);
  if (it == record.end() || !it->is_number())
    throw ConfigError("ajar tune-zone: episode " + record.value("id", nlohmann::json()).dump() +
                      "'s line has no number '" + field +
                      "' (an episode of a robot without a mobile base?)");
  return it->get<double>();
}

TuneEpisode ReadEpisode(const nlohmann::ordered_json& r) {
  TuneEpisode e;
  e.success = r.value("success", false);
  e.reason = r.value("reason", std::string());
  e.time_s = Number(r, "time_s");
  // An episode that never reached the set-point controller (no-ik, no-path from home) has
  // nothing of the zone measured: a failure, and no figures.
  e.measured = e.success || r.contains("min_arm_zone_distance_m");
  if (!e.measured) return e;
  e.min_arm_zone_distance_m = Number(r, "min_arm_zone_distance_m");
  e.min_arm_base_distance_m = Number(r, "min_arm_base_distance_m");
  e.base_travel_m = Number(r, "base_travel_m");
  e.min_joint_limit_margin_deg = Number(r, "min_joint_limit_margin_deg");
  e.peak_force_N = Number(r, "peak_force_N");
  return e;
}

// The setting (its axis values) of every episode of `suite`: the first axes.size() overrides of
// its group's setting.
std::vector<std::string> SettingOf(const Suite& suite, const SuiteEpisode& e, std::size_t axes) {
  const SuiteGroup& g = suite.groups[static_cast<std::size_t>(e.group)];
  const std::vector<ParamOverride>& o = g.settings[static_cast<std::size_t>(e.setting)].overrides;
  std::vector<std::string> values;
  for (std::size_t a = 0; a < axes && a < o.size(); ++a) values.push_back(o[a].value);
  return values;
}

// Throws UsageError for a line of another suite than `suite`.
void CheckSuite(const Suite& suite, const std::vector<nlohmann::ordered_json>& records) {
  for (const nlohmann::ordered_json& r : records)
    if (r.value("suite_hash", std::string()) != suite.hash)
      throw UsageError("a line of another suite (suite_hash " +
                       r.value("suite_hash", std::string("none")) + ", expected " + suite.hash +
                       "): give the same suites and settings as the run that wrote it");
}

// The settings in grid order (the last axis fastest) and their episodes from `records`
// (episodes of `suite`; `only_random`: of its random groups alone).
struct Pooled {
  std::vector<std::vector<std::string>> settings;
  std::vector<std::vector<TuneEpisode>> episodes;
};
Pooled Pool(const Suite& suite, const std::vector<nlohmann::ordered_json>& records,
            const std::vector<TuneAxis>& axes, bool only_random) {
  Pooled pooled;
  std::vector<std::size_t> at(axes.size(), 0);
  for (;;) {
    std::vector<std::string> values;
    for (std::size_t a = 0; a < axes.size(); ++a) values.push_back(axes[a].values[at[a]]);
    pooled.settings.push_back(values);
    std::size_t a = axes.size();
    while (a > 0 && ++at[a - 1] == axes[a - 1].values.size()) at[--a] = 0;
    if (a == 0) break;
  }
  std::map<std::vector<std::string>, std::size_t> index;
  for (std::size_t i = 0; i < pooled.settings.size(); ++i) index[pooled.settings[i]] = i;
  pooled.episodes.resize(pooled.settings.size());
  CheckSuite(suite, records);
  for (const nlohmann::ordered_json& r : records) {
    const long id = r.value("id", -1L);
    if (id < 0 || id >= static_cast<long>(suite.episodes.size()))
      throw UsageError("a line with id " + std::to_string(id) + ", not an episode of the suite");
    const SuiteEpisode& e = suite.episodes[static_cast<std::size_t>(id)];
    const SuiteGroup& g = suite.groups[static_cast<std::size_t>(e.group)];
    if (only_random && !g.mechanisms[static_cast<std::size_t>(e.mechanism)].random) continue;
    pooled.episodes[index.at(SettingOf(suite, e, axes.size()))].push_back(ReadEpisode(r));
  }
  return pooled;
}

// Records sorted by id, each id once (the later line of two, as --resume keeps).
std::vector<nlohmann::ordered_json> ById(std::vector<nlohmann::ordered_json> records) {
  std::map<long, nlohmann::ordered_json> by_id;
  for (nlohmann::ordered_json& r : records) {
    const long id = r.value("id", -1L);
    by_id[id] = std::move(r);
  }
  std::vector<nlohmann::ordered_json> out;
  for (auto& [id, r] : by_id) out.push_back(std::move(r));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Output.

std::string SettingName(const std::vector<TuneAxis>& axes, const std::vector<std::string>& values) {
  std::vector<std::string> parts;
  for (std::size_t a = 0; a < axes.size(); ++a) parts.push_back(axes[a].path + "=" + values[a]);
  return Joined(parts, ", ");
}

std::string Percent(double share) { return Formatted("%.1f%%", 100 * share); }

void PrintTable(const std::vector<TuneAxis>& axes, const std::vector<SettingStats>& stats,
                const std::optional<std::size_t>& recommended) {
  std::printf("%-3s", "#");
  for (const TuneAxis& a : axes) {
    const std::string last = a.path.substr(a.path.rfind('.') + 1);
    std::printf(" %12s", last.substr(0, 12).c_str());
  }
  std::printf(" %5s %21s %19s %15s %9s %9s %9s %9s %15s  %s\n", "n", "opened [95% CI]",
              "in zone [95% CI]", "depth med/max m", "p5 clr m", "travel m", "time s",
              "p5 jnt deg", "peak N med/max", "");
  for (std::size_t i = 0; i < stats.size(); ++i) {
    const SettingStats& s = stats[i];
    std::printf("%-3zu", i);
    for (const std::string& v : s.values) std::printf(" %12s", v.c_str());
    const std::string opened =
        Formatted("%.1f%%", 100 * s.success_rate()) + " [" +
        Formatted("%.1f", 100 * s.success_ci95.low) + "," +
        Formatted("%.1f", 100 * s.success_ci95.high) + "]";
    const std::string entered = Percent(s.entered_share()) + " [" +
                                Formatted("%.1f", 100 * s.entered_ci95.low) + "," +
                                Formatted("%.1f", 100 * s.entered_ci95.high) + "]";
    const std::string depth = s.median_depth_m ? Formatted("%.3f", *s.median_depth_m) + "/" +
                                                     Formatted("%.3f", *s.worst_depth_m)
                                               : "-";
    const std::string peak = Formatted("%.1f", s.median_peak_force_N) + "/" +
                             Formatted("%.1f", s.max_peak_force_N);
    std::string flags = s.pareto ? "pareto" : "";
    if (recommended == i) flags += flags.empty() ? "RECOMMENDED" : " RECOMMENDED";
    std::printf(" %5d %21s %19s %15s %9.3f %9.3f %9s %9.1f %15s  %s\n", s.episodes, opened.c_str(),
                entered.c_str(), depth.c_str(), s.p5_arm_base_distance_m, s.median_base_travel_m,
                Optional("%.3f", s.median_time_to_open_s).c_str(), s.p5_joint_margin_deg,
                peak.c_str(), flags.c_str());
  }
}

const char* kStatsHeader =
    "episodes,measured,successes,success_rate,success_low,success_high,entered,entered_share,"
    "entered_low,entered_high,median_depth_m,worst_depth_m,p5_arm_base_distance_m,"
    "min_arm_base_distance_m,median_base_travel_m,median_time_to_open_s,p5_joint_margin_deg,"
    "min_joint_margin_deg,median_peak_force_N,max_peak_force_N";

void PrintStatsCsv(std::FILE* f, const SettingStats& s) {
  std::fprintf(f, "%d,%d,%d,%.9g,%.9g,%.9g,%d,%.9g,%.9g,%.9g,%s,%s,%.9g,%.9g,%.9g,%s,%.9g,%.9g,%.9g,%.9g",
               s.episodes, s.measured, s.successes, s.success_rate(), s.success_ci95.low, s.success_ci95.high,
               s.entered, s.entered_share(), s.entered_ci95.low, s.entered_ci95.high,
               Optional("%.9g", s.median_depth_m).c_str(),
               Optional("%.9g", s.worst_depth_m).c_str(), s.p5_arm_base_distance_m,
               s.min_arm_base_distance_m, s.median_base_travel_m,
               Optional("%.9g", s.median_time_to_open_s).c_str(), s.p5_joint_margin_deg,
               s.min_joint_margin_deg, s.median_peak_force_N, s.max_peak_force_N);
}

std::FILE* OpenCsv(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write the CSV file '" + path + "'");
  return f;
}

void CloseCsv(std::FILE* f, const std::string& path) {
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok)
    throw std::runtime_error("cannot write the CSV file '" + path + "'");
}

void WriteCsv(const std::string& path, const std::vector<TuneAxis>& axes,
              const std::vector<SettingStats>& stats, const std::optional<std::size_t>& recommended,
              const TuneBounds& bounds, const std::string& suite) {
  std::FILE* f = OpenCsv(path);
  std::vector<std::string> paths;
  for (const TuneAxis& a : axes) paths.push_back(a.path);
  std::fprintf(f, "# suite: %s\n# axes: %s\n", suite.c_str(), Joined(paths, ",").c_str());
  std::fprintf(f,
               "# bounds: success >= %g, entered <= %g, p5 clearance >= %g m, p5 joint margin >= "
               "%g deg\n",
               bounds.min_success, bounds.max_entered, bounds.min_clearance_m,
               bounds.min_joint_margin_deg);
  std::fprintf(f, "setting,%s,%s,pareto,qualifies,recommended,failures\n", Joined(paths, ",").c_str(),
               kStatsHeader);
  for (std::size_t i = 0; i < stats.size(); ++i) {
    std::fprintf(f, "%zu,%s,", i, Joined(stats[i].values, ",").c_str());
    PrintStatsCsv(f, stats[i]);
    std::fprintf(f, ",%d,%d,%d,\"%s\"\n", stats[i].pareto ? 1 : 0,
                 Qualifies(stats[i], bounds) ? 1 : 0, recommended == i ? 1 : 0,
                 stats[i].failures.c_str());
  }
  CloseCsv(f, path);
}

void PrintRecommendation(const std::vector<TuneAxis>& axes, const std::vector<SettingStats>& stats,
                         const std::optional<std::size_t>& recommended,
                         const TuneBounds& bounds) {
  const std::string within = Formatted("%g", 100 * bounds.min_success) +
                             "% opened (--min-success), at most " +
                             Formatted("%g", 100 * bounds.max_entered) +
                             "% with the arm in the zone (--max-entered), the 5th percentile of "
                             "the arm-platform distance at least " +
                             Formatted("%.3f", bounds.min_clearance_m) +
                             " m (--min-clearance) and of the joint margin " +
                             Formatted("%g", bounds.min_joint_margin_deg) +
                             " deg (--min-joint-margin)";
  if (!recommended) {
    std::printf("No setting qualifies: none has at least %s.\n", within.c_str());
    return;
  }
  const SettingStats& s = stats[*recommended];
  int qualify = 0;
  for (const SettingStats& other : stats) qualify += Qualifies(other, bounds) ? 1 : 0;
  std::printf("Recommended: setting %zu, %s: opened %d of %d (%.1f%%, 95%% CI %.1f-%.1f%%), the "
              "arm in the zone in %d (%s, 95%% CI up to %.1f%%), median time to open %.3f s, "
              "5th-percentile arm-platform distance %.3f m.\n",
              *recommended, SettingName(axes, s.values).c_str(), s.successes, s.episodes,
              100 * s.success_rate(), 100 * s.success_ci95.low, 100 * s.success_ci95.high,
              s.entered, Percent(s.entered_share()).c_str(), 100 * s.entered_ci95.high,
              *s.median_time_to_open_s, s.p5_arm_base_distance_m);
  std::printf("  %d of %zu settings have at least %s; of those the lowest median time to open.\n",
              qualify, stats.size(), within.c_str());
}

// The training set's figures beside the held-out set's, on stdout and in `path`.
void ReportCheck(const std::string& path, const std::vector<std::string>& names,
                 const std::vector<SettingStats>& rows) {
  std::printf("\nThe recommendation on held-out random mechanisms, beside the training set:\n");
  std::printf("%-22s %6s %21s %19s %15s %9s %9s %15s\n", "", "n", "opened [95% CI]",
              "in zone [95% CI]", "depth med/max m", "p5 clr m", "time s", "peak N med/max");
  std::FILE* f = OpenCsv(path);
  std::fprintf(f, "set,%s\n", kStatsHeader);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const SettingStats& s = rows[i];
    std::printf("%-22s %6d %21s %19s %15s %9.3f %9s %15s\n", names[i].c_str(), s.episodes,
                (Percent(s.success_rate()) + " [" + Formatted("%.1f", 100 * s.success_ci95.low) +
                 "," + Formatted("%.1f", 100 * s.success_ci95.high) + "]")
                    .c_str(),
                (Percent(s.entered_share()) + " [" + Formatted("%.1f", 100 * s.entered_ci95.low) +
                 "," + Formatted("%.1f", 100 * s.entered_ci95.high) + "]")
                    .c_str(),
                (s.median_depth_m ? Formatted("%.3f", *s.median_depth_m) + "/" +
                                        Formatted("%.3f", *s.worst_depth_m)
                                  : std::string("-"))
                    .c_str(),
                s.p5_arm_base_distance_m, Optional("%.3f", s.median_time_to_open_s).c_str(),
                (Formatted("%.1f", s.median_peak_force_N) + "/" +
                 Formatted("%.1f", s.max_peak_force_N))
                    .c_str());
    std::fprintf(f, "%s,", names[i].c_str());
    PrintStatsCsv(f, s);
    std::fprintf(f, "\n");
  }
  CloseCsv(f, path);
}

// Writes `yaml` to `path` (a header naming what made it first) and loads it as a suite.
Suite WriteAndLoadSuite(const std::string& path, const std::string& yaml) {
  WriteFileDurably(path,
                   "# Written by `ajar tune-zone` (bench/tune_zone.h); `ajar bench` runs it as "
                   "well.\n" +
                       yaml + "\n");
  return LoadSuite(path);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The pure parts.

ParsedList<double> ParseNumberList(const std::string& text, const std::string& flag, double lowest,
                                   double highest, const std::string& unit) {
  ParsedList<double> list;
  const std::string expected = flag + ": expected a comma-separated list of numbers in [" +
                               Formatted("%g", lowest) + ", " + Formatted("%g", highest) + "] " +
                               unit;
  if (Trimmed(text).empty()) {
    list.error = expected + ", got an empty list";
    return list;
  }
  for (const std::string& part : SplitAtCommas(text)) {
    const std::string entry = Trimmed(part);
    char* end = nullptr;
    const double value = std::strtod(entry.c_str(), &end);
    if (entry.empty() || *end != '\0' || !std::isfinite(value) || value < lowest ||
        value > highest) {
      list.error = expected + ", got '" + entry + "' in '" + text + "'";
      return list;
    }
    if (std::find(list.values.begin(), list.values.end(), value) != list.values.end()) {
      list.error = flag + ": '" + entry + "' appears twice in '" + text + "'";
      return list;
    }
    list.values.push_back(value);
  }
  return list;
}

ParsedList<std::string> ParseNameList(const std::string& text, const std::string& flag) {
  ParsedList<std::string> list;
  for (const std::string& part : SplitAtCommas(text)) {
    const std::string name = Trimmed(part);
    if (name.empty()) {
      list.error =
          flag + ": expected a comma-separated list of names, got an empty entry in '" + text + "'";
      return list;
    }
    if (std::find(list.values.begin(), list.values.end(), name) != list.values.end()) {
      list.error = flag + ": '" + name + "' appears twice in '" + text + "'";
      return list;
    }
    list.values.push_back(name);
  }
  if (list.values.empty())
    list.error = flag + ": expected a comma-separated list of names, got none";
  return list;
}

std::optional<TuneAxis> ParseVary(const std::string& text, std::string* error) {
  const std::string expected =
      "--vary: expected PATH=v1,v2,... (a dotted path of the parameter file, say "
      "mobile.base.repulsion.influence_m=0.1,0.2), got '" + text + "'";
  const auto equals = text.find('=');
  if (equals == std::string::npos) {
    *error = expected;
    return std::nullopt;
  }
  TuneAxis axis;
  axis.path = Trimmed(text.substr(0, equals));
  bool good = !axis.path.empty() && axis.path.front() != '.' && axis.path.back() != '.' &&
              axis.path.find("..") == std::string::npos;
  for (const char c : axis.path)
    good = good && (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.');
  if (!good) {
    *error = expected + ": the path must be names of letters, digits and '_' between dots";
    return std::nullopt;
  }
  const ParsedList<std::string> values = ParseNameList(text.substr(equals + 1), "--vary " + axis.path);
  if (!values.error.empty()) {
    *error = values.error;
    return std::nullopt;
  }
  axis.values = values.values;
  return axis;
}

double Quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double t = position - static_cast<double>(below);
  return values[below] + t * (values[above] - values[below]);
}

SettingStats Summarize(std::vector<std::string> values, const std::vector<TuneEpisode>& episodes) {
  SettingStats s;
  s.values = std::move(values);
  s.episodes = static_cast<int>(episodes.size());
  std::vector<double> depths, clearances, travels, times, joints, forces;
  std::map<std::string, int> reasons;
  for (const TuneEpisode& e : episodes) {
    if (e.success) {
      ++s.successes;
      times.push_back(e.time_s);
    } else {
      ++reasons[e.reason];
    }
    if (!e.measured) continue;
    ++s.measured;
    if (e.min_arm_zone_distance_m < 0) {
      ++s.entered;
      depths.push_back(-e.min_arm_zone_distance_m);
    }
    clearances.push_back(e.min_arm_base_distance_m);
    travels.push_back(e.base_travel_m);
    joints.push_back(e.min_joint_limit_margin_deg);
    forces.push_back(e.peak_force_N);
  }
  s.success_ci95 = WilsonInterval(s.successes, s.episodes);
  s.entered_ci95 = WilsonInterval(s.entered, s.episodes);
  if (s.measured == 0) {
    for (const auto& [reason, count] : reasons)
      s.failures += (s.failures.empty() ? "" : "; ") + reason + " x" + std::to_string(count);
    return s;
  }
  if (!depths.empty()) {
    s.median_depth_m = Median(depths);
    s.worst_depth_m = *std::max_element(depths.begin(), depths.end());
  }
  s.p5_arm_base_distance_m = Quantile(clearances, 0.05);
  s.min_arm_base_distance_m = *std::min_element(clearances.begin(), clearances.end());
  s.median_base_travel_m = *Median(travels);
  s.median_time_to_open_s = Median(times);
  s.p5_joint_margin_deg = Quantile(joints, 0.05);
  s.min_joint_margin_deg = *std::min_element(joints.begin(), joints.end());
  s.median_peak_force_N = *Median(forces);
  s.max_peak_force_N = *std::max_element(forces.begin(), forces.end());
  for (const auto& [reason, count] : reasons)
    s.failures += (s.failures.empty() ? "" : "; ") + reason + " x" + std::to_string(count);
  return s;
}

void MarkPareto(std::vector<SettingStats>* settings) {
  bool any_time = false;
  for (const SettingStats& s : *settings) any_time = any_time || s.median_time_to_open_s;
  for (SettingStats& s : *settings) {
    if (!s.median_time_to_open_s) {
      s.pareto = !any_time;
      continue;
    }
    s.pareto = true;
    for (const SettingStats& o : *settings) {
      if (!o.median_time_to_open_s) continue;
      const bool no_worse = o.p5_arm_base_distance_m >= s.p5_arm_base_distance_m &&
                            *o.median_time_to_open_s <= *s.median_time_to_open_s;
      const bool better = o.p5_arm_base_distance_m > s.p5_arm_base_distance_m ||
                          *o.median_time_to_open_s < *s.median_time_to_open_s;
      if (no_worse && better) s.pareto = false;
    }
  }
}

bool Qualifies(const SettingStats& s, const TuneBounds& bounds) {
  return s.measured > 0 && s.median_time_to_open_s && s.success_rate() >= bounds.min_success &&
         s.entered_share() <= bounds.max_entered &&
         s.p5_arm_base_distance_m >= bounds.min_clearance_m &&
         s.p5_joint_margin_deg >= bounds.min_joint_margin_deg;
}

std::optional<std::size_t> Recommend(const std::vector<SettingStats>& settings,
                                     const TuneBounds& bounds) {
  // Larger is better, in this order, among settings as fast as each other.
  const auto preference = [](const SettingStats& x) {
    return std::tuple(-x.entered_share(), x.p5_arm_base_distance_m, x.success_rate());
  };
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const SettingStats& s = settings[i];
    if (!Qualifies(s, bounds)) continue;
    if (!best) {
      best = i;
      continue;
    }
    const SettingStats& b = settings[*best];
    const double faster_s = *b.median_time_to_open_s - *s.median_time_to_open_s;
    if (faster_s > kTimeTie_s ||
        (std::abs(faster_s) <= kTimeTie_s && preference(s) >= preference(b)))
      best = i;
  }
  return best;
}

std::string TuningSuiteYaml(const std::vector<std::string>& suite_paths,
                            const std::vector<TuneAxis>& axes, const std::string& out_dir,
                            const std::string& name, int held_out_count) {
  YAML::Node out;
  out["name"] = name;
  YAML::Node groups(YAML::NodeType::Sequence);
  for (const std::string& path : suite_paths) {
    const YAML::Node suite = config::LoadYamlFile(path);
    const YAML::Node list = suite["groups"];
    if (!suite.IsMap() || !list || !list.IsSequence())
      throw ConfigError(path, 0, ConfigProblem{"groups", "", "a suite file (bench/suites/README.md)",
                                               "is no suite: it has no 'groups' list"});
    const std::string prefix =
        suite_paths.size() > 1 ? (suite["name"] ? suite["name"].as<std::string>() : path) + "/"
                               : "";
    for (std::size_t i = 0; i < list.size(); ++i) {
      YAML::Node g = YAML::Clone(list[i]);
      if (!g.IsMap()) continue;  // LoadSuite names it
      const bool random = static_cast<bool>(g["random_mechanisms"]);
      if (held_out_count > 0) {
        if (!random) continue;
        YAML::Node r = g["random_mechanisms"];
        if (!r.IsMap() || !r["first_seed"] || !r["count"]) continue;
        const unsigned long long first = std::stoull(r["first_seed"].as<std::string>());
        const unsigned long long count = std::stoull(r["count"].as<std::string>());
        r["first_seed"] = std::to_string(first + count);
        r["count"] = held_out_count;
      }
      if (g["name"]) g["name"] = prefix + g["name"].as<std::string>();
      for (const char* field : {"world", "params", "random_ranges"})
        if (g[field] && g[field].IsScalar())
          g[field] = RelativeTo(path, g[field].as<std::string>(), out_dir);
      YAML::Node grid(YAML::NodeType::Map);
      for (const TuneAxis& a : axes) {
        const YAML::Node own = list[i]["grid"];
        if (own && own.IsMap() && own[a.path]) {
          const int line = own[a.path].Mark().line + 1;
          throw ConfigError(path, line,
                            ConfigProblem{"groups[" + std::to_string(i) + "].grid." + a.path, "",
                                          "a path tune-zone does not vary",
                                          "group '" + g["name"].as<std::string>("?") +
                                              "' varies " + a.path +
                                              " itself: leave it to the tuning's axes"});
        }
        YAML::Node values(YAML::NodeType::Sequence);
        for (const std::string& v : a.values) values.push_back(v);
        values.SetStyle(YAML::EmitterStyle::Flow);
        grid[a.path] = values;
      }
      if (g["grid"] && g["grid"].IsMap())
        for (const auto& entry : g["grid"]) grid[entry.first] = entry.second;
      if (grid.size() > 0) g["grid"] = grid;
      groups.push_back(g);
    }
  }
  out["groups"] = groups;
  YAML::Emitter emitter;
  emitter << out;
  return emitter.c_str();
}

// ---------------------------------------------------------------------------------------------
// The command.

TuneZoneCommand::TuneZoneCommand(CLI::App* app) {
  command_ = app->add_subcommand(
      "tune-zone",
      "Sweep the base law's critical zone (margin, field gain, any mobile.* path) over a task "
      "distribution: success, zone entries, clearance, time to open; a recommendation checked "
      "on held-out random mechanisms (bench/tune_zone.h)");
  CLI::Option* suites =
      command_
          ->add_option("--suite", suite_paths_,
                       "Suite files of tasks (bench/suites/README.md); default " AJAR_TUNE_ZONE_SUITE)
          ->check(CLI::ExistingFile);
  CLI::Option* world =
      command_
          ->add_option("--world", world_path_,
                       "Instead of suites: the mechanisms of this world file (a mobile robot's)")
          ->check(CLI::ExistingFile)
          ->excludes(suites);
  command_->add_option("--params", params_path_, "With --world: its parameter file")
      ->check(CLI::ExistingFile)
      ->needs(world);
  command_->add_option("--mechanisms", mechanisms_,
                       "With --world: its mechanisms, comma-separated (default: all)")
      ->needs(world);
  command_->add_option("--vary", vary_,
                       "An axis of the settings: PATH=v1,v2,... (a dotted path of the parameter "
                       "file); repeatable. Without one, --margins x --gains")
      ->type_name("PATH=V,...");
  command_->add_option("--margins", margins_,
                       "mobile.zone.margin_m values, m, comma-separated (an axis unless --vary "
                       "is given and --margins is not)")
      ->capture_default_str();
  command_
      ->add_option("--gains", gains_,
                   "mobile.base.repulsion.gain_m_per_s values, m/s, comma-separated (as --margins)")
      ->capture_default_str();
  command_
      ->add_option("--held-out", held_out_,
                   "Random mechanisms per random group the recommendation is checked on, from "
                   "the seeds after the training ones; 0: no check")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  command_->add_option("--min-success", min_success_, "The recommendation's least success rate")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  command_
      ->add_option("--max-entered", max_entered_,
                   "The recommendation's largest share of episodes with the arm in the zone")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  command_
      ->add_option("--min-clearance", min_clearance_m_,
                   "The recommendation's least 5th-percentile arm-platform distance, m")
      ->capture_default_str();
  command_
      ->add_option("--min-joint-margin", min_joint_margin_deg_,
                   "The recommendation's least 5th-percentile distance of the joints from their "
                   "limits, deg")
      ->capture_default_str();
  command_->add_option("--jobs", jobs_, "Episodes run at once (default: the hardware's threads)")
      ->check(CLI::Range(1, 4096));
  CLI::Option* resume = command_->add_flag(
      "--resume", resume_, "Keep the episodes the outputs hold and run only the others");
  command_->add_flag("--force", force_, "Overwrite outputs that hold lines already")
      ->excludes(resume);
  CLI::Option* shard =
      command_
          ->add_option("--shard", shard_,
                       "Run only the training episodes with id mod N == i, into "
                       "tune_zone.shard-i-of-N.jsonl, and stop (summarize with --lines)")
          ->type_name("i/N")
          ->check([](const std::string& text) {
            return ParseShard(text) ? std::string()
                                    : "expected i/N with whole numbers 0 <= i < N, got '" + text +
                                          "'";
          });
  command_
      ->add_option("--lines", lines_,
                   "Summarize these JSON-lines files of the training sweep (its shards') "
                   "instead of running it")
      ->check(CLI::ExistingFile)
      ->excludes(shard)
      ->excludes(resume);
  command_->add_flag("--quiet", quiet_, "No progress on stderr");
  command_
      ->add_option("--out-dir", out_dir_,
                   "Where the suites, JSON lines, tune_zone.csv and tune_zone.png go")
      ->capture_default_str();
}

int TuneZoneCommand::Run() const {
  const auto usage = [](const std::string& message) {
    std::cerr << "ajar tune-zone: " << message << "\n";
    return kExitUsage;
  };
  // The axes: --margins and --gains (unless only --vary is given), then --vary's.
  std::vector<TuneAxis> axes;
  const bool varied = !vary_.empty();
  const auto number_axis = [&](const std::string& text, const char* flag, double highest,
                               const char* unit, const char* path) -> std::string {
    const ParsedList<double> list = ParseNumberList(text, flag, 0, highest, unit);
    if (!list.error.empty()) return list.error;
    TuneAxis axis{path, {}};
    for (const std::string& part : SplitAtCommas(text)) axis.values.push_back(Trimmed(part));
    axes.push_back(axis);
    return "";
  };
  if (!varied || command_->count("--margins") > 0)
    if (const std::string e = number_axis(margins_, "--margins", kMaxMargin_m, "m", kMarginPath);
        !e.empty())
      return usage(e);
  if (!varied || command_->count("--gains") > 0)
    if (const std::string e = number_axis(gains_, "--gains", kMaxGain_m_per_s, "m/s", kGainPath);
        !e.empty())
      return usage(e);
  for (const std::string& text : vary_) {
    std::string error;
    const std::optional<TuneAxis> axis = ParseVary(text, &error);
    if (!axis) return usage(error);
    axes.push_back(*axis);
  }
  for (std::size_t a = 0; a < axes.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (axes[a].path == axes[b].path)
        return usage(axes[a].path + " is varied twice (--vary, --margins, --gains)");
  if (!std::isfinite(min_clearance_m_) || min_clearance_m_ < 0)
    return usage("--min-clearance: expected a distance >= 0 m, got " +
                 Formatted("%g", min_clearance_m_));
  if (!std::isfinite(min_joint_margin_deg_))
    return usage("--min-joint-margin: expected a finite angle in deg, got " +
                 Formatted("%g", min_joint_margin_deg_));
  const TuneBounds bounds{min_success_, max_entered_, min_clearance_m_, min_joint_margin_deg_};

  fs::create_directories(out_dir_);
  const auto in_dir = [this](const std::string& file) {
    return (fs::path(out_dir_) / file).string();
  };
  // The task suites: --suite, or one of --world's mechanisms, or the shipped tuning suite.
  std::vector<std::string> suite_paths = suite_paths_;
  if (!world_path_.empty()) {
    const config::WorldSpec world = config::LoadWorldFile(world_path_, params_path_);
    std::string names = "all";
    if (!mechanisms_.empty()) {
      const ParsedList<std::string> list = ParseNameList(mechanisms_, "--mechanisms");
      if (!list.error.empty()) return usage(list.error);
      for (const std::string& n : list.values)
        if (!world.FindMechanism(n)) return usage("--mechanisms: " + NoSuchMechanism(world_path_, n));
      names = "[" + Joined(list.values, ", ") + "]";
    }
    const std::string path = in_dir("tune_zone.world_suite.yaml");
    std::string text = "# `ajar tune-zone --world`'s tasks.\nname: world\ngroups:\n  - name: world\n"
                       "    world: " + fs::absolute(world_path_).lexically_normal().string() + "\n";
    if (!params_path_.empty())
      text += "    params: " + fs::absolute(params_path_).lexically_normal().string() + "\n";
    text += "    mechanisms: " + names + "\n    seeds: 1\n";
    WriteFileDurably(path, text);
    suite_paths = {path};
  }
  if (suite_paths.empty()) suite_paths = {AJAR_TUNE_ZONE_SUITE};

  const Suite suite = WriteAndLoadSuite(in_dir("tune_zone.suite.yaml"),
                                        TuningSuiteYaml(suite_paths, axes, out_dir_, "tune_zone", 0));
  bool has_random = false;
  for (const SuiteGroup& g : suite.groups) {
    const config::WorldSpec& w = *g.mechanisms.front().world;
    if (!w.robot.mobile_base || !w.params.mobile)
      return usage("group '" + g.name + "' (" + g.world +
                   "): its robot has no mobile base, so no critical zone (try worlds/mobile.yaml)");
    has_random = has_random || g.mechanisms.front().random != nullptr;
  }

  SuiteSweepRequest request;
  request.command = "ajar tune-zone";
  request.mode = resume_ ? OutputMode::kResume : force_ ? OutputMode::kForce : OutputMode::kNew;
  request.options.jobs =
      jobs_ > 0 ? jobs_ : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  request.quiet = quiet_;
  std::vector<std::string> training_files = lines_;
  try {
    if (lines_.empty()) {
      if (!shard_.empty()) {
        request.shard = *ParseShard(shard_);
        request.out_path = in_dir("tune_zone.shard-" + std::to_string(request.shard.index) +
                                  "-of-" + std::to_string(request.shard.count) + ".jsonl");
        const int stopped = RunSuiteSweep(suite, request);
        if (stopped == 0)
          std::printf("Shard %s written to %s; when every shard is done, summarize with "
                      "--lines and the shards' files (the same suites and settings).\n",
                      shard_.c_str(), request.out_path.c_str());
        return stopped;
      }
      request.out_path = in_dir("tune_zone.jsonl");
      if (const int stopped = RunSuiteSweep(suite, request); stopped != 0) return stopped;
      training_files = {request.out_path};
    }
    const std::vector<nlohmann::ordered_json> records =
        ById(ReadSweepRecords(training_files, "ajar tune-zone", std::cerr));
    CheckSuite(suite, records);
    if (records.size() != suite.episodes.size())
      return usage("the lines hold " + std::to_string(records.size()) + " of the suite's " +
                   std::to_string(suite.episodes.size()) + " episodes: run the missing ones (" +
                   (lines_.empty() ? "--resume" : "every shard") + ") first");
    const Pooled pooled = Pool(suite, records, axes, false);
    std::vector<SettingStats> stats;
    for (std::size_t i = 0; i < pooled.settings.size(); ++i)
      stats.push_back(Summarize(pooled.settings[i], pooled.episodes[i]));
    MarkPareto(&stats);
    const std::optional<std::size_t> recommended = Recommend(stats, bounds);

    std::printf("tune-zone: %zu settings x %zu tasks (%zu groups of %s), %zu episodes\n",
                stats.size(), suite.episodes.size() / stats.size(), suite.groups.size(),
                Joined(suite_paths, ", ").c_str(), suite.episodes.size());
    PrintTable(axes, stats, recommended);
    PrintRecommendation(axes, stats, recommended, bounds);
    const std::string csv_path = in_dir("tune_zone.csv");
    WriteCsv(csv_path, axes, stats, recommended, bounds, suite.path);

    if (recommended && held_out_ > 0 && has_random) {
      std::vector<TuneAxis> chosen;
      for (std::size_t a = 0; a < axes.size(); ++a)
        chosen.push_back({axes[a].path, {stats[*recommended].values[a]}});
      const Suite held_out =
          WriteAndLoadSuite(in_dir("tune_zone_held_out.suite.yaml"),
                            TuningSuiteYaml(suite_paths, chosen, out_dir_, "tune_zone_held_out",
                                            held_out_));
      SuiteSweepRequest check = request;
      check.shard = Shard{};
      check.out_path = in_dir("tune_zone_held_out.jsonl");
      if (!lines_.empty() && !resume_ && !force_) check.mode = OutputMode::kResume;
      if (const int stopped = RunSuiteSweep(held_out, check); stopped != 0) return stopped;
      const std::vector<nlohmann::ordered_json> checked =
          ById(ReadSweepRecords({check.out_path}, "ajar tune-zone", std::cerr));
      const Pooled training_random = Pool(suite, records, axes, true);
      const Pooled held = Pool(held_out, checked, chosen, false);
      const std::size_t r = *recommended;
      std::vector<std::string> names{"training (all)", "training (random)"};
      std::vector<SettingStats> rows{stats[r],
                                     Summarize(stats[r].values, training_random.episodes[r])};
      if (!held.episodes[0].empty()) {
        names.push_back("held out (random)");
        rows.push_back(Summarize(stats[r].values, held.episodes[0]));
      }
      ReportCheck(in_dir("tune_zone_check.csv"), names, rows);
    }
    std::fflush(stdout);
    return DrawFigure("ajar tune-zone", "tune_zone.py", csv_path, in_dir("tune_zone.png"));
  } catch (const UsageError& e) {
    return usage(e.what());
  }
}

}  // namespace ajar::bench
