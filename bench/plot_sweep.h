#pragma once
// `ajar plot sweep`: a sweep's JSON lines (`ajar bench`) as success and heat-map figures, one PNG
// per group of the suite.
//
//   ajar plot sweep FILE.jsonl... [--out-dir DIR] [--prefix NAME] [--group NAME]...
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
/// row, then per summary row: group, label, mechanism, controller, axis_1, value_1, axis_2,
/// value_2 (empty where the group has fewer axes), n, successes, success_rate, ci95_low,
/// ci95_high, median_max_estimate_error_deg, median_peak_force_N, median_time_to_open_s (empty
/// for none).
void WriteSweepCells(const Summary& summary, const std::vector<SweepGroup>& groups,
                     std::ostream& out);

/// The episodes CSV: a header row, then per record (by id): id, group, label, mechanism,
/// controller, mechanism_type, success (0/1), reason, time_s, max_estimate_error_deg, peak_force_N,
/// handle_radius_m, mass_kg, damping, friction, spring_stiffness, spring_preload (empty where a
/// record lacks the field: lines written before it was recorded).
void WriteSweepEpisodes(const std::vector<nlohmann::ordered_json>& records,
                        const std::vector<SweepGroup>& groups, std::ostream& out);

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
};

}  // namespace ajar::bench
