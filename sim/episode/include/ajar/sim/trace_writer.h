#pragma once
// An episode's trace (`ajar run --trace FILE`, ajar::testing::RunTask): one CSV row per simulated step, a header row naming every column with
// its frame and unit. Columns: time_s, opening (rad or m), the true handle force f_WH (N), the true
// tangent of the handle's path, the handle point p_WH (m), the estimate d_hat_W, the exploration
// direction, the force the controller believes it applies f_hat_WE (N), the force-limit scale,
// whether the start-up search sweeps, q and q_d (rad, one column per joint), the platform pose
// (x, y in m, yaw in rad; zeros for a stationary arm), eq. (9)'s F and the arm's smallest distance
// to the critical zone (m; 0 where the robot has no base or the base law is off), the base command
// and grad_b F, and whether the estimate was measured this step (estimate_valid: 1, or 0 inside
// the estimator's dead-band, Sec. 2.1).
// Before the column names, '# key: value' lines say what the trace is of (Describe): world and
// params (the world and parameter files the episode ran with, absolute paths), mechanism,
// controller, opening_unit (rad or m, the unit of `opening` and `target`), target, force_limit_N
// (where the controller states one) and has_base; for a drawn mechanism (`ajar run
// --random-mechanism`) also random_mechanism_seed, by which `ajar replay` draws it again. After the
// last row, '# key: value' lines say how it ended (Finish): success (1 or 0), reason
// (EpisodeResult::reason) and time_s. Readers skip the lines that start with '#' (numpy's
// comments='#', pandas' comment='#'; bench/plot/ajar_plot.py and `ajar replay` read them as the
// trace's metadata, wherever they stand).
#include <cstdio>
#include <string>

#include "ajar/sim/episode.h"

namespace ajar::sim {

class TraceWriter {
 public:
  /// Opens `path` for writing; throws std::runtime_error naming it if that fails.
  TraceWriter(const std::string& path, int num_joints);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  /// The '# key: value' lines of the episode on mechanism `mechanism_index` of `world` run with
  /// `options`; call before the first Write. force_limit_N is the limit on the force the
  /// controller believes it applies (f_hat_WE), the one of the law that runs (the line is left out
  /// for a controller that states none: ControllerFactory::force_limit_N).
  void Describe(const config::WorldSpec& world, int mechanism_index, const EpisodeOptions& options);
  /// One more '# key: value' line before the rows (call before the first Write). `value` must be
  /// one line.
  void DescribeExtra(const std::string& key, const std::string& value);
  /// The footer: how the episode ended, and closes the file. Call once, after the last Write.
  /// Throws std::runtime_error naming the file when any of its writes failed (a full disk).
  void Finish(const EpisodeResult& result);
  /// One row; the column names go before the first (or, for an episode without a step, at the end).
  void Write(const StepSample& sample);

 private:
  void WriteColumnNames();

  std::string path_;
  std::FILE* file_ = nullptr;
  int num_joints_ = 0;
  bool wrote_column_names_ = false;
};

}  // namespace ajar::sim
