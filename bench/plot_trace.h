#pragma once
// `ajar plot trace`: the figures of one episode, from the trace `ajar run --trace` wrote.
//
//   ajar plot trace TRACE.csv [--out-dir DIR] [--prefix NAME]
//
//   $ ajar run --world worlds/mobile.yaml --trace /tmp/door.csv && ajar plot trace /tmp/door.csv
//
// Four PNGs, DIR/NAME_<figure>.png (DIR default: the trace's folder; NAME default: the trace's
// file name without its extension), drawn by bench/plot/trace.py:
//   opening   the opening over time (deg for a mechanism that turns, m for one that slides; the
//             trace's '# opening_unit' line says which) and its target;
//   force     the true handle force f_WH split into its part along the true motion direction
//             (f . t, signed) and its magnitude across it (|f - (f . t) t|), with |f| and the force
//             limit of the law that ran (on the force the controller believes it applies);
//   estimate  the estimate error angle(d_hat, t) over time (and the exploration direction's), the
//             steps inside the dead-band marked, the moment the handle has travelled 2 cm (from
//             there on `ajar run --json` reports max_estimate_error_deg);
//   top_view  the handle's path in the floor plane (x-y in W), the true tangent drawn faintly and
//             the estimate as arrows every few samples, and a mobile robot's platform path.
// Input checks, before any drawing: the trace must exist and name the columns the figures need
// (RequiredTraceColumns) in its first line that does not start with '#', and hold a row.
// Exit codes (cli_conventions.h): 1 a missing or unreadable trace, one without those columns or
// rows, an output folder that cannot be made, or no python3 / matplotlib; 2 a bad command line.
#include <CLI/CLI.hpp>

#include <istream>
#include <string>
#include <vector>

namespace ajar::bench {

class PlotTraceCommand {
 public:
  /// Adds the subcommand `trace` to `app`'s `plot` (PlotCommand; `app` must outlive this object).
  explicit PlotTraceCommand(CLI::App* app);
  PlotTraceCommand(const PlotTraceCommand&) = delete;
  PlotTraceCommand& operator=(const PlotTraceCommand&) = delete;

  bool parsed() const { return trace_->parsed(); }
  /// Runs the parsed command; returns the exit code.
  int Run() const;

 private:
  CLI::App* trace_ = nullptr;
  std::string trace_path_;
  std::string out_dir_;
  std::string prefix_;
};

/// The columns of `ajar run --trace` (ajar/sim/trace_writer.h) that the figures draw.
const std::vector<std::string>& RequiredTraceColumns();

/// The column names of a CSV's header row: its first line that is neither empty nor starts with
/// '#', split at commas. Empty if there is no such line.
std::vector<std::string> CsvColumnNames(std::istream& in);

/// What is wrong with a trace's `columns`: "" if it has every RequiredTraceColumns() entry, else
/// "it lacks the columns a, b".
std::string MissingTraceColumns(const std::vector<std::string>& columns);

}  // namespace ajar::bench
