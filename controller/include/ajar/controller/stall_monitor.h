#pragma once
// Giving up (ajar's addition; the paper's exploration never stops). A robot that must not hurt
// itself or its surroundings has to notice when pushing achieves nothing: a locked door, a spring
// stronger than the force limit, a mechanism already at its end stop, or its own joints at their
// limits. The monitor uses what the robot knows, nothing else:
//   - "nothing moves": the hand has stayed within `travel_m` of where it was when the clock
//     started (a net displacement, so the start-up search's sweeping, which wiggles the hand
//     against a locked handle, is not motion); travelling further restarts the clock there;
//   - after `time_s` of that, the verdict: kBlocked if meanwhile the commanded force reached its
//     limit (the force limit's scale s at or below `stall_scale`, force_limit.h; the search's
//     sweep lets it dip and return), else kAtLimit if meanwhile the caller's set-point was pinned
//     at a joint limit; otherwise it keeps watching.
//
// Real-time contract: Update() neither allocates, blocks nor throws.
#include <Eigen/Core>

#include "ajar/controller/config_error.h"

namespace ajar::controller {

struct StallMonitorParams {
  double time_s = 0;       ///< how long nothing may move before giving up (> 0)
  double stall_scale = 0;  ///< s at or below this counts as "at the force limit" ([-1, 1))
  double travel_m = 0;     ///< a hand displacement beyond this is motion (> 0)
  ConfigCheck Validate() const;  ///< nothing when usable, else the first problem
};

enum class StallVerdict {
  kWorking,   ///< keep going
  kBlocked,   ///< the force sits at its limit and nothing has moved for time_s
  kAtLimit,   ///< the set-point sits at a joint limit and nothing has moved for time_s
};

const char* ToString(StallVerdict verdict);  ///< "working", "blocked", "at-limit"

class StallMonitor {
 public:
  /// Throws ConfigError on params Validate() rejects.
  explicit StallMonitor(const StallMonitorParams& params);
  /// Starts the clock with the hand at p_WE.
  void Reset(const Eigen::Vector3d& p_WE);
  /// One cycle with the hand at p_WE (m, in W); once the verdict is not kWorking it stays until
  /// Reset().
  StallVerdict Update(double exploration_scale, const Eigen::Vector3d& p_WE, bool at_joint_limit,
                      double dt_s) noexcept;
  StallVerdict verdict() const { return verdict_; }
  /// Time since the hand last moved, s.
  double still_s() const { return still_s_; }

 private:
  StallMonitorParams params_;
  Eigen::Vector3d anchor_W_ = Eigen::Vector3d::Zero();
  double still_s_ = 0;
  bool pushed_ = false;  // the force reached its limit since the clock started
  bool pinned_ = false;  // the set-point sat at a joint limit since the clock started
  StallVerdict verdict_ = StallVerdict::kWorking;
};

}  // namespace ajar::controller
