#include "tune_zone.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "ajar/config/world_file.h"
#include "cli_conventions.h"
#include "plot_script.h"

namespace ajar::bench {
namespace {

// The world-file ranges of the two swept fields (worlds/README.md, `mobile.zone.margin_m` and
// `mobile.base.repulsion.gain_m_per_s`).
constexpr double kMaxMargin_m = 2.0;
constexpr double kMaxGain_m_per_s = 10.0;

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

bool Qualifies(const SettingSummary& s, const SafetyBounds& bounds) {
  return s.tasks > 0 && s.successes == s.tasks &&
         s.min_arm_base_distance_m >= bounds.min_clearance_m &&
         s.min_joint_limit_margin_deg >= bounds.min_joint_margin_deg;
}

// The episodes of every setting (a world each) on every mechanism, on `jobs` threads:
// results[setting * mechanisms.size() + task]. Rethrows the first exception in that order.
std::vector<sim::EpisodeResult> RunEpisodes(const std::vector<config::WorldSpec>& worlds,
                                            const std::vector<int>& mechanisms, int jobs) {
  const std::size_t tasks = mechanisms.size();
  const std::size_t count = worlds.size() * tasks;
  std::vector<sim::EpisodeResult> results(count);
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  const auto work = [&]() {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        results[i] =
            sim::RunEpisode(worlds[i / tasks], mechanisms[i % tasks], sim::EpisodeOptions{});
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  const std::size_t workers = std::min(count, static_cast<std::size_t>(std::max(jobs, 1)));
  for (std::size_t t = 0; t < workers; ++t) threads.emplace_back(work);
  for (std::thread& thread : threads) thread.join();
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
  return results;
}

std::string FormattedTime(const char* format, const std::optional<double>& time_s) {
  return time_s ? Formatted(format, *time_s) : "";
}

void WriteCsv(const std::string& path, const std::vector<SettingSummary>& summaries,
              const std::optional<std::size_t>& recommended) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write the CSV file '" + path + "'");
  std::fprintf(f,
               "margin_m,gain_m_per_s,tasks,successes,success_rate,min_arm_base_distance_m,"
               "min_arm_zone_distance_m,mean_base_travel_m,mean_time_to_open_s,"
               "min_joint_limit_margin_deg,recommended,failed\n");
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    const SettingSummary& s = summaries[i];
    std::fprintf(f, "%.9g,%.9g,%d,%d,%.9g,%.9g,%.9g,%.9g,%s,%.9g,%d,\"%s\"\n", s.setting.margin_m,
                 s.setting.gain_m_per_s, s.tasks, s.successes, s.success_rate(),
                 s.min_arm_base_distance_m, s.min_arm_zone_distance_m, s.mean_base_travel_m,
                 FormattedTime("%.9g", s.mean_time_to_open_s).c_str(), s.min_joint_limit_margin_deg,
                 recommended == i ? 1 : 0, s.failures.c_str());
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok)
    throw std::runtime_error("cannot write the CSV file '" + path + "'");
}

void PrintTable(const std::vector<SettingSummary>& summaries) {
  std::printf("%9s %9s %7s %15s %11s %14s %15s %14s  %s\n", "margin_m", "gain_m/s", "opened",
              "min_arm_base_m", "min_zone_m", "base_travel_m", "time_to_open_s", "min_joint_deg",
              "failed");
  for (const SettingSummary& s : summaries) {
    const std::string opened = std::to_string(s.successes) + "/" + std::to_string(s.tasks);
    std::printf("%9.3f %9.3f %7s %15.3f %11.3f %14.3f %15s %14.1f  %s\n", s.setting.margin_m,
                s.setting.gain_m_per_s, opened.c_str(), s.min_arm_base_distance_m,
                s.min_arm_zone_distance_m, s.mean_base_travel_m,
                FormattedTime("%.3f", s.mean_time_to_open_s).c_str(), s.min_joint_limit_margin_deg,
                s.failures.c_str());
  }
}

void PrintRecommendation(const std::vector<SettingSummary>& summaries,
                         const std::optional<std::size_t>& recommended,
                         const SafetyBounds& bounds) {
  if (!recommended) {
    std::printf(
        "No setting qualifies: none opened every task with the arm at least %.3f m from the "
        "platform (--min-clearance) and every joint at least %.1f deg from its limits "
        "(--min-joint-margin).\n",
        bounds.min_clearance_m, bounds.min_joint_margin_deg);
    return;
  }
  const SettingSummary& s = summaries[*recommended];
  int qualify = 0, as_fast = 0;
  for (const SettingSummary& other : summaries) {
    if (!Qualifies(other, bounds)) continue;
    ++qualify;
    if (std::abs(*other.mean_time_to_open_s - *s.mean_time_to_open_s) <= kTimeTie_s) ++as_fast;
  }
  std::printf(
      "Recommended: margin %.3f m, gain %.3f m/s: every task opened in %.3f s on average, the arm "
      "at least %.3f m from the platform, every joint %.1f deg from its limits.\n",
      s.setting.margin_m, s.setting.gain_m_per_s, *s.mean_time_to_open_s, s.min_arm_base_distance_m,
      s.min_joint_limit_margin_deg);
  std::printf(
      "  %d of %zu settings are within --min-clearance %.3f m and --min-joint-margin %.1f "
      "deg; %d of those are as fast",
      qualify, summaries.size(), bounds.min_clearance_m, bounds.min_joint_margin_deg, as_fast);
  if (as_fast > 1)
    std::printf(
        " (of those: a zone the arm never entered, then the most clearance, the widest margin, "
        "the strongest field)");
  std::printf(".\n");
}

// One summary per setting of `results` (setting-major, `tasks` episodes each).
std::vector<SettingSummary> SummarizeSettings(const std::vector<ZoneSetting>& settings,
                                              const std::vector<sim::EpisodeResult>& results,
                                              std::size_t tasks) {
  std::vector<SettingSummary> summaries;
  for (std::size_t s = 0; s < settings.size(); ++s) {
    const auto first = results.begin() + static_cast<std::ptrdiff_t>(s * tasks);
    summaries.push_back(Summarize(
        settings[s],
        std::vector<sim::EpisodeResult>(first, first + static_cast<std::ptrdiff_t>(tasks))));
  }
  return summaries;
}

}  // namespace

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

