#include "ajar/config/world_file.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>

#include "ajar/config/data_dir.h"
#include "ajar/config/yaml_reader.h"
#include "ajar/geometry/articulated_object.h"
#include "ajar/geometry/platform.h"
#include "ajar/robot/robot_model.h"

namespace ajar::config {

using robot::Actuation;
using robot::ControllerKind;
using robot::ControllerKindFromString;
using robot::MobileBaseSpec;
using robot::MobileControllerParams;
using robot::RobotSpec;

namespace {

namespace fs = std::filesystem;
using config::YamlMap;

std::string ResolvePath(const std::string& relative_to_file, const std::string& path) {
  fs::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(relative_to_file).parent_path() / p).lexically_normal().string();
}

controller::NullSpacePostureParams ReadNullSpace(YamlMap map, double pinv_damping) {
  controller::NullSpacePostureParams p;
  p.gain_per_s = map.Number("gain_per_s", 0, 1e3);
  p.max_speed_rad_per_s = map.Number("max_speed_deg_per_s", 1e-3, 1e4) * M_PI / 180.0;
  p.pinv_damping = pinv_damping;
  map.Finish();
  return p;
}

constexpr double kMaxHandleGap_m = 0.3;     // handle point to the moving body's shapes
constexpr double kMaxHandleToShape_m = 0.03;  // handle point to its own shape (the hand holds it)
constexpr double kMinLeverArm_m = 0.02;     // rotating joints: handle point to the axis

// The shape fields of a mapping: `size_m` (a box, full edges) or `radius_m` and `length_m` (a
// cylinder along the pose's z axis), and `pose` when `with_pose`; sizes in [0.001, max_size_m].
geometry::CollisionShape ReadShapeFields(YamlMap& s, double max_size_m, bool with_pose) {
  geometry::CollisionShape shape;
  const bool box = s.Has("size_m"), cylinder = s.Has("radius_m") || s.Has("length_m");
  if (box && cylinder)
    s.Fail("size_m", "give 'size_m' (a box) or 'radius_m' and 'length_m' (a cylinder), not both");
  if (box) {
    shape.kind = geometry::CollisionShape::Kind::kBox;
    shape.box_size_m = s.Vector3("size_m", 1e-3, max_size_m);
  } else if (cylinder) {
    shape.kind = geometry::CollisionShape::Kind::kCylinder;
    shape.radius_m = s.Number("radius_m", 1e-3, max_size_m);
    shape.length_m = s.Number("length_m", 1e-3, max_size_m);
  } else {
    s.Fail("size_m", "missing (required: 'size_m' for a box, or 'radius_m' and 'length_m' for a cylinder)");
  }
  if (with_pose) shape.X_LS = s.Pose("pose");
  return shape;
}

geometry::CollisionShape ReadShape(YamlMap s, double max_size_m) {
  geometry::CollisionShape shape = ReadShapeFields(s, max_size_m, true);
  s.Finish();
  return shape;
}

// Mass properties of a solid box or cylinder of `mass_kg` about its centre, in its own axes.
geometry::Inertial SolidInertial(const geometry::CollisionShape& shape, double mass_kg) {
  geometry::Inertial in;
  in.mass_kg = mass_kg;
  Eigen::Vector3d I = Eigen::Vector3d::Zero();
  if (shape.kind == geometry::CollisionShape::Kind::kBox) {
    const Eigen::Vector3d s2 = shape.box_size_m.cwiseProduct(shape.box_size_m);
    I = mass_kg / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
  } else if (shape.kind == geometry::CollisionShape::Kind::kCylinder) {
    const double r2 = shape.radius_m * shape.radius_m, l2 = shape.length_m * shape.length_m;
    const double across = mass_kg * (3 * r2 + l2) / 12.0;
    I = Eigen::Vector3d(across, across, mass_kg * r2 / 2.0);
  } else {
    I.setConstant(0.4 * mass_kg * shape.radius_m * shape.radius_m);
  }
  in.I_C_L = I.asDiagonal();
  return in;
}

// Distance from point p (in the frame the shape's X_LS is given in) to the solid shape, m.
double DistanceToShape(const geometry::CollisionShape& shape, const Eigen::Vector3d& p) {
  const Eigen::Vector3d p_S = shape.X_LS.inverse() * p;
  switch (shape.kind) {
    case geometry::CollisionShape::Kind::kBox:
      return (p_S.cwiseAbs() - shape.box_size_m / 2).cwiseMax(0.0).norm();
    case geometry::CollisionShape::Kind::kCylinder: {
      const double radial = std::max(0.0, std::hypot(p_S.x(), p_S.y()) - shape.radius_m);
      const double axial = std::max(0.0, std::abs(p_S.z()) - shape.length_m / 2);
      return std::hypot(radial, axial);
    }
    case geometry::CollisionShape::Kind::kSphere:
      return std::max(0.0, p_S.norm() - shape.radius_m);
  }
  return 0;
}

// `handle: {point_m, shape}` with positions in frame G (W for a YAML mechanism, the URDF's base
// frame for a URDF one). Needs s->shapes, s->X_WM and the axis set.
void ReadHandle(YamlMap h, const Eigen::Isometry3d& X_WG, MechanismSpec* s) {
  const Eigen::Vector3d p_GH = h.Vector3("point_m");
  s->p_WH = X_WG * p_GH;
  const Eigen::Isometry3d X_MW = s->X_WM.inverse();
  const Eigen::Vector3d p_MH = X_MW * s->p_WH;
  const auto metres = [](double d) {
    std::ostringstream text;
    text << std::setprecision(3) << d << " m";
    return text.str();
  };
  if (h.Has("shape")) {
    geometry::CollisionShape shape = ReadShape(h.Map("shape"), 1.0);
    shape.X_LS = X_MW * X_WG * shape.X_LS;
    const double gap = DistanceToShape(shape, p_MH);
    if (gap > kMaxHandleToShape_m)
      h.Fail("point_m", "the handle point is " + metres(gap) + " from the handle's shape, expected within " +
                            metres(kMaxHandleToShape_m) + " (the hand holds the handle)");
    s->handle_shape = shape;
  }
  double gap = std::numeric_limits<double>::infinity();
  for (const auto& shape : s->shapes) gap = std::min(gap, DistanceToShape(shape, p_MH));
  if (gap > kMaxHandleGap_m)
    h.Fail("point_m", "the handle point is " + metres(gap) + " from the moving body, expected within " +
                          metres(kMaxHandleGap_m) + " (a handle belongs to the body it moves)");
  if (s->rotates()) {
    const Eigen::Vector3d r = s->p_WH - s->p_WA;
    const double lever = (r - r.dot(s->axis_W) * s->axis_W).norm();
    if (lever < kMinLeverArm_m)
      h.Fail("point_m", "the handle point is " + metres(lever) + " from the joint axis, expected at least " +
                            metres(kMinLeverArm_m) + " (on the axis it has no direction to move)");
  }
  h.Finish();
}

// Damping, friction and spring, in the units of the joint type.
void ReadDynamics(YamlMap& m, MechanismSpec* s) {
  if (s->rotates()) {
    s->damping = m.Number("damping_Nms_per_rad", 0, 1e4);
    s->friction = m.Number("friction_Nm", 0, 1e4);
    s->spring_stiffness = m.Number("spring_Nm_per_rad", 0, 1e4);
    s->spring_preload = m.Number("preload_Nm", 0, 1e4);
  } else {
    s->damping = m.Number("damping_Ns_per_m", 0, 1e4);
    s->friction = m.Number("friction_N", 0, 1e4);
    s->spring_stiffness = m.Number("spring_N_per_m", 0, 1e5);
    s->spring_preload = m.Number("preload_N", 0, 1e4);
  }
}

// `task`; the initial direction is in frame G (axes R_WG). Needs s->upper.
void ReadTask(YamlMap task, const Eigen::Matrix3d& R_WG, MechanismSpec* s) {
  switch (s->type) {
    case MechanismSpec::Type::kRevolute:
      s->target = task.Angle("target", 1e-6, s->upper);
      break;
    case MechanismSpec::Type::kPrismatic:
      s->target = task.Number("target_m", 1e-6, s->upper);
      break;
    case MechanismSpec::Type::kContinuous:
      for (const char* key : {"target_deg", "target_rad"})
        if (task.Has(key)) task.Fail(key, "a crank's target is given in turns: write 'target_turns'");
      s->target = task.Number("target_turns", 1e-3, 1000) * 2 * M_PI;
      break;
  }
  s->time_limit_s = task.Number("time_limit_s", 1e-3, 3600);
  s->initial_direction_W = R_WG * task.UnitVector3("initial_direction");
  if (task.Has("robot_base_pose")) s->robot_base_pose = task.Pose("robot_base_pose");
  task.Finish();
}

MechanismSpec ReadYamlMechanism(YamlMap& m, MechanismSpec s) {
  const std::string type = m.String("type");
  if (type == "revolute") s.type = MechanismSpec::Type::kRevolute;
  else if (type == "prismatic") s.type = MechanismSpec::Type::kPrismatic;
  else if (type == "continuous") s.type = MechanismSpec::Type::kContinuous;
  else m.Fail("type", "expected 'revolute', 'prismatic' or 'continuous', got '" + type + "'");

  s.axis_W = m.UnitVector3("axis");
  if (s.rotates()) s.p_WA = m.Vector3("axis_point_m");
  {
    YamlMap body = m.Map("body");
    geometry::CollisionShape shape = ReadShapeFields(body, 10, true);
    body.Finish();
    s.X_WM = shape.X_LS;
    shape.X_LS = Eigen::Isometry3d::Identity();
    s.shapes = {shape};
    s.inertial = SolidInertial(shape, m.Number("mass_kg", 1e-3, 1e3));
  }
  ReadHandle(m.Map("handle"), Eigen::Isometry3d::Identity(), &s);
  ReadDynamics(m, &s);
  switch (s.type) {
    case MechanismSpec::Type::kRevolute:
      s.lower = m.Angle("lower", -2 * M_PI, 0);
      s.upper = m.Angle("upper", 0, 2 * M_PI);
      break;
    case MechanismSpec::Type::kPrismatic:
      s.lower = m.Number("lower_m", -5, 0);
      s.upper = m.Number("upper_m", 0, 5);
      break;
    case MechanismSpec::Type::kContinuous:
      for (const char* key : {"lower", "upper", "lower_deg", "upper_deg", "lower_rad", "upper_rad"})
        if (m.Has(key))
          m.Fail(key, "a continuous joint (a crank) has no limits: remove it, or make it 'type: revolute'");
      s.lower = -std::numeric_limits<double>::infinity();
      s.upper = std::numeric_limits<double>::infinity();
      break;
  }
  ReadTask(m.Map("task"), Eigen::Matrix3d::Identity(), &s);
  return s;
}

// A mechanism from a URDF (`urdf`, `pose`) and the fields URDF lacks, inline or in a `side` file.
// Shapes of the URDF's base link become static furniture.
MechanismSpec ReadUrdfMechanism(YamlMap& m, MechanismSpec s, std::vector<FurnitureSpec>* furniture) {
  s.urdf_path = ResolvePath(m.file(), m.String("urdf"));
  geometry::ArticulatedObject urdf;
  try {
    urdf = geometry::ReadArticulatedObjectUrdf(s.urdf_path);
  } catch (const geometry::ModelError& e) {
    m.Fail("urdf", e.what());
  }
  const Eigen::Isometry3d X_WF = m.Pose("pose");
  switch (urdf.joint_type) {
    case geometry::ArticulatedObject::Joint::kRevolute: s.type = MechanismSpec::Type::kRevolute; break;
    case geometry::ArticulatedObject::Joint::kPrismatic: s.type = MechanismSpec::Type::kPrismatic; break;
    case geometry::ArticulatedObject::Joint::kContinuous: s.type = MechanismSpec::Type::kContinuous; break;
  }
  s.X_WM = X_WF * urdf.X_FM;
  s.axis_W = s.X_WM.linear() * urdf.axis_M;
  s.p_WA = s.X_WM.translation();
  s.shapes = urdf.moving_shapes;
  s.inertial = urdf.inertial;
  s.lower = urdf.lower;
  s.upper = urdf.upper;
  const auto read_side = [&](YamlMap& side) {
    ReadHandle(side.Map("handle"), X_WF, &s);
    ReadDynamics(side, &s);
    ReadTask(side.Map("task"), X_WF.linear(), &s);
  };
  if (m.Has("side")) {
    const std::string side_path = ResolvePath(m.file(), m.String("side"));
    YamlMap side(config::LoadYamlFile(side_path), side_path, "");
    read_side(side);
    side.Finish();
  } else {
    read_side(m);
  }
  for (std::size_t i = 0; i < urdf.base_shapes.size(); ++i) {
    FurnitureSpec piece;
    piece.name = s.name + "/" + urdf.base_link + (urdf.base_shapes.size() > 1 ? "/" + std::to_string(i) : "");
    piece.X_WF = X_WF;
    piece.shape = urdf.base_shapes[i];
    furniture->push_back(piece);
  }
  return s;
}

MechanismSpec ReadMechanism(YamlMap m, std::vector<FurnitureSpec>* furniture) {
  MechanismSpec s;
  s.name = m.String("name");
  s = m.Has("urdf") ? ReadUrdfMechanism(m, s, furniture) : ReadYamlMechanism(m, s);
  m.Finish();
  return s;
}

// Robots shipped in worlds/robots, by name.
struct ShippedRobot {
  const char* name;
  const char* urdf;
  const char* base_link;
  const char* ee_link;
  Actuation actuation;
  const char* ft_sensor_link;  // "" for none
  const char* platform_link;   // "" for a stationary arm
};
constexpr ShippedRobot kShippedRobots[] = {
    {"lwr4", "lwr4.urdf", "lwr_base", "lwr_ee", Actuation::kTorque, "", ""},
    {"ur5_mobile", "ur5_mobile.urdf", "base_link", "grasp_point", Actuation::kVelocity, "ft_sensor",
     "mobile_base"},
};

// The platform's drives and their limits (`mobile_base:`); X_WP from the robot's base_pose.
MobileBaseSpec ReadMobileBase(YamlMap b, const std::string& platform_link, const Eigen::Isometry3d& X_WP) {
  MobileBaseSpec base;
  base.platform_link = platform_link;
  base.X_WP = X_WP;
  base.max_speed_m_per_s = b.Number("max_speed_m_per_s", 1e-3, 10);
  constexpr double kDegToRad = M_PI / 180.0;
  base.max_yaw_rate_rad_per_s = b.Number("max_yaw_rate_deg_per_s", 0.1, 600) * kDegToRad;
  base.max_accel_m_per_s2 = b.Number("max_accel_m_per_s2", 1e-3, 100);
  base.max_yaw_accel_rad_per_s2 = b.Number("max_yaw_accel_deg_per_s2", 0.1, 6000) * kDegToRad;
  base.max_force_N = b.Number("max_force_N", 1, 1e5);
  base.max_torque_Nm = b.Number("max_torque_Nm", 1, 1e5);
  b.Finish();
  return base;
}

constexpr double kServoMaxTimeStep_s = 0.001;

// A platform frame stands on the floor and turns about z only.
bool OnTheFloor(const Eigen::Isometry3d& X_WP) {
  return std::abs(X_WP.translation().z()) <= 1e-9 &&
         (X_WP.linear().col(2) - Eigen::Vector3d::UnitZ()).norm() <= 1e-9;
}
constexpr const char* kNotOnTheFloor =
    "a mobile robot's platform stands on the floor: expected z 0 and a rotation about z only "
    "(rpy_deg [0, 0, yaw])";  // the servo's bandwidth bound assumes 1 kHz at most

// The seed posture and home against the robot's own joints, here where the file can be named.
void CheckAgainstChain(YamlMap& r, const RobotSpec& robot) {
  std::optional<robot::RobotMismatch> mismatch;
  try {
    const geometry::KinematicChain chain =
        geometry::KinematicChain::FromUrdfFile(robot.urdf_path, robot.base_link, robot.ee_link);
    mismatch = robot::RobotChainMismatch(robot, chain);
  } catch (const geometry::ModelError& e) {
    r.Fail(robot.model.empty() ? "urdf" : "model", e.what());
  }
  if (!mismatch) return;
  const std::string key = mismatch->field + (r.Has(mismatch->field + "_rad") ? "_rad" : "_deg");
  r.Fail(key, mismatch->what);
}

RobotSpec ReadRobot(YamlMap r, const std::string& world_path) {
  RobotSpec robot;
  std::string platform_link;
  if (r.Has("model")) {
    robot.model = r.String("model");
    for (const char* key : {"urdf", "base_link", "ee_link", "actuation", "ft_sensor_link", "platform_link"})
      if (r.Has(key))
        r.Fail(key, "give 'model' (a shipped robot) or 'urdf' with 'base_link' and 'ee_link', not both");
    std::string known;
    for (const ShippedRobot& shipped : kShippedRobots) {
      known += (known.empty() ? "'" : ", '") + std::string(shipped.name) + "'";
      if (robot.model != shipped.name) continue;
      robot.urdf_path = (fs::path(DataDir()) / "robots" / shipped.urdf).lexically_normal().string();
      robot.base_link = shipped.base_link;
      robot.ee_link = shipped.ee_link;
      robot.actuation = shipped.actuation;
      robot.ft_sensor_link = shipped.ft_sensor_link;
      platform_link = shipped.platform_link;
    }
    if (robot.urdf_path.empty())
      r.Fail("model", "unknown robot model '" + robot.model + "', expected one of " + known +
                          " (or give 'urdf', 'base_link' and 'ee_link')");
  } else {
    robot.urdf_path = ResolvePath(world_path, r.String("urdf"));
    robot.base_link = r.String("base_link");
    robot.ee_link = r.String("ee_link");
    const std::string actuation = r.String("actuation");
    if (actuation == "torque") robot.actuation = Actuation::kTorque;
    else if (actuation == "velocity") robot.actuation = Actuation::kVelocity;
    else r.Fail("actuation", "expected 'torque' or 'velocity', got '" + actuation + "'");
    if (r.Has("ft_sensor_link")) robot.ft_sensor_link = r.String("ft_sensor_link");
    if (r.Has("platform_link")) platform_link = r.String("platform_link");
  }
  const Eigen::Isometry3d X_W_root = r.Pose("base_pose");
  robot.X_WB = X_W_root;
  if (!platform_link.empty()) {
    if (!OnTheFloor(X_W_root)) r.Fail("base_pose", kNotOnTheFloor);
    geometry::PlatformModel platform;
    try {
      platform = geometry::ReadPlatform(robot.urdf_path, platform_link, robot.base_link);
    } catch (const geometry::ModelError& e) {
      r.Fail(robot.model.empty() ? "urdf" : "model", e.what());
    }
    robot.mobile_base = ReadMobileBase(r.Map("mobile_base"), platform_link, X_W_root);
    robot.mobile_base->X_PA = platform.X_PA;
    robot.X_WB = X_W_root * platform.X_PA;
  } else if (r.Has("mobile_base")) {
    r.Fail("mobile_base", "this robot has no platform (give 'platform_link' with a URDF robot)");
  }
  if (robot.actuation == Actuation::kVelocity) {
    YamlMap s = r.Map("servo");
    // Explicit integration of the servo is stable for w dt well under 1.
    robot.servo.bandwidth_hz = s.Number("bandwidth_hz", 0.1, 0.1 / (2 * M_PI * kServoMaxTimeStep_s));
    robot.servo.damping_ratio = s.Number("damping_ratio", 1e-3, 10);
    robot.servo.max_tracking_error_rad = s.Angle("max_tracking_error", 1e-6, 1);
    s.Finish();
  } else if (r.Has("servo")) {
    r.Fail("servo", "a torque-controlled robot has no joint servo: remove it");
  }
  robot.seed_posture_rad = r.Angles("seed_posture");
  if (r.Has("home_deg") || r.Has("home_rad") || r.Has("home")) robot.home_rad = r.Angles("home");
  if (r.Has("grasp_max_force_N")) robot.grasp_max_force_N = r.Number("grasp_max_force_N", 1e-3, 1e6);
  CheckAgainstChain(r, robot);
  r.Finish();
  return robot;
}

}  // namespace

