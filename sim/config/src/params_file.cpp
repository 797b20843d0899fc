// Reading parameter files (worlds/params/*.yaml) and faults files (worlds/faults/*.yaml;
// worlds/README.md): each section into its struct of robot/controller_params.h or world_spec.h,
// single fields range-checked where they are read, then the whole checked once as the
// controllers will check it (robot::ValidateControllerParams), at the file's line and field.
#include <cmath>

#include "ajar/config/world_file.h"
#include "ajar/robot/law_params.h"
#include "readers.h"

namespace ajar::config {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// The simulated robot's imperfections (`faults:`). Each is optional: a fault not named is not
// there (ideal sensors are what a file without the section gets too).
SensorFaults ReadFaults(YamlMap f) {
  SensorFaults faults;
  const auto angle = [&f](const char* key, double max_rad) {
    const std::string deg = std::string(key) + "_deg", rad = std::string(key) + "_rad";
    return f.Has(deg) || f.Has(rad) ? f.Angle(key, 0, max_rad) : 0.0;
  };
  const auto number = [&f](const char* key, double max, double absent) {
    return f.Has(key) ? f.Number(key, 0, max) : absent;
  };
  faults.encoder_noise_rad = angle("encoder_noise", 0.1);
  faults.encoder_resolution_rad = angle("encoder_resolution", 0.1);
  faults.velocity_noise_rad_per_s = number("velocity_noise_deg_per_s", 100, 0) * kDegToRad;
  faults.ft_force_noise_N = number("ft_force_noise_N", 1000, 0);
  faults.ft_torque_noise_Nm = number("ft_torque_noise_Nm", 100, 0);
  faults.ft_force_bias_N = number("ft_force_bias_N", 1000, 0);
  faults.ft_torque_bias_Nm = number("ft_torque_bias_Nm", 100, 0);
  faults.joint_torque_noise_Nm = number("joint_torque_noise_Nm", 100, 0);
  faults.joint_torque_bias_Nm = number("joint_torque_bias_Nm", 100, 0);
  faults.control_delay_cycles =
      f.Has("control_delay_cycles") ? f.Integer("control_delay_cycles", 0, 1000) : 0;
  faults.torque_limit_scale =
      f.Has("torque_limit_scale") ? f.Number("torque_limit_scale", 0.01, 1) : 1.0;
  f.Finish();
  return faults;
}

// The approach from home (`approach:`).
ApproachParams ReadApproachParams(YamlMap a) {
  ApproachParams p;
  p.standoff_m = a.Number("standoff_m", 0.01, 0.5);
  p.world_clearance_m = a.Number("world_clearance_m", 1e-3, 0.5);
  p.self_clearance_m = a.Number("self_clearance_m", 0, 0.1);
  p.grasp_clearance_m = a.Number("grasp_clearance_m", 1e-3, 0.1);
  p.motion_resolution_rad = a.Angle("motion_resolution", 1e-5, 0.1);
  // Optional (files written before it plan as before in all but the stop): the default is
  // worlds/README.md's.
  p.planning_iterations =
      a.Has("planning_iterations") ? a.Integer("planning_iterations", 1, 100000000) : 1000;
  p.planning_time_s = a.Number("planning_time_s", 1e-3, 600);
  p.speed_fraction = a.Number("speed_fraction", 0.01, 1);
  p.max_acceleration_rad_per_s2 = a.Number("max_acceleration_rad_per_s2", 0.01, 100);
  a.Finish();
  return p;
}

// `mode` of `map`: one of `names` (in the order of `values`).
template <typename Enum, std::size_t N>
Enum ReadChoice(YamlMap& map, const std::string& key, const char* const (&names)[N],
                const Enum (&values)[N]) {
  const std::string name = map.String(key);
  std::string expected;
  for (std::size_t i = 0; i < N; ++i) {
    if (name == names[i]) return values[i];
    expected += std::string(i == 0 ? "" : i + 1 == N ? " or " : ", ") + "'" + names[i] + "'";
  }
  map.Fail(ConfigProblem{key, "", expected, "expected " + expected + ", got '" + name + "'"});
}

controller::ForceLimitParams ReadForceLimit(YamlMap f) {
  controller::ForceLimitParams p;
  p.limit_N = f.Number("limit_N", 1e-3, 1e4);
  p.band_N = f.Number("band_N", 1e-3, 1e4);
  f.Finish();
  return p;
}

robot::CartesianLawParams ReadCartesianLaw(YamlMap c) {
  robot::CartesianLawParams p;
  p.nu_d_m_per_s = c.Number("nu_d_m_per_s", 1e-6, 10);
  p.k_cor_per_s = c.Number("k_cor_per_s", 0, 1e4);
  c.Finish();
  return p;
}

controller::AdmittanceParams ReadAdmittance(YamlMap a) {
  controller::AdmittanceParams p;
  p.mass_kg = a.Number("mass_kg", 1e-3, 1e4);
  p.damping_Ns_per_m = a.Number("damping_Ns_per_m", 1e-3, 1e6);
  p.stiffness_N_per_m = a.Number("stiffness_N_per_m", 1e-3, 1e6);
  p.rot_inertia_kgm2 = a.Number("rot_inertia_kgm2", 1e-6, 1e3);
  p.rot_damping_Nms_per_rad = a.Number("rot_damping_Nms_per_rad", 1e-6, 1e5);
  a.Finish();
  return p;
}

robot::TrackingParams ReadTracking(YamlMap t) {
  robot::TrackingParams p;
  p.gain_per_s = t.Number("gain_per_s", 0, 1e4);
  p.max_error_m = t.Number("max_error_m", 1e-4, 1);
  p.max_speed_m_per_s = t.Number("max_speed_m_per_s", 1e-3, 10);
  p.max_rate_rad_per_s = t.Number("max_rate_deg_per_s", 0.1, 3600) * kDegToRad;
  t.Finish();
  return p;
}

// `mobile.base.workspace`: eq. (9)'s ascent; threshold and band for near_limits only.
controller::BaseQualityParams ReadWorkspace(YamlMap q) {
  controller::BaseQualityParams p;
  p.mode = ReadChoice(q, "mode", {"always", "near_limits"},
                      {controller::QualityMode::kAlways, controller::QualityMode::kNearLimits});
  p.gain_xy_m2_per_s = q.Number("gain_m2_per_s", 0, 1e6);
  p.gain_yaw_rad2_per_s = q.Number("yaw_gain_rad2_per_s", 0, 1e6);
  if (p.mode == controller::QualityMode::kNearLimits) {
    p.threshold = q.Number("threshold", -0.125, 0);
    p.band = q.Number("band", 1e-6, 0.125);
  }
  q.Finish();
  return p;
}

// `influence_m` and `gain_m_per_s` of the zone's and the obstacles' fields.
template <typename Field>
Field ReadRepulsion(YamlMap z, Field field) {
  field.influence_m = z.Number("influence_m", 1e-3, 10);
  field.gain_m_per_s = z.Number("gain_m_per_s", 0, 10);
  z.Finish();
  return field;
}

robot::BaseParams ReadBase(YamlMap b) {
  robot::BaseParams p;
  p.enabled = b.Boolean("enabled");
  p.workspace = ReadWorkspace(b.Map("workspace"));
  p.repulsion = ReadRepulsion(b.Map("repulsion"), controller::ZoneRepulsionParams{});
  if (b.Has("obstacles")) {  // absent: the platform avoids nothing (the paper's open room)
    p.obstacles.enabled = true;
    p.obstacles = ReadRepulsion(b.Map("obstacles"), p.obstacles);
  }
  b.Finish();
  return p;
}

geometry::BaseZoneParams ReadZone(YamlMap z) {
  geometry::BaseZoneParams p;
  using Shape = geometry::BaseZoneParams::Shape;
  p.shape = ReadChoice(z, "shape", {"box", "cylinder", "capsule", "platform"},
                       {Shape::kBox, Shape::kCylinder, Shape::kCapsule, Shape::kPlatform});
  p.margin_m = z.Number("margin_m", 0, 2);
  p.height_m = z.Number("height_m", 0, 5);
  if (p.shape == Shape::kPlatform) z.Check(p.Validate());  // height_m must be 0
  p.first_link = z.Integer("first_link", 1, controller::kMaxJoints);
  z.Finish();
  return p;
}

// The mobile manipulator's section (`mobile:`).
robot::MobileControllerParams ReadMobileParams(YamlMap m) {
  robot::MobileControllerParams p;
  p.admittance = ReadAdmittance(m.Map("admittance"));
  p.cartesian = ReadCartesianLaw(m.Map("cartesian"));
  p.force_limit = ReadForceLimit(m.Map("force_limit"));
  p.measured_force = m.Has("measured_force") && m.Boolean("measured_force");
  p.tracking = ReadTracking(m.Map("tracking"));
  p.base = ReadBase(m.Map("base"));
  p.zone = ReadZone(m.Map("zone"));
  m.Finish();
  return p;
}

controller::ConstraintEstimatorParams ReadEstimator(YamlMap e) {
  using Fallback = controller::ConstraintEstimatorParams::Fallback;
  controller::ConstraintEstimatorParams p;
  p.window_size = e.Integer("window_size", 1, 100000);
  p.deadband_m_per_s = e.Number("deadband_m_per_s", 0, 10);
  p.fallback = ReadChoice(e, "fallback", {"last_valid", "initial_axis"},
                          {Fallback::kLastValid, Fallback::kInitialAxis});
  p.lag_compensation = e.Has("lag_compensation") && e.Boolean("lag_compensation");
  p.reversal_guard = e.Has("reversal_guard") && e.Boolean("reversal_guard");
  e.Finish();
  return p;
}

controller::DirectionSearchParams ReadStartupSearch(YamlMap d) {
  controller::DirectionSearchParams p;
  p.enabled = d.Boolean("enabled");
  p.stall_time_s = d.Number("stall_time_s", 1e-3, 100);
  p.stall_scale = d.Number("stall_scale", -1, 0.99);
  p.cone_rate_rad_per_s = d.Number("cone_rate_deg_per_s", 1e-3, 1e4) * kDegToRad;
  p.max_cone_rad = d.Angle("max_cone", 1e-6, M_PI);
  p.azimuth_rate_rad_per_s = d.Number("azimuth_rate_deg_per_s", 1e-3, 1e5) * kDegToRad;
  p.handover_travel_m = d.Number("handover_travel_m", 1e-4, 1);
  d.Finish();
  return p;
}

// The impedance layer's section and those both set-point laws share (the rest: ReadParams).
void ReadSharedSections(YamlMap& top, robot::ControllerParams* p) {
  {
    YamlMap imp = top.Map("impedance");
    p->impedance.stiffness_Nm_per_rad = imp.Number("stiffness_Nm_per_rad", 1e-3, 1e5);
    p->impedance.damping_ratio = imp.Number("damping_ratio", 1e-3, 10);
    imp.Finish();
  }
  p->force_limit = ReadForceLimit(top.Map("force_limit"));
  {
    YamlMap n = top.Map("null_space");
    p->null_space.gain_per_s = n.Number("gain_per_s", 0, 1e3);
    p->null_space.max_speed_rad_per_s = n.Number("max_speed_deg_per_s", 1e-3, 1e4) * kDegToRad;
    n.Finish();
  }
}

}  // namespace

