#pragma once
// `ajar tune-zone`: which critical zone keeps the arm safe without slowing the task? A sweep of
// the parameters of the base law and its zone (by default the zone's margin mobile.zone.margin_m
// and its repelling field's gain mobile.base.repulsion.gain_m_per_s, Sec. 2.3; any dotted path of
// the parameter file with --vary) over a task distribution of a mobile robot, run by `ajar
// bench`'s sweep machinery.
//
//   ajar tune-zone [--suite FILE ...] [--vary PATH=v1,v2 ...] [--margins ...] [--gains ...]
//                  [--held-out N] [--min-success P] [--max-entered P] [--min-clearance M]
//                  [--min-joint-margin DEG] [--out-dir DIR] [--jobs N] [--resume | --force]
//                  [--shard i/N] [--lines FILE ...] [--quiet]
//   ajar tune-zone --world FILE [--params FILE] [--mechanisms a,b]   (a suite of one world)
//
// The tasks: the suites given (default bench/suites/tune_zone.yaml: worlds/mobile.yaml's tasks,
// worlds/kitchen_mobile.yaml's from home and random mechanisms of
// worlds/random_mechanisms_mobile.yaml, ranges that bring the arm to the platform). Their groups
// are written into one suite, DIR/tune_zone.suite.yaml (paths relative to DIR), every group's grid
// crossed with the settings (the axes first, in their order, the last varying fastest; then the
// group's own grid, pooled). It runs as `ajar bench DIR/tune_zone.suite.yaml` would (the same
// JSON lines, --jobs, --resume, --shard, locked output) into DIR/tune_zone.jsonl; with --shard
// into DIR/tune_zone.shard-i-of-N.jsonl, and then stops: the shards' files are summarized by a
// run with --lines FILE ... (no episode runs then).
//
// Per setting (stdout and DIR/tune_zone.csv, SettingStats): episodes, successes and their Wilson
// 95 % interval, the share whose arm entered the zone (min_arm_zone_distance_m < 0; its Wilson
// interval) and how deep (median, worst), the 5th percentile and the minimum of the arm-platform
// distance, the median base travel, the median time to open (episodes that opened), the 5th
// percentile and minimum of the joint-limit margin, the median and largest peak force, whether it
// is on the Pareto front of clearance (the 5th-percentile arm-platform distance, larger better)
// against the median time to open (smaller better). DIR/tune_zone.png (bench/plot/tune_zone.py):
// heat maps over the first two axes and the Pareto front.
//
// The recommendation (Recommend): among the settings within the bounds (TuneBounds), the lowest
// median time to open. Then, with --held-out N > 0 (default 100), it runs on held-out random
// mechanisms: every random group of the suite, N mechanisms from the seeds after its own (first
// seed + count on), the recommended values alone (DIR/tune_zone_held_out.suite.yaml, .jsonl); its
// figures are printed beside the training set's (all of it, and its random groups alone) and
// written to DIR/tune_zone_check.csv.
//
// Usage errors (exit 2): a bad list, a --vary that is not PATH=v1,... or names a path twice, a
// suite group whose robot has no mobile base or that varies an axis itself, a --lines file of
// another suite, a bound out of range. Exit 1 (cli_conventions.h): an unusable suite, world or
// output (a value the parameter file rejects is named in the suite written), no python3 /
// matplotlib for the figure (the CSVs are written first). 128 + the signal that stopped a sweep.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "summary.h"

namespace ajar::bench {

class TuneZoneCommand {
 public:
  /// Adds `tune-zone` to `app` (which must outlive this object).
  explicit TuneZoneCommand(CLI::App* app);
  TuneZoneCommand(const TuneZoneCommand&) = delete;
  TuneZoneCommand& operator=(const TuneZoneCommand&) = delete;

  bool parsed() const { return command_->parsed(); }
  /// Runs the parsed command; returns the exit code. Throws ConfigError or
  /// geometry::ModelError for an unusable suite or world, std::runtime_error for an unwritable
  /// output.
  int Run() const;

