#include "ajar/sim/world_file.h"

#include <filesystem>

#include "yaml_reader.h"

namespace ajar::sim {
namespace {

namespace fs = std::filesystem;
using internal::YamlMap;

std::string ResolvePath(const std::string& relative_to_file, const std::string& path) {
  fs::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(relative_to_file).parent_path() / p).lexically_normal().string();
}

controller::NullSpacePostureParams ReadNullSpace(YamlMap map, double pinv_damping) {
  controller::NullSpacePostureParams p;
  p.gain_per_s = map.Number("gain_per_s", 0, 1e3);
  p.pinv_damping = pinv_damping;
  map.Finish();
  return p;
}

MechanismSpec ReadMechanism(YamlMap m) {
  MechanismSpec s;
  s.name = m.String("name");
  const std::string type = m.String("type");
  if (type == "revolute") s.type = MechanismSpec::Type::kRevolute;
  else if (type == "prismatic") s.type = MechanismSpec::Type::kPrismatic;
  else m.Fail("type", "expected 'revolute' or 'prismatic', got '" + type + "'");
  const bool revolute = s.type == MechanismSpec::Type::kRevolute;

  s.axis_W = m.UnitVector3("axis");
  if (revolute) s.p_WA = m.Vector3("axis_point_m");
  s.p_WH = m.Vector3("handle_m");
  {
    YamlMap body = m.Map("body");
    s.body_size_m = body.Vector3("size_m", 1e-3, 10);
    s.X_WM = body.Pose("pose");
    body.Finish();
  }
  s.mass_kg = m.Number("mass_kg", 1e-3, 1e3);
  if (revolute) {
    s.damping = m.Number("damping_Nms_per_rad", 0, 1e4);
    s.friction = m.Number("friction_Nm", 0, 1e4);
    s.spring_stiffness = m.Number("spring_Nm_per_rad", 0, 1e4);
    s.spring_preload = m.Number("preload_Nm", 0, 1e4);
    s.lower = m.Angle("lower", -2 * M_PI, 0);
    s.upper = m.Angle("upper", 0, 2 * M_PI);
  } else {
    s.damping = m.Number("damping_Ns_per_m", 0, 1e4);
    s.friction = m.Number("friction_N", 0, 1e4);
    s.spring_stiffness = m.Number("spring_N_per_m", 0, 1e5);
    s.spring_preload = m.Number("preload_N", 0, 1e4);
    s.lower = m.Number("lower_m", -5, 0);
    s.upper = m.Number("upper_m", 0, 5);
  }
  {
    YamlMap task = m.Map("task");
    s.target = revolute ? task.Angle("target", 1e-6, s.upper) : task.Number("target_m", 1e-6, s.upper);
    s.time_limit_s = task.Number("time_limit_s", 1e-3, 3600);
    s.initial_direction_W = task.UnitVector3("initial_direction");
    task.Finish();
  }
  m.Finish();
  return s;
}

}  // namespace

const char* ToString(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::kJoint: return "joint";
    case ControllerKind::kFollow: return "follow";
  }
  return "?";
}

std::optional<ControllerKind> ControllerKindFromString(const std::string& name) {
  if (name == "joint") return ControllerKind::kJoint;
  if (name == "follow") return ControllerKind::kFollow;
  return std::nullopt;
}