namespace internal {

ParameterFile ReadParams(YamlMap top, std::optional<double> control_period_s) {
  ParameterFile p;
  p.pinv_damping = top.Number("pinv_damping", 0, 1);
  p.setpoint_limit_margin_rad = top.Angle("setpoint_limit_margin", 0, 0.5);
  p.estimator = ReadEstimator(top.Map("estimator"));
  ReadSharedSections(top, &p);
  {
    YamlMap j = top.Map("joint");
    p.joint.kappa_d_N_per_s = j.Number("kappa_d_N_per_s", 1e-6, 1e5);
    p.joint.k_cor_per_s = j.Number("k_cor_per_s", 0, 1e4);
    p.joint.measured_torque = j.Has("measured_torque") && j.Boolean("measured_torque");
    if (j.Has("forearm_clearance")) {
      YamlMap c = j.Map("forearm_clearance");
      p.joint.clearance_gain_per_s = c.Number("gain_per_s", 0, 1e3);
      p.joint.clearance_free_angle_rad = c.Angle("free_angle", 0, 179.9 * kDegToRad);
      p.joint.clearance_turn_radius_m = c.Number("turn_radius_m", 1e-3, 100);
      c.Finish();
    }
    j.Finish();
  }
  p.follow = ReadCartesianLaw(top.Map("follow"));
  p.startup_search = ReadStartupSearch(top.Map("startup_search"));
  {
    YamlMap g = top.Map("give_up");
    p.give_up.time_s = g.Number("time_s", 1e-3, 3600);
    p.give_up.travel_m = g.Number("travel_m", 1e-4, 1);
    g.Finish();
  }
  if (top.Has("faults")) p.faults = ReadFaults(top.Map("faults"));
  if (top.Has("approach")) p.approach = ReadApproachParams(top.Map("approach"));
  if (top.Has("mobile")) p.mobile = ReadMobileParams(top.Map("mobile"));
  top.Finish();
  // Once, the whole: what the controllers' constructors will check, at the file's field.
  top.Check(robot::ValidateControllerParams(p, control_period_s));
  return p;
}

}  // namespace internal

ParameterFile LoadParamsFile(const std::string& path, std::optional<double> control_period_s) {
  return internal::ReadParams(YamlMap(LoadYamlFile(path), path, ""), control_period_s);
}

ParameterFile LoadParamsFromYaml(const std::string& yaml_text, const std::string& source_name,
                                 std::optional<double> control_period_s) {
  return internal::ReadParams(YamlMap(ParseYaml(yaml_text, source_name), source_name, ""),
                              control_period_s);
}

SensorFaults LoadFaultsFile(const std::string& path) {
  YamlMap top(LoadYamlFile(path), path, "");
  SensorFaults faults = ReadFaults(top.Map("faults"));
  top.Finish();
  return faults;
}

}  // namespace ajar::config