SettingSummary Summarize(const ZoneSetting& setting,
                         const std::vector<sim::EpisodeResult>& results) {
  SettingSummary s;
  s.setting = setting;
  s.tasks = static_cast<int>(results.size());
  s.min_arm_base_distance_m = std::numeric_limits<double>::infinity();
  s.min_arm_zone_distance_m = std::numeric_limits<double>::infinity();
  s.min_joint_limit_margin_deg = std::numeric_limits<double>::infinity();
  double travel_sum_m = 0, time_sum_s = 0;
  for (const sim::EpisodeResult& r : results) {
    s.min_arm_base_distance_m = std::min(s.min_arm_base_distance_m, r.min_arm_base_distance_m);
    s.min_arm_zone_distance_m = std::min(s.min_arm_zone_distance_m, r.min_arm_zone_distance_m);
    s.min_joint_limit_margin_deg =
        std::min(s.min_joint_limit_margin_deg, r.min_joint_limit_margin_deg);
    travel_sum_m += r.base_travel_m;
    if (r.success) {
      ++s.successes;
      time_sum_s += r.time_s;
    } else {
      s.failures += (s.failures.empty() ? "" : "; ") + r.mechanism + ": " + r.reason;
    }
  }
  s.mean_base_travel_m = travel_sum_m / s.tasks;
  if (s.successes > 0) s.mean_time_to_open_s = time_sum_s / s.successes;
  return s;
}

std::optional<std::size_t> Recommend(const std::vector<SettingSummary>& summaries,
                                     const SafetyBounds& bounds) {
  // Larger is better, in this order, among settings as fast as each other.
  const auto preference = [](const SettingSummary& x) {
    return std::tuple(x.min_arm_zone_distance_m >= 0, x.min_arm_base_distance_m, x.setting.margin_m,
                      x.setting.gain_m_per_s);
  };
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    const SettingSummary& s = summaries[i];
    if (!Qualifies(s, bounds)) continue;
    if (!best) {
      best = i;
      continue;
    }
    const SettingSummary& b = summaries[*best];
    const double faster_s = *b.mean_time_to_open_s - *s.mean_time_to_open_s;
    if (faster_s > kTimeTie_s ||
        (std::abs(faster_s) <= kTimeTie_s && preference(s) > preference(b)))
      best = i;
  }
  return best;
}

TuneZoneCommand::TuneZoneCommand(CLI::App* app) : world_path_(AJAR_MOBILE_WORLD) {
  command_ = app->add_subcommand(
      "tune-zone",
      "Sweep the critical zone's margin and its repelling field's gain over a set of "
      "tasks: success, clearance, base travel, time to open (bench/tune_zone.h)");
  command_->add_option("--world", world_path_, "World file (YAML) of a mobile robot")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  command_->add_option("--params", params_path_, "Controller parameter file (default: the world's)")
      ->check(CLI::ExistingFile);
  command_->add_option("--mechanisms", mechanisms_,
                       "The tasks: mechanisms of the world, comma-separated (default: all)");
  command_->add_option("--margins", margins_, "mobile.zone.margin_m values, m, comma-separated")
      ->capture_default_str();
  command_
      ->add_option("--gains", gains_,
                   "mobile.base.repulsion.gain_m_per_s values, m/s, comma-separated")
      ->capture_default_str();
  command_
      ->add_option("--min-clearance", min_clearance_m_,
                   "The recommendation's least arm-platform distance, m")
      ->capture_default_str();
  command_
      ->add_option("--min-joint-margin", min_joint_margin_deg_,
                   "The recommendation's least distance of every joint from its limits, deg")
      ->capture_default_str();
  command_->add_option("--jobs", jobs_, "Episodes run at once (default: the hardware's threads)")
      ->check(CLI::Range(1, 1024));
  command_->add_option("--out-dir", out_dir_, "Where tune_zone.csv and tune_zone.png go")
      ->capture_default_str();
}

