#pragma once
// `ajar plot sweep`: a sweep's JSON lines (`ajar bench`) as success and heat-map figures, one PNG
// per group of the suite.
//
//   ajar plot sweep FILE.jsonl... [--out-dir DIR] [--prefix NAME] [--group NAME]... [--by KEY,...]
//
//   $ ajar bench bench/limits.yaml --out /tmp/limits.jsonl && ajar plot sweep /tmp/limits.jsonl
//
// The files are one suite's (its shards' outputs together, as `ajar summary` takes them). A
// group's axes are the grid parameters (`overrides`) that take more than one value in it, in the
// suite's order; the figure depends on how many there are (bench/plot/sweep.py draws it):
//   one axis   success rate with its 95 % Wilson interval, median of the largest estimate error
//              and median peak handle force, over the axis (a log axis where the values span more
//              than a factor 20), a line per mechanism;
//   two axes   heat maps of the success rate (each cell labelled successes/episodes) and of the
//              median estimate error over the two, a row per mechanism;
//   none       each episode as a point: its largest estimate error against the mechanism's handle
//              radius, friction, spring stiffness and mass as it ran (the perturbed and the random
//              mechanisms' spread), opened and failed marked apart.
// A group run with several controllers draws them apart (the mechanism's label names the
// controller); axes beyond the second are folded into the labels the same way.
// Rows are pooled as `ajar summary` pools them (--by, bench/summary.h): a group of random
// mechanisms draws a line or a heat map per kind, pooled over its mechanisms, and also each
// episode's outcome (opened or not, peak force, estimate error) against its drawn handle radius,
// mass, friction and required force (NAME_<group>_drawn.png), where the method stops working
// shows. A figure holds at most kLabelsPerFigure labels (at most 4000 px a side): a group with
// more is drawn over several files.
//
// Output: DIR/NAME_cells.csv (a row per summary row: `ajar summary`'s cells with the group's axis
// values), DIR/NAME_episodes.csv (a row per episode) and DIR/NAME_<group>.png (characters of the
// group's name other than letters, digits, '.', '-', '_' become '_'). DIR defaults to the first
// file's folder, NAME to its file name without the extension.
// Exit codes (cli_conventions.h): 1 unreadable files, lines that are not one suite's, an unknown
// --group, an output folder that cannot be made, or no python3 / matplotlib (the CSVs are written
// first); 2 a bad command line (a file that is not there among them).
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

#include "summary.h"

namespace ajar::bench {

/// One group of a sweep as its figure sees it.
struct SweepGroup {
  std::string name;
  /// The grid parameters that vary in the group, in the suite's order; the first two are drawn
  /// as axes, the rest go into the labels.
  std::vector<std::string> axes;
  /// The grid parameters that have one value in the group: path=value, for the figure's title.
  std::vector<std::string> fixed;
  bool several_controllers = false;
};

/// The groups of `summary`, in its row order.
std::vector<SweepGroup> SweepGroups(const Summary& summary);

/// The label of a row in its group's figure: the mechanism, then the controller if the group has
/// several, then `path=value` for each axis beyond the second.
std::string SweepLabel(const SummaryRow& row, const SweepGroup& group);

/// The cells CSV: '# group <name>: axes=<a>,<b>; fixed=<p=v> ...' lines (the suite first), a header
/// row, then per summary row: group, label, mechanism (what the row pools: SummaryRow::mechanism),
/// controller, axis_1, value_1, axis_2, value_2 (empty where the group has fewer axes), n,
/// successes, success_rate, ci95_low, ci95_high, over_limit, limited, mechanisms, then the median
/// of every SummaryMetrics() column under its `--json` key (empty for none).
void WriteSweepCells(const Summary& summary, const std::vector<SweepGroup>& groups,
                     std::ostream& out);

/// The episodes CSV: a header row, then per record (by id): id, group, label (its row's, as in the
/// cells CSV), mechanism, controller, mechanism_type, success (0/1), reason, time_s,
/// max_estimate_error_deg, peak_force_N, handle_radius_m, mass_kg, damping, friction,
/// spring_stiffness, spring_preload (as it ran), kind, variant (a random mechanism's), force_limit_N,
/// required_force_N, handle_distance_m, handle_height_m, initial_direction_error_deg (a random
/// mechanism's drawn values), then every other SummaryMetrics() field (empty where a record lacks
/// the field: lines written before it was recorded, a world's mechanism).
void WriteSweepEpisodes(const std::vector<nlohmann::ordered_json>& records,
                        const std::vector<SweepGroup>& groups, std::ostream& out,
                        const SummaryOptions& options = {});

/// The most labels (mechanisms, kinds, bins) one figure of a group's grid holds; a group with more
/// is drawn over several files (NAME_<group>.png, NAME_<group>_2.png, ...), so that no figure is
/// larger than 4000 px a side.
inline constexpr int kLabelsPerFigure = 8;

/// One figure the script draws: a group's grid figure for its labels [first, first + count), or
/// (`drawn`) each episode's outcome against its mechanism's values.
struct SweepFigure {
  std::string group;
  std::string png;
  bool drawn = false;
  int first = 0;
  int count = 0;
};

/// The figures of `groups` (all of them, or those named in `only`) into `dir`/`prefix`_...: a
/// group's grid figures, split every kLabelsPerFigure labels (a group without a grid: one figure
/// of its episodes against their values), and for a group with random mechanisms and a grid also
/// NAME_<group>_drawn.png, its episodes' outcomes against their drawn values.
std::vector<SweepFigure> SweepFigures(const Summary& summary, const std::vector<SweepGroup>& groups,
                                      const std::vector<std::string>& only,
                                      const std::string& dir, const std::string& prefix,
                                      const std::vector<nlohmann::ordered_json>& records);

class PlotSweepCommand {
 public:
  /// Adds the subcommand `sweep` to `app`'s `plot` (PlotCommand; `app` must outlive this object).
  explicit PlotSweepCommand(CLI::App* app);
  PlotSweepCommand(const PlotSweepCommand&) = delete;
  PlotSweepCommand& operator=(const PlotSweepCommand&) = delete;

  bool parsed() const { return sweep_->parsed(); }
  /// Runs the parsed command; returns the exit code.
  int Run() const;

 private:
  CLI::App* sweep_ = nullptr;
  std::vector<std::string> paths_;
  std::string out_dir_;
  std::string prefix_;
  std::vector<std::string> only_groups_;
  std::string by_;  // --by, as `ajar summary`'s
};

}  // namespace ajar::bench
