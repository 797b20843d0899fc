#include "ajar/controller/stall_monitor.h"

namespace ajar::controller {

const char* ToString(StallVerdict verdict) {
  switch (verdict) {
    case StallVerdict::kWorking: return "working";
    case StallVerdict::kBlocked: return "blocked";
    case StallVerdict::kAtLimit: return "at-limit";
  }
  return "?";
}

StallMonitor::StallMonitor(const StallMonitorParams& params) : params_(params) {
  ThrowIfInvalid("StallMonitor", params.Validate());
}

void StallMonitor::Reset(const Eigen::Vector3d& p_WE) {
  anchor_W_ = p_WE;
  still_s_ = 0;
  pushed_ = pinned_ = false;
  verdict_ = StallVerdict::kWorking;
}

StallVerdict StallMonitor::Update(double exploration_scale, const Eigen::Vector3d& p_WE,
                                  bool at_joint_limit, double dt_s) noexcept {
  if (verdict_ != StallVerdict::kWorking) return verdict_;
  if ((p_WE - anchor_W_).norm() > params_.travel_m) {  // it moved: the clock starts again here
    anchor_W_ = p_WE;
    still_s_ = 0;
    pushed_ = pinned_ = false;
    return verdict_;
  }
  still_s_ += dt_s;
  pushed_ = pushed_ || exploration_scale <= params_.stall_scale;
  pinned_ = pinned_ || at_joint_limit;
  if (still_s_ < params_.time_s) return verdict_;
  if (pushed_) verdict_ = StallVerdict::kBlocked;
  else if (pinned_) verdict_ = StallVerdict::kAtLimit;
  return verdict_;
}

ConfigCheck StallMonitorParams::Validate() const {
  if (ConfigCheck problem = CheckPositive("time_s", time_s)) return problem;
  if (!(stall_scale >= -1 && stall_scale < 1))
    return ConfigProblem{"stall_scale", FormatValue(stall_scale), "a value in [-1, 1)", ""};
  return CheckPositive("travel_m", travel_m);
}

}  // namespace ajar::controller