double MechanismSpec::handle_radius_m() const {
  if (!rotates()) return 0;
  const Eigen::Vector3d r_W = p_WH - p_WA;
  return (r_W - r_W.dot(axis_W) * axis_W).norm();
}

void MechanismSpec::SetBox(const Eigen::Vector3d& size_m, const Eigen::Isometry3d& X_WM_box,
                           double mass_kg) {
  geometry::CollisionShape box;
  box.kind = geometry::CollisionShape::Kind::kBox;
  box.box_size_m = size_m;
  X_WM = X_WM_box;
  shapes = {box};
  inertial = SolidInertial(box, mass_kg);
}

Eigen::Isometry3d MechanismSpec::OpeningMotion_W(double opening) const {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (type == Type::kPrismatic) {
    motion.translation() = opening * axis_W;
  } else {
    // Rotation about the line through p_WA: p -> p_WA + R (p - p_WA).
    motion.linear() = Eigen::AngleAxisd(opening, axis_W).toRotationMatrix();
    motion.translation() = p_WA - motion.linear() * p_WA;
  }
  return motion;
}

const char* ToString(MechanismSpec::Type type) {
  switch (type) {
    case MechanismSpec::Type::kRevolute: return "revolute";
    case MechanismSpec::Type::kPrismatic: return "prismatic";
    case MechanismSpec::Type::kContinuous: return "continuous";
  }
  return "?";
}