std::optional<int> WorldSpec::FindMechanism(const std::string& name) const {
  for (std::size_t i = 0; i < mechanisms.size(); ++i)
    if (mechanisms[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

ControllerParams LoadParamsFile(const std::string& path) {
  YamlMap top(internal::LoadYamlFile(path), path, "");
  ControllerParams p;
  const double pinv_damping = top.Number("pinv_damping", 0, 1);
  p.setpoint_limit_margin_rad = top.Angle("setpoint_limit_margin", 0, 0.5);
  {
    YamlMap e = top.Map("estimator");
    p.estimator.window_size = e.Integer("window_size", 1, 100000);
    p.estimator.deadband_m_per_s = e.Number("deadband_m_per_s", 0, 10);
    const std::string fallback = e.String("fallback");
    if (fallback == "last_valid") p.estimator.fallback = controller::ConstraintEstimatorParams::Fallback::kLastValid;
    else if (fallback == "initial_axis") p.estimator.fallback = controller::ConstraintEstimatorParams::Fallback::kInitialAxis;
    else e.Fail("fallback", "expected 'last_valid' or 'initial_axis', got '" + fallback + "'");
    e.Finish();
  }
  {
    YamlMap imp = top.Map("impedance");
    p.stiffness_Nm_per_rad = imp.Number("stiffness_Nm_per_rad", 1e-3, 1e5);
    p.damping_ratio = imp.Number("damping_ratio", 1e-3, 10);
    imp.Finish();
  }
  controller::ForceLimitParams force_limit;
  {
    YamlMap f = top.Map("force_limit");
    force_limit.limit_N = f.Number("limit_N", 1e-3, 1e4);
    force_limit.band_N = f.Number("band_N", 1e-3, 1e4);
    f.Finish();
  }
  const controller::NullSpacePostureParams null_space = ReadNullSpace(top.Map("null_space"), pinv_damping);
  {
    YamlMap j = top.Map("joint");
    p.joint.kappa_d_N_per_s = j.Number("kappa_d_N_per_s", 1e-6, 1e5);
    p.joint.k_cor_per_s = j.Number("k_cor_per_s", 0, 1e4);
    j.Finish();
  }
  p.joint.pinv_damping = pinv_damping;
  p.joint.force_limit = force_limit;
  p.joint.null_space = null_space;
  {
    YamlMap f = top.Map("follow");
    p.follow.cartesian.nu_d_m_per_s = f.Number("nu_d_m_per_s", 1e-6, 10);
    p.follow.cartesian.k_cor_per_s = f.Number("k_cor_per_s", 0, 1e4);
    f.Finish();
  }
  {
    YamlMap d = top.Map("startup_search");
    p.startup_search.enabled = d.Boolean("enabled");
    p.startup_search.stall_time_s = d.Number("stall_time_s", 1e-3, 100);
    p.startup_search.stall_scale = d.Number("stall_scale", -1, 0.99);
    constexpr double kDegToRad = M_PI / 180.0;
    p.startup_search.cone_rate_rad_per_s = d.Number("cone_rate_deg_per_s", 1e-3, 1e4) * kDegToRad;
    p.startup_search.max_cone_rad = d.Angle("max_cone", 1e-6, M_PI);
    p.startup_search.azimuth_rate_rad_per_s =
        d.Number("azimuth_rate_deg_per_s", 1e-3, 1e5) * kDegToRad;
    p.startup_search.handover_travel_m = d.Number("handover_travel_m", 1e-4, 1);
    d.Finish();
  }
  p.follow.cartesian.pinv_damping = pinv_damping;
  p.follow.force_limit = force_limit;
  p.follow.null_space = null_space;
  top.Finish();
  return p;
}

WorldSpec LoadWorldFile(const std::string& path, const std::string& params_override_path) {
  YamlMap top(internal::LoadYamlFile(path), path, "");
  WorldSpec w;
  w.path = path;
  w.gravity_W = top.Vector3("gravity_m_per_s2", -100, 100);
  w.time_step_s = top.Number("time_step_s", 1e-5, 0.01);
  w.params_path = params_override_path.empty() ? ResolvePath(path, top.String("params"))
                                               : params_override_path;
  if (!params_override_path.empty() && top.Has("params")) top.String("params");  // read: known
  {
    YamlMap r = top.Map("robot");
    w.robot.urdf_path = ResolvePath(path, r.String("urdf"));
    w.robot.base_link = r.String("base_link");
    w.robot.ee_link = r.String("ee_link");
    w.robot.X_WB = r.Pose("base_pose");
    w.robot.seed_posture_rad = r.Angles("seed_posture");
    r.Finish();
  }
  if (top.Has("furniture")) {
    for (YamlMap f : top.List("furniture")) {
      FurnitureSpec s;
      s.name = f.String("name");
      s.size_m = f.Vector3("size_m", 1e-3, 100);
      s.X_WF = f.Pose("pose");
      f.Finish();
      w.furniture.push_back(s);
    }
  }
  for (YamlMap m : top.List("mechanisms")) {
    MechanismSpec s = ReadMechanism(m);
    if (w.FindMechanism(s.name)) m.Fail("name", "mechanism name '" + s.name + "' is used twice");
    w.mechanisms.push_back(std::move(s));
  }
  if (w.mechanisms.empty()) top.Fail("mechanisms", "expected at least one mechanism");
  top.Finish();
  w.params = LoadParamsFile(w.params_path);
  return w;
}

}  // namespace ajar::sim
