#pragma once
// `ajar run --trace FILE`: one CSV row per simulated step, a header row naming every column with
// its frame and unit. Columns: time_s, opening (rad or m), the true handle force f_WH (N), the true
// tangent of the handle's path, the handle point p_WH (m), the estimate d_hat_W, the exploration
// direction, the force the controller believes it applies f_hat_WE (N), the force-limit scale,
// whether the start-up search sweeps, q and q_d (rad, one column per joint), the platform pose
// (x, y in m, yaw in rad; zeros for a stationary arm), eq. (9)'s F and the arm's smallest distance
// to the critical zone (m; 0 where the robot has no base or the base law is off).
#include <cstdio>
#include <string>

#include "ajar/sim/episode.h"

namespace ajar::bench {

class TraceWriter {
 public:
  /// Opens `path` for writing; throws std::runtime_error naming it if that fails.
  TraceWriter(const std::string& path, int num_joints);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  void Write(const sim::StepSample& sample);

 private:
  std::FILE* file_ = nullptr;
  int num_joints_ = 0;
};

}  // namespace ajar::bench
