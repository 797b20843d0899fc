#pragma once
// `ajar replay`: a 3D replay of one episode, from the trace `ajar run --trace` wrote, as one
// self-contained HTML file that opens from disk with no server and no network.
//
//   ajar replay TRACE.csv --out episode.html [--rate HZ]
//
//   $ ajar run --mechanism cupboard_left --trace /tmp/door.csv && ajar replay /tmp/door.csv --out /tmp/door.html
//
// What it does: reads the trace's '# key: value' metadata (ajar/sim/trace_writer.h: world, params,
// mechanism, controller, ..., and the footer success / reason) and rows, loads the world again
// (the same world and parameter files, the same drawn mechanism for a random one), and samples the
// rows at a display rate (default 60 Hz): each frame is the last row at or before its time, so
// every frame shows a state the simulator was in (the last row is always the last frame). Per
// frame it computes, with the robot's own model (geometry::ForwardKinematics; the platform pose
// from the trace's base_x_m, base_y_m, base_yaw_rad), the pose of every robot link that has
// collision shapes, the platform's, and the mechanism's moving body (MechanismSpec::X_WM_at of the
// trace's opening); it carries over the handle point p_WH, the true handle force f_WH, the
// estimate d_hat_W and whether it was measured that step. The static scene: every furniture
// shape and the other mechanisms closed (sim::BuildCollisionWorld), the episode's mechanism's
// true constraint (the handle's arc or line over its joint range), and for a mobile robot its
// critical zone (geometry::BaseZone, with the trace's parameter file).
//
// The HTML holds that data as JSON in <script type="application/json" id="ajar-replay-data">
// (schema: ReplayData below; lengths in m rounded to 1 mm, unit quaternions to 1e-4, forces to
// 0.1 N, times to 1 ms) and the viewer (bench/replay/viewer.js, three.js, bundled by esbuild at
// build time into AJAR_REPLAY_VIEWER_JS) inline. The same trace gives the same file byte for byte.
// Size: about 27 kB a simulated second of an LWR episode at 60 Hz plus 0.58 MB of viewer, 1.1 MB
// for 20 s (tests/bench/replay_test.cpp; README, "Replay an episode").
//
// Exit codes (cli_conventions.h): 2 a bad command line, a trace that does not exist, or a rate
// outside (0, 1000]; 1 a trace that cannot be read or is not one of `ajar run --trace` (no
// metadata, missing columns, a malformed row), a world that cannot be loaded or does not match
// the trace, an output that cannot be written, or a viewer bundle that was not built.
#include <CLI/CLI.hpp>

#include <istream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "ajar/config/world_spec.h"

namespace ajar::bench {

/// A trace that cannot be replayed: what is wrong, naming the line or the field.
class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A trace of `ajar run --trace` as read.
struct Trace {
  /// Every '# key: value' line, wherever it stands (header and footer).
  std::map<std::string, std::string> meta;
  std::vector<std::string> columns;
  /// (rows x columns) values; an empty field reads as NaN.
  std::vector<std::vector<double>> rows;
  /// The file's last row had no newline (a run killed while writing it): ReadTrace left it out.
  bool dropped_torn_last_row = false;

  /// The index of column `name`; throws ReplayError if there is none.
  int Column(const std::string& name) const;
  /// meta.at(key); throws ReplayError naming the key if the trace lacks it.
  const std::string& Meta(const std::string& key) const;
};

/// Reads a trace; `source_name` stands for the file in messages. Throws ReplayError for a header
/// row missing, a row with another number of fields than the header or a field that is not a
/// number ("line 12: field 3 ('f_WH_N_y'): expected a number, got 'x'"), or no rows. A last row
/// without its newline is left out (dropped_torn_last_row).
Trace ReadTrace(std::istream& in, const std::string& source_name);

/// The world and the task a trace was recorded in: LoadWorldFile(meta world, meta params), with
/// the mechanism drawn again for a random one (meta random_mechanism_seed). Throws ReplayError
/// when the trace's mechanism is not in the world, or its has_base differs from the world's
/// robot; ConfigError / geometry::ModelError for a world that cannot be loaded.
struct ReplayWorld {
  config::WorldSpec world;
  int mechanism_index = 0;
};
ReplayWorld LoadReplayWorld(const Trace& trace);

struct ReplayOptions {
  double rate_hz = 60;  ///< display frames per simulated second, (0, 1000]
};

/// The replay's data (the JSON the viewer reads; bench/replay/viewer.js). Keys:
///   version 1; meta {world, mechanism, controller, opening_unit, target, force_limit_N,
///     has_base, success, reason, time_s, rate_hz, trace_rows};
///   static [{name, kind: furniture|mechanism, shapes}], every shape
///     {kind: box|cylinder|sphere, size [x,y,z] | radius, length, p [3], q [x,y,z,w]} in W;
///   bodies [{name, kind: link|platform|mechanism, shapes}], shapes in the body's frame;
///   zone: {body (index of the platform in bodies), shape in P (the first of shapes), shapes in P
///     (BaseZone::zone_shapes_P: a capsule zone's cylinder and spheres, a platform zone's grown
///     shapes)} or null;
///   constraint_W [x,y,z, ...] (points of the handle's true path), handle_closed_W [3];
///   frames {count, t [count], opening [count], p_WH [3 count], f_WH [3 count], d_hat_W [3 count],
///     estimate_valid [count], X_WB [7 count bodies]: per frame, per body, p [3] then q [4]}.
/// Throws ReplayError when the trace's joints do not match the world's robot.
nlohmann::json BuildReplayData(const Trace& trace, const ReplayWorld& replay_world,
                               const ReplayOptions& options);

/// The HTML page: `data` (BuildReplayData) and `viewer_js` (the bundle) inline. Throws
/// ReplayError if `viewer_js` contains "</script" (it would end the script element early).
std::string ReplayHtml(const nlohmann::json& data, const std::string& viewer_js);

/// The viewer bundle's path, fixed at build time (AJAR_REPLAY_VIEWER_JS).
std::string ReplayViewerPath();

class ReplayCommand {
 public:
  /// Adds the subcommand `replay` to `app` (`app` must outlive this object).
  explicit ReplayCommand(CLI::App* app);
  ReplayCommand(const ReplayCommand&) = delete;
  ReplayCommand& operator=(const ReplayCommand&) = delete;

  bool parsed() const { return replay_->parsed(); }
  /// Runs the parsed command; returns the exit code.
  int Run() const;

 private:
  CLI::App* replay_ = nullptr;
  std::string trace_path_;
  std::string out_path_;
  double rate_hz_ = 60;
};

}  // namespace ajar::bench
