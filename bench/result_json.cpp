#include "result_json.h"

namespace ajar::bench {

nlohmann::json ToJson(const sim::EpisodeResult& r) {
  nlohmann::json j{
      {"world", r.world},
      {"mechanism", r.mechanism},
      {"controller", r.controller},
      {"success", r.success},
      {"reason", r.reason},
      {"opening", r.opening},
      {"target", r.target},
      {"opening_unit", r.opening_unit},
      {"time_s", r.time_s},
      {"peak_force_N", r.peak_force_N},
      {"start_peak_force_N", r.start_peak_force_N},
      {"perp_force_ratio", r.perp_force_ratio},
      {"p99_force_N", r.p99_force_N},
      {"force_above_limit_share", r.force_above_limit_share
                                      ? nlohmann::json(*r.force_above_limit_share)
                                      : nlohmann::json(nullptr)},
      {"mean_perp_force_N", r.mean_perp_force_N},
      {"max_estimate_error_deg", r.max_estimate_error_deg},
      {"handle_travel_m", r.handle_travel_m},
      {"max_grasp_error_m", r.max_grasp_error_m},
      {"min_joint_limit_margin_deg", r.min_joint_limit_margin_deg},
      {"arm_contact_time_s", r.arm_contact_time_s},
      {"max_contact_force_N", r.max_contact_force_N},
      {"first_contact", r.first_contact},
      {"steps", r.steps},
      {"sim_time_s", r.sim_time_s},
      {"wall_time_s", r.wall_time_s},
  };
  // Only when a joint is bounded: the lines of every shipped arm stay as they were.
  if (!r.stiffness_bound.empty()) j["stiffness_bound"] = r.stiffness_bound;
  if (r.approached) {
    j["plan_time_ms"] = r.plan_time_ms;
    j["approach_time_s"] = r.approach_time_s;
    j["path_clearance_m"] = r.path_clearance_m;
  }
  if (r.has_base) {
    j["min_arm_base_distance_m"] = r.min_arm_base_distance_m;
    j["min_arm_zone_distance_m"] = r.min_arm_zone_distance_m;
    j["base_travel_m"] = r.base_travel_m;
    j["base_rotation_deg"] = r.base_rotation_deg;
    j["base_contact_time_s"] = r.base_contact_time_s;
    j["first_base_contact"] = r.first_base_contact;
  }
  return j;
}

}  // namespace ajar::bench