RobotSpec WorldSpec::RobotForTask(int index) const {
  RobotSpec r = robot;
  const std::optional<Eigen::Isometry3d>& pose = mechanisms.at(static_cast<std::size_t>(index)).robot_base_pose;
  if (!pose) return r;
  if (r.mobile_base) {
    r.mobile_base->X_WP = *pose;
    r.X_WB = *pose * r.mobile_base->X_PA;
  } else {
    r.X_WB = *pose;
  }
  return r;
}

std::optional<int> WorldSpec::FindMechanism(const std::string& name) const {
  for (std::size_t i = 0; i < mechanisms.size(); ++i)
    if (mechanisms[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

namespace {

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
  faults.velocity_noise_rad_per_s = number("velocity_noise_deg_per_s", 100, 0) * M_PI / 180.0;
  faults.ft_force_noise_N = number("ft_force_noise_N", 1000, 0);
  faults.ft_torque_noise_Nm = number("ft_torque_noise_Nm", 100, 0);
  faults.ft_force_bias_N = number("ft_force_bias_N", 1000, 0);
  faults.ft_torque_bias_Nm = number("ft_torque_bias_Nm", 100, 0);
  faults.control_delay_cycles = f.Has("control_delay_cycles") ? f.Integer("control_delay_cycles", 0, 1000) : 0;
  faults.torque_limit_scale = f.Has("torque_limit_scale") ? f.Number("torque_limit_scale", 0.01, 1) : 1.0;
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
  p.planning_time_s = a.Number("planning_time_s", 1e-3, 600);
  p.speed_fraction = a.Number("speed_fraction", 0.01, 1);
  p.max_acceleration_rad_per_s2 = a.Number("max_acceleration_rad_per_s2", 0.01, 100);
  a.Finish();
  return p;
}

// The mobile manipulator's section (`mobile:`).
MobileControllerParams ReadMobileParams(YamlMap m) {
  MobileControllerParams p;
  {
    YamlMap a = m.Map("admittance");
    p.admittance.mass_kg = a.Number("mass_kg", 1e-3, 1e4);
    p.admittance.damping_Ns_per_m = a.Number("damping_Ns_per_m", 1e-3, 1e6);
    p.admittance.stiffness_N_per_m = a.Number("stiffness_N_per_m", 1e-3, 1e6);
    p.admittance.rot_inertia_kgm2 = a.Number("rot_inertia_kgm2", 1e-6, 1e3);
    p.admittance.rot_damping_Nms_per_rad = a.Number("rot_damping_Nms_per_rad", 1e-6, 1e5);
    if (const std::string why = controller::ValidateAdmittanceParams(p.admittance); !why.empty())
      a.Fail("mass_kg", why);
    a.Finish();
  }
  {
    YamlMap c = m.Map("cartesian");
    p.cartesian.nu_d_m_per_s = c.Number("nu_d_m_per_s", 1e-6, 10);
    p.cartesian.k_cor_per_s = c.Number("k_cor_per_s", 0, 1e4);
    c.Finish();
  }
  {
    YamlMap f = m.Map("force_limit");
    p.force_limit.limit_N = f.Number("limit_N", 1e-3, 1e4);
    p.force_limit.band_N = f.Number("band_N", 1e-3, 1e4);
    f.Finish();
  }
  {
    YamlMap t = m.Map("tracking");
    p.tracking_gain_per_s = t.Number("gain_per_s", 0, 1e4);
    p.max_tracking_error_m = t.Number("max_error_m", 1e-4, 1);
    p.max_speed_m_per_s = t.Number("max_speed_m_per_s", 1e-3, 10);
    p.max_rate_rad_per_s = t.Number("max_rate_deg_per_s", 0.1, 3600) * M_PI / 180.0;
    t.Finish();
  }
  {
    YamlMap b = m.Map("base");
    p.base_enabled = b.Boolean("enabled");
    {
      YamlMap q = b.Map("workspace");
      const std::string mode = q.String("mode");
      if (mode == "always") p.base.quality.mode = controller::QualityMode::kAlways;
      else if (mode == "near_limits") p.base.quality.mode = controller::QualityMode::kNearLimits;
      else q.Fail("mode", "expected 'always' or 'near_limits', got '" + mode + "'");
      p.base.quality.gain_xy_m2_per_s = q.Number("gain_m2_per_s", 0, 1e6);
      p.base.quality.gain_yaw_rad2_per_s = q.Number("yaw_gain_rad2_per_s", 0, 1e6);
      if (p.base.quality.mode == controller::QualityMode::kNearLimits) {
        p.base.quality.threshold = q.Number("threshold", -0.125, 0);
        p.base.quality.band = q.Number("band", 1e-6, 0.125);
      }
      if (const std::string why = controller::ValidateBaseQualityParams(p.base.quality); !why.empty())
        q.Fail("mode", why);
      q.Finish();
    }
    {
      YamlMap z = b.Map("repulsion");
      p.base.zone.influence_m = z.Number("influence_m", 1e-3, 10);
      p.base.zone.gain_m_per_s = z.Number("gain_m_per_s", 0, 10);
      if (const std::string why = controller::ValidateZoneRepulsionParams(p.base.zone); !why.empty())
        z.Fail("influence_m", why);
      z.Finish();
    }
    if (b.Has("obstacles")) {  // absent: the platform avoids nothing (the paper's open room)
      YamlMap o = b.Map("obstacles");
      p.base.obstacles.enabled = true;
      p.base.obstacles.influence_m = o.Number("influence_m", 1e-3, 10);
      p.base.obstacles.gain_m_per_s = o.Number("gain_m_per_s", 0, 10);
      o.Finish();
    }
    b.Finish();
  }
  {
    YamlMap z = m.Map("zone");
    const std::string shape = z.String("shape");
    if (shape == "box") p.zone.shape = geometry::BaseZoneParams::Shape::kBox;
    else if (shape == "cylinder") p.zone.shape = geometry::BaseZoneParams::Shape::kCylinder;
    else z.Fail("shape", "expected 'box' or 'cylinder', got '" + shape + "'");
    p.zone.margin_m = z.Number("margin_m", 0, 2);
    p.zone.height_m = z.Number("height_m", 0, 5);
    p.zone.first_link = z.Integer("first_link", 1, controller::kMaxJoints);
    if (const std::string why = geometry::ValidateBaseZoneParams(p.zone); !why.empty())
      z.Fail("shape", why);
    z.Finish();
  }
  m.Finish();
  return p;
}

ParameterFile ReadParams(YamlMap top) {
  ParameterFile p;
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
  double g_travel_m = 0;
  {
    YamlMap g = top.Map("give_up");
    p.give_up.time_s = g.Number("time_s", 1e-3, 3600);
    g_travel_m = g.Number("travel_m", 1e-4, 1);
    g.Finish();
  }
  p.give_up.stall_scale = p.startup_search.stall_scale;
  p.give_up.travel_m = g_travel_m;
  p.follow.cartesian.pinv_damping = pinv_damping;
  p.follow.force_limit = force_limit;
  p.follow.null_space = null_space;
  if (top.Has("faults")) p.faults = ReadFaults(top.Map("faults"));
  if (top.Has("approach")) p.approach = ReadApproachParams(top.Map("approach"));
  if (top.Has("mobile")) {
    p.mobile = ReadMobileParams(top.Map("mobile"));
    p.mobile->cartesian.pinv_damping = pinv_damping;
    p.mobile->base.pinv_damping = pinv_damping;
  }
  top.Finish();
  return p;
}

}  // namespace

ParameterFile LoadParamsFile(const std::string& path) {
  return ReadParams(YamlMap(config::LoadYamlFile(path), path, ""));
}

ParameterFile LoadParamsFromYaml(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source_name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  return ReadParams(YamlMap(node, source_name, ""));
}

void CheckParamsFitWorld(const WorldSpec& w) {
  if (!w.params.mobile) return;
  // Eq. (3)'s explicit integration is stable only below a step size set by M, D and K.
  const double limit_s = controller::AdmittanceStableStepLimit(w.params.mobile->admittance);
  if (!(w.time_step_s < limit_s))
    throw ConfigError(w.params_path + ": field 'mobile.admittance': at time_step_s " +
                      std::to_string(w.time_step_s) + " of " + w.path +
                      " the admittance's integration is unstable (it needs a step below " +
                      std::to_string(limit_s) + " s: more mass or less stiffness)");
}

SensorFaults LoadFaultsFile(const std::string& path) {
  YamlMap top(config::LoadYamlFile(path), path, "");
  SensorFaults faults = ReadFaults(top.Map("faults"));
  top.Finish();
  return faults;
}

namespace {

// The furniture and mechanisms of `top` (a world file's, or its scene's) into `w`, whose robot is
// read: paths in them resolve against the file they stand in.
void ReadScene(YamlMap& top, WorldSpec* world) {
  WorldSpec& w = *world;
  if (top.Has("furniture")) {
    for (YamlMap f : top.List("furniture")) {
      FurnitureSpec s;
      s.name = f.String("name");
      s.shape = ReadShapeFields(f, 100, false);
      s.X_WF = f.Pose("pose");
      s.unmodelled = f.Has("unmodelled") && f.Boolean("unmodelled");
      f.Finish();
      w.furniture.push_back(s);
    }
  }
  for (YamlMap m : top.List("mechanisms")) {
    MechanismSpec s = ReadMechanism(m, &w.furniture);
    if (s.robot_base_pose && w.robot.mobile_base && !OnTheFloor(*s.robot_base_pose))
      m.Fail("task", std::string("robot_base_pose: ") + kNotOnTheFloor);
    if (w.FindMechanism(s.name)) m.Fail("name", "mechanism name '" + s.name + "' is used twice");
    w.mechanisms.push_back(std::move(s));
  }
  if (w.mechanisms.empty()) top.Fail("mechanisms", "expected at least one mechanism");
}

}  // namespace

WorldSpec LoadWorldFile(const std::string& path, const std::string& params_override_path) {
  YamlMap top(config::LoadYamlFile(path), path, "");
  WorldSpec w;
  w.path = path;
  w.gravity_W = top.Vector3("gravity_m_per_s2", -100, 100);
  w.time_step_s = top.Number("time_step_s", 1e-5, 0.01);
  w.params_path = params_override_path.empty() ? ResolvePath(path, top.String("params"))
                                               : params_override_path;
  if (!params_override_path.empty() && top.Has("params")) top.String("params");  // read: known
  w.robot = ReadRobot(top.Map("robot"), path);
  if (top.Has("scene")) {
    // Another world file's furniture and mechanisms (its robot, parameters and the rest are not
    // read): one scene for several robots.
    if (top.Has("furniture") || top.Has("mechanisms"))
      top.Fail("scene", "a world with a scene takes its furniture and mechanisms from it; give "
                        "either 'scene' or 'furniture'/'mechanisms'");
    const std::string scene_path = ResolvePath(path, top.String("scene"));
    if (fs::weakly_canonical(scene_path) == fs::weakly_canonical(path))
      top.Fail("scene", "the world cannot be its own scene");
    YamlMap scene(config::LoadYamlFile(scene_path), scene_path, "");
    if (scene.Has("scene"))
      top.Fail("scene", "'" + scene_path + "' has a scene of its own; name that one instead");
    ReadScene(scene, &w);
  } else {
    ReadScene(top, &w);
  }
  top.Finish();
  w.params = LoadParamsFile(w.params_path);
  CheckParamsFitWorld(w);
  return w;
}

}  // namespace ajar::config
