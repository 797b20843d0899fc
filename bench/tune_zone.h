#pragma once
// `ajar tune-zone`: which critical zone keeps the arm safe without slowing the task? A sweep of the
// zone's margin (mobile.zone.margin_m) and its repelling field's gain
// (mobile.base.repulsion.gain_m_per_s, Sec. 2.3) over a set of tasks of a mobile robot's world.
//
//   ajar tune-zone [--world FILE] [--params FILE] [--mechanisms a,b,...] [--margins 0.05,0.1,0.15]
//                  [--gains 0.1,0.3,0.6] [--min-clearance M] [--min-joint-margin DEG] [--jobs N]
//                  [--out-dir DIR]
//
//   $ ajar tune-zone --mechanisms drawer --margins 0.05,0.1 --gains 0,0.3 --out-dir /tmp/zone
//
// Every setting (margin x gain, margins outer) runs every task (default: every mechanism of the
// world, default worlds/mobile.yaml) as `ajar run` would, the robot's own controller, on a copy of
// the world whose parameters differ in those two values alone. The episodes run on --jobs threads
// (default: the hardware's); each sim::RunEpisode builds its own model, simulator and controller,
// so the results do not depend on --jobs and come out in setting order.
//
// Per setting (stdout, and DIR/tune_zone.csv): tasks and successes; the smallest distance of the
// arm to the platform itself and to the critical zone over all tasks (EpisodeResult::
// min_arm_base_distance_m, min_arm_zone_distance_m; < 0 inside); the mean base travel; the mean
// time to open over the successful tasks (empty when none); the closest any joint came to a
// limit; the failed tasks and why. DIR/tune_zone.png (bench/plot/tune_zone.py): heat maps over
// margin x gain of the success rate, the smallest arm-base distance and the mean time to open.
// The recommendation (Recommend): among the settings that open every task with the arm at least
// --min-clearance (default 0.05 m) from the platform and every joint at least --min-joint-margin
// (default 5 deg, issue 4's bound) from its limits, the lowest mean time to open; or that none
// qualifies.
//
// Usage errors (exit 2): a world whose robot has no mobile base (or whose base law is off), an
// unknown mechanism, a list that is empty, has an entry that is not a number, is not finite, is
// out of its world-file range (margin [0, 2] m, gain [0, 10] m/s) or repeats one.
// Exit 1 (cli_conventions.h): an unusable world file, an unwritable output, no python3 /
// matplotlib for the figure (the CSV is written first).
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "ajar/sim/episode.h"

namespace ajar::bench {

class TuneZoneCommand {
 public:
  /// Adds `tune-zone` to `app` (which must outlive this object).
  explicit TuneZoneCommand(CLI::App* app);
  TuneZoneCommand(const TuneZoneCommand&) = delete;
  TuneZoneCommand& operator=(const TuneZoneCommand&) = delete;

  bool parsed() const { return command_->parsed(); }
  /// Runs the parsed command; returns the exit code. Throws ConfigError or
  /// geometry::ModelError for an unusable world, std::runtime_error for an unwritable output.
  int Run() const;

 private:
  // The indices of --mechanisms in `world` (default: all) into *mechanisms; the usage error, or "".
  std::string TaskIndices(const config::WorldSpec& world, std::vector<int>* mechanisms) const;

  CLI::App* command_ = nullptr;
  std::string world_path_;
  std::string params_path_;
  std::string mechanisms_;
  std::string margins_ = "0.05,0.1,0.15";
  std::string gains_ = "0.1,0.3,0.6";
  double min_clearance_m_ = 0.05;
  double min_joint_margin_deg_ = 5;
  int jobs_ = 0;  // 0: the hardware's concurrency
  std::string out_dir_ = ".";
};

/// A list from the command line, or what is wrong with it.
template <typename T>
struct ParsedList {
  std::vector<T> values;
  std::string error;  ///< "" when the list is usable
};

/// The numbers of a comma-separated list ("0.05,0.1"), each finite and in [lowest, highest] (in
/// `unit`), none twice. The error is one sentence naming `flag`, the entry and what was expected:
/// "--margins: expected numbers in [0, 2] m, got 'x'".
ParsedList<double> ParseNumberList(const std::string& text, const std::string& flag, double lowest,
                                   double highest, const std::string& unit);

/// The names of a comma-separated list ("door,drawer"): none empty, none twice.
ParsedList<std::string> ParseNameList(const std::string& text, const std::string& flag);

/// One setting of the sweep.
struct ZoneSetting {
  double margin_m = 0;      ///< mobile.zone.margin_m
  double gain_m_per_s = 0;  ///< mobile.base.repulsion.gain_m_per_s
};

/// One setting's outcome over its tasks.
struct SettingSummary {
  ZoneSetting setting;
  int tasks = 0;
  int successes = 0;
  double min_arm_base_distance_m = 0;  ///< the smallest over the tasks
  double min_arm_zone_distance_m = 0;  ///< the smallest over the tasks
  double mean_base_travel_m = 0;       ///< over all tasks
  /// Over the successful tasks; nullopt when none succeeded.
  std::optional<double> mean_time_to_open_s;
  double min_joint_limit_margin_deg = 0;  ///< the smallest over the tasks
  std::string failures;  ///< "mechanism: reason" of each failed task, "; " between them
  double success_rate() const { return tasks > 0 ? static_cast<double>(successes) / tasks : 0.0; }
};

/// The summary of `results` (at least one), the episodes of one setting.
SettingSummary Summarize(const ZoneSetting& setting,
                         const std::vector<sim::EpisodeResult>& results);

/// What a setting must show to be recommended: every task opened, and throughout every task
/// the arm this far from the platform and every joint this far from its limits.
struct SafetyBounds {
  double min_clearance_m = 0;       ///< on SettingSummary::min_arm_base_distance_m
  double min_joint_margin_deg = 0;  ///< on SettingSummary::min_joint_limit_margin_deg
};

/// Two mean times closer than this are the same (a step is 1 ms).
inline constexpr double kTimeTie_s = 1e-9;

/// The index of the recommended setting: of those within `bounds`, the lowest mean time to open.
/// Ties (within kTimeTie_s; base motion is compensated at the hand, eq. (8), so the zone often
/// leaves the time unchanged) go to, in turn: a zone the arm never entered
/// (min_arm_zone_distance_m >= 0: a zone it starts in or enters is not doing its job), the larger
/// arm-platform distance, the wider margin, the stronger field, the earlier setting. nullopt when
/// none is within the bounds.
std::optional<std::size_t> Recommend(const std::vector<SettingSummary>& summaries,
                                     const SafetyBounds& bounds);

}  // namespace ajar::bench