std::string TuneZoneCommand::TaskIndices(const config::WorldSpec& world,
                                         std::vector<int>* mechanisms) const {
  if (mechanisms_.empty()) {
    for (int i = 0; i < static_cast<int>(world.mechanisms.size()); ++i) mechanisms->push_back(i);
    return "";
  }
  const ParsedList<std::string> names = ParseNameList(mechanisms_, "--mechanisms");
  if (!names.error.empty()) return names.error;
  for (const std::string& name : names.values) {
    const std::optional<int> found = world.FindMechanism(name);
    if (!found) return "--mechanisms: " + NoSuchMechanism(world_path_, name);
    mechanisms->push_back(*found);
  }
  return "";
}

int TuneZoneCommand::Run() const {
  const auto usage = [](const std::string& message) {
    std::cerr << "ajar tune-zone: " << message << "\n";
    return kExitUsage;
  };
  const ParsedList<double> margins = ParseNumberList(margins_, "--margins", 0, kMaxMargin_m, "m");
  if (!margins.error.empty()) return usage(margins.error);
  const ParsedList<double> gains = ParseNumberList(gains_, "--gains", 0, kMaxGain_m_per_s, "m/s");
  if (!gains.error.empty()) return usage(gains.error);
  if (!std::isfinite(min_clearance_m_) || min_clearance_m_ < 0)
    return usage("--min-clearance: expected a distance >= 0 m, got " +
                 Formatted("%g", min_clearance_m_));
  if (!std::isfinite(min_joint_margin_deg_))
    return usage("--min-joint-margin: expected a finite angle in deg, got " +
                 Formatted("%g", min_joint_margin_deg_));

  const config::WorldSpec world = config::LoadWorldFile(world_path_, params_path_);
  if (!world.robot.mobile_base || !world.params.mobile)
    return usage("the robot of " + world_path_ +
                 " has no mobile base: the critical zone is the "
                 "mobile manipulator's (try --world worlds/mobile.yaml)");
  if (!world.params.mobile->base.enabled)
    return usage("the parameters of " + world_path_ + " (" + world.params_path +
                 ") hold the base " +
                 "still (mobile.base.enabled: false): the zone's field would never act");
  std::vector<int> mechanisms;
  if (const std::string error = TaskIndices(world, &mechanisms); !error.empty())
    return usage(error);

  std::vector<ZoneSetting> settings;
  std::vector<config::WorldSpec> worlds;
  for (const double margin_m : margins.values) {
    for (const double gain_m_per_s : gains.values) {
      settings.push_back({margin_m, gain_m_per_s});
      config::WorldSpec& copy = worlds.emplace_back(world);
      copy.params.mobile->zone.margin_m = margin_m;
      copy.params.mobile->base.repulsion.gain_m_per_s = gain_m_per_s;
    }
  }
  const int jobs =
      jobs_ > 0 ? jobs_ : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string task_names;
  for (const int m : mechanisms)
    task_names += (task_names.empty() ? "" : ", ") + world.mechanisms[m].name;
  std::printf("tune-zone: %s, %zu tasks (%s) x %zu settings\n", world_path_.c_str(),
              mechanisms.size(), task_names.c_str(), settings.size());
  std::fflush(stdout);

  const auto wall_start = std::chrono::steady_clock::now();
  const std::vector<sim::EpisodeResult> results = RunEpisodes(worlds, mechanisms, jobs);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const std::vector<SettingSummary> summaries =
      SummarizeSettings(settings, results, mechanisms.size());
  const SafetyBounds bounds{min_clearance_m_, min_joint_margin_deg_};
  const std::optional<std::size_t> recommended = Recommend(summaries, bounds);

  PrintTable(summaries);
  PrintRecommendation(summaries, recommended, bounds);
  std::fprintf(stderr, "tune-zone: %zu episodes on %d threads in %.1f s wall\n", results.size(),
               jobs, wall_s);

  std::filesystem::create_directories(out_dir_);
  const std::string csv_path = (std::filesystem::path(out_dir_) / "tune_zone.csv").string();
  const std::string png_path = (std::filesystem::path(out_dir_) / "tune_zone.png").string();
  WriteCsv(csv_path, summaries, recommended);
  std::fflush(stdout);
  return DrawFigure("ajar tune-zone", "tune_zone.py", csv_path, png_path);
}

}  // namespace ajar::bench
