#pragma once
// `ajar plot quality`: the paper's Figure 1 (Lutscher & Cheng, Sec. 2.3) for one configuration, a
// contour plot of eq. (9)'s joint-limit quality F over the hand's floor-plane position.
//
//   ajar plot quality [--world FILE] [--mechanism NAME] [--params FILE] [--out FILE.png]
//                     [--csv FILE] [--range M] [--resolution M]
//
//   $ ajar plot quality --world worlds/mobile.yaml --mechanism drawer --out drawer.png
//
// The configuration: the world's robot where it starts for the mechanism's task
// (WorldSpec::RobotForTask; a mobile robot's arm base at X_WB = X_WP X_PA), holding the handle of
// the mechanism (default: the first) in its start grasp (robot::SolveStartGrasp, as an episode
// starts). The map: for every cell (dx, dy) of a square grid
// of half-width --range (default 0.4 m) and spacing --resolution (default 0.02 m) around the hand's
// start position, at the same height and with the hand's z axis along the same horizontal
// direction, the arm's IK (the start grasp's tolerances, but up to the joint limits, not 5 deg
// inside them) and F(q) there, or "unreachable". The IK is continued from the centre outwards
// (ContinueFromCentre): each cell is solved from an already solved neighbour, so the map stays on
// the start grasp's branch; a cell that no solved neighbour leads to is unreachable. Rotation about
// the hand's z axis is free, as in the start grasp: the IK keeps it near the neighbour's.
//
// Also marked: the hand's start position, the arm's base, the platform's footprint and the critical
// zone around it (a robot with a base), and the local gradient grad_b F of F with respect to base
// motion at the start (controller::BaseQualityGradient, the hand held still; for an arm without a
// base, as if its base could move). A base step +db with the hand held still in W moves the hand by
// -db relative to the base, so on this map (base fixed) F rises along -grad_b F: the figure draws
// grad_b F at the arm's base and -grad_b F at the hand, and stdout compares -grad_b F with the
// map's own slope at the start.
//
// Output: the CSV (--csv; default: --out with the extension .csv), then the PNG (--out, default
// quality.png) that bench/plot/quality.py draws from it. The CSV: '# key: value' lines (world,
// mechanism, hand_start_W_m, F_start, grad_b_F, map_slope_F, outline ...: x y x y ... in W), a
// header row, then one row per cell: dx_m, dy_m (offset from the start), x_m, y_m (in W),
// reachable (0/1), F (nan when unreachable), min_limit_margin_deg, q0_rad ... q<n-1>_rad.
// Exit codes (cli_conventions.h): 1 an unusable world file, a start grasp out of reach, an
// unwritable output, or no python3 / matplotlib (the CSV is written first); 2 a bad command line.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace ajar::bench {

class PlotQualityCommand {
 public:
  /// Adds the subcommand `quality` to `app`'s `plot` (PlotCommand; `app` must outlive this object).
  explicit PlotQualityCommand(CLI::App* app);
  PlotQualityCommand(const PlotQualityCommand&) = delete;
  PlotQualityCommand& operator=(const PlotQualityCommand&) = delete;

  bool parsed() const { return quality_->parsed(); }
  /// Runs the parsed command; returns the exit code. Throws ConfigError or
  /// geometry::ModelError for an unusable world, std::runtime_error for an unwritable CSV.
  int Run() const;

 private:
  CLI::App* quality_ = nullptr;
  std::string world_path_;
  std::string mechanism_name_;
  std::string params_path_;
  std::string out_path_ = "quality.png";
  std::string csv_path_;
  double range_m_ = 0.4;
  double resolution_m_ = 0.02;
};

/// The offsets of the grid's cells along one axis, m: -k r, ..., -r, 0, r, ..., k r with
/// r = resolution_m and k = floor(range_m / resolution_m) (to 1e-9 of a cell), so that the start is
/// a cell. range_m >= resolution_m > 0.
std::vector<double> GridOffsets(double range_m, double resolution_m);

/// ContinueFromCentre's answer for the centre (solved without a neighbour) and for a cell never
/// solved.
inline constexpr int kNoSeed = -1;
inline constexpr int kUnreachable = -2;

/// Continuation over a side x side grid (side odd; cell index iy * side + ix, the centre at
/// side / 2 on both axes), from the centre outwards. `solve(cell, seed)` tries to solve `cell`
/// starting from the solution of its solved 8-neighbour `seed` (kNoSeed for the centre, tried
/// first) and says whether it succeeded. Attempts run in order of the cell's squared distance from
/// the centre, then its index, then the seed's squared distance and index; every solved cell offers
/// itself as a seed to each unsolved neighbour once, so a cell is tried again from each neighbour
/// solved later until it succeeds. Returns, per cell, the seed it was solved from (kNoSeed for the
/// centre, kUnreachable if it never was). Deterministic.
std::vector<int> ContinueFromCentre(int side, const std::function<bool(int cell, int seed)>& solve);

}  // namespace ajar::bench