 private:
  CLI::App* command_ = nullptr;
  std::vector<std::string> suite_paths_;
  std::string world_path_;
  std::string params_path_;
  std::string mechanisms_;
  std::vector<std::string> vary_;
  std::string margins_ = "0.05,0.1,0.15";
  std::string gains_ = "0.1,0.3,0.6";
  int held_out_ = 100;
  double min_success_ = 0.99;
  double max_entered_ = 0.01;
  double min_clearance_m_ = 0.05;
  double min_joint_margin_deg_ = 5;
  int jobs_ = 0;  // 0: the hardware's concurrency
  bool resume_ = false;
  bool force_ = false;
  std::string shard_;
  std::vector<std::string> lines_;
  bool quiet_ = false;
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

/// One axis of the settings: a dotted path of the parameter file and its values as written.
struct TuneAxis {
  std::string path;                 ///< "mobile.base.repulsion.influence_m"
  std::vector<std::string> values;  ///< YAML scalars: "0.1", "near_limits", "false"
};

/// `--vary PATH=v1,v2,...`: a dotted path (names of letters, digits and '_' between dots) and
/// its values (none empty, none twice); nullopt and *error (naming --vary and the text) else.
std::optional<TuneAxis> ParseVary(const std::string& text, std::string* error);

/// What one episode's JSON line says of the zone (bench/result_json.cpp's fields).
struct TuneEpisode {
  bool success = false;
  std::string reason;
  double time_s = 0;
  double min_arm_zone_distance_m = 0;  ///< < 0: the arm entered the zone, this deep
  double min_arm_base_distance_m = 0;
  double base_travel_m = 0;
  double min_joint_limit_margin_deg = 0;
  double peak_force_N = 0;
  /// Whether the line has the zone's figures: an episode that ended before the set-point
  /// controller ran (no-ik, no-path from home) has none; it counts as a failure alone.
  bool measured = true;
};

/// The q-quantile (q in [0, 1]) of `values` (at least one), linearly interpolated between the
/// order statistics: sorted x_0 .. x_{n-1}, position q (n - 1) (numpy's default).
double Quantile(std::vector<double> values, double q);

/// One setting's outcome over its episodes.
struct SettingStats {
  std::vector<std::string> values;  ///< one per axis, as written
  int episodes = 0;
  int successes = 0;
  Interval success_ci95;
  int measured = 0;  ///< episodes with the zone's figures (TuneEpisode::measured): those below
  int entered = 0;   ///< episodes whose arm entered the zone (a share of all episodes)
  Interval entered_ci95;
  std::optional<double> median_depth_m;  ///< over the episodes that entered; nullopt: none did
  std::optional<double> worst_depth_m;
  double p5_arm_base_distance_m = 0;
  double min_arm_base_distance_m = 0;
  double median_base_travel_m = 0;
  std::optional<double> median_time_to_open_s;  ///< over the episodes that opened
  double p5_joint_margin_deg = 0;
  double min_joint_margin_deg = 0;
  double median_peak_force_N = 0;
  double max_peak_force_N = 0;
  std::string failures;  ///< "reason xcount" by reason, "; " between them
  bool pareto = false;   ///< set by MarkPareto
  double success_rate() const {
    return episodes > 0 ? static_cast<double>(successes) / episodes : 0.0;
  }
  double entered_share() const {
    return episodes > 0 ? static_cast<double>(entered) / episodes : 0.0;
  }
};

/// The statistics of `episodes` (at least one), a setting's.
SettingStats Summarize(std::vector<std::string> values, const std::vector<TuneEpisode>& episodes);

/// Marks the settings no other dominates: none has at least their 5th-percentile clearance and at
/// most their median time to open with one of the two strictly better. A setting that opened
/// nothing has no time and is on the front only if none has a time.
void MarkPareto(std::vector<SettingStats>* settings);

/// What a setting must show to be recommended.
struct TuneBounds {
  double min_success = 0.99;        ///< on success_rate()
  double max_entered = 0.01;        ///< on entered_share()
  double min_clearance_m = 0.05;    ///< on p5_arm_base_distance_m
  double min_joint_margin_deg = 5;  ///< on p5_joint_margin_deg
};

/// Whether `s` is within `bounds` (and opened at least one episode).
bool Qualifies(const SettingStats& s, const TuneBounds& bounds);

/// Two median times closer than this are the same (a step is 1 ms).
inline constexpr double kTimeTie_s = 1e-9;

/// The index of the recommended setting: of those within `bounds`, the lowest median time to
/// open; ties (within kTimeTie_s) go to, in turn, the smaller entered share, the larger
/// 5th-percentile clearance, the higher success rate, the later setting (in the default grid the
/// wider margin, then the stronger field: where the zone never changed an episode, the safer
/// setting). nullopt when none qualifies.
std::optional<std::size_t> Recommend(const std::vector<SettingStats>& settings,
                                     const TuneBounds& bounds);

/// The suite `ajar tune-zone` runs, as YAML text: every group of the suites `suite_paths` (group
/// names prefixed "<suite name>/" when there are several suites), its world, params and
/// random_ranges paths made relative to `out_dir`, its grid the axes followed by its own.
/// Held out (`held_out_count` > 0): only the random groups, each with `held_out_count` mechanisms
/// from first_seed + count on, the axes as given (one value each, the setting checked). Throws
/// ConfigError naming the suite file for one that is not a suite's YAML (no `groups` list), or a
/// group that varies an axis itself.
std::string TuningSuiteYaml(const std::vector<std::string>& suite_paths,
                            const std::vector<TuneAxis>& axes, const std::string& out_dir,
                            const std::string& name, int held_out_count);

}  // namespace ajar::bench
