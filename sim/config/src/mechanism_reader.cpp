// Reading a world file's mechanisms (`mechanisms:`, worlds/README.md): a body in the file or a
// URDF, its handle, dynamics and task, checked where they are read.
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "ajar/geometry/articulated_object.h"
#include "readers.h"

namespace ajar::config {
namespace internal {

geometry::CollisionShape ReadShapeFields(YamlMap& s, double max_size_m, bool with_pose) {
  geometry::CollisionShape shape;
  const bool box = s.Has("size_m"), cylinder = s.Has("radius_m") || s.Has("length_m");
  if (box && cylinder)
    s.Fail(
        ConfigProblem{"size_m", "", "a box or a cylinder",
                      "give 'size_m' (a box) or 'radius_m' and 'length_m' (a cylinder), not both"});
  if (box) {
    shape.kind = geometry::CollisionShape::Kind::kBox;
    shape.box_size_m = s.Vector3("size_m", 1e-3, max_size_m);
  } else if (cylinder) {
    shape.kind = geometry::CollisionShape::Kind::kCylinder;
    shape.radius_m = s.Number("radius_m", 1e-3, max_size_m);
    shape.length_m = s.Number("length_m", 1e-3, max_size_m);
  } else {
    s.Fail(
        ConfigProblem{"size_m", "", "a box or a cylinder",
                      "missing (required: 'size_m' for a box, or 'radius_m' and 'length_m' for a "
                      "cylinder)"});
  }
  if (with_pose) shape.X_LS = s.Pose("pose");
  return shape;
}

namespace {

constexpr double kMaxHandleGap_m = 0.3;     // handle point to the moving body's shapes
constexpr double kMaxHandleToShape_m = 0.03;  // handle point to its own shape (the hand holds it)
constexpr double kMinLeverArm_m = 0.02;     // rotating joints: handle point to the axis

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
      return std::max(0.0, p_S.norm() - shape.radius_m);    case geometry::CollisionShape::Kind::kConvex: {
      // A lower bound: the distance to the hull's bounding box.
      Eigen::AlignedBox3d box;
      if (shape.hull)
        for (const Eigen::Vector3d& v : shape.hull->vertices) box.extend(v);
      return box.isEmpty() ? p_S.norm() : std::sqrt(box.squaredExteriorDistance(p_S));
    }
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
    if (gap > kMaxHandleToShape_m) {
      h.Fail(ConfigProblem{
          "point_m", "", "within " + metres(kMaxHandleToShape_m) + " of the handle's shape",
          "the handle point is " + metres(gap) + " from the handle's shape, expected within " +
              metres(kMaxHandleToShape_m) + " (the hand holds the handle)"});
    }
    s->handle_shape = shape;
  }
  double gap = std::numeric_limits<double>::infinity();
  for (const auto& shape : s->shapes) gap = std::min(gap, DistanceToShape(shape, p_MH));
  if (gap > kMaxHandleGap_m) {
    h.Fail(ConfigProblem{"point_m", "", "within " + metres(kMaxHandleGap_m) + " of the moving body",
                         "the handle point is " + metres(gap) +
                             " from the moving body, expected within " + metres(kMaxHandleGap_m) +
                             " (a handle belongs to the body it moves)"});
  }
  if (s->rotates()) {
    const Eigen::Vector3d r = s->p_WH - s->p_WA;
    const double lever = (r - r.dot(s->axis_W) * s->axis_W).norm();
    if (lever < kMinLeverArm_m) {
      h.Fail(ConfigProblem{
          "point_m", "", "at least " + metres(kMinLeverArm_m) + " from the joint axis",
          "the handle point is " + metres(lever) + " from the joint axis, expected at least " +
              metres(kMinLeverArm_m) + " (on the axis it has no direction to move)"});
    }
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
        if (task.Has(key))
          task.Fail(ConfigProblem{key, "", "'target_turns'",
                                  "a crank's target is given in turns: write 'target_turns'"});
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
  else
    m.Fail(ConfigProblem{"type", "", "'revolute', 'prismatic' or 'continuous'",
                         "expected 'revolute', 'prismatic' or 'continuous', got '" + type + "'"});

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
          m.Fail(ConfigProblem{key, "", "no limits on a continuous joint",
                               "a continuous joint (a crank) has no limits: remove it, or make it "
                               "'type: revolute'"});
      s.lower = -std::numeric_limits<double>::infinity();
      s.upper = std::numeric_limits<double>::infinity();
      break;
  }
  ReadTask(m.Map("task"), Eigen::Matrix3d::Identity(), &s);
  return s;
}

// A mechanism from a URDF (`urdf`, `pose`) and the fields URDF lacks, inline or in a `side` file.
// Shapes of the URDF's base link become static furniture.
MechanismSpec ReadUrdfMechanism(YamlMap& m, MechanismSpec s,
                                std::vector<FurnitureSpec>* furniture) {
  s.urdf_path = ResolvePath(m.file(), m.String("urdf"));
  geometry::ArticulatedObject urdf;
  try {
    urdf = geometry::ReadArticulatedObjectUrdf(s.urdf_path);
  } catch (const geometry::ModelError& e) {
    m.Fail(ConfigProblem{"urdf", "", e.expected(), e.what()});
  }
  const Eigen::Isometry3d X_WF = m.Pose("pose");
  switch (urdf.joint_type) {
    case geometry::ArticulatedObject::Joint::kRevolute:
      s.type = MechanismSpec::Type::kRevolute;
      break;
    case geometry::ArticulatedObject::Joint::kPrismatic:
      s.type = MechanismSpec::Type::kPrismatic;
      break;
    case geometry::ArticulatedObject::Joint::kContinuous:
      s.type = MechanismSpec::Type::kContinuous;
      break;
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
    YamlMap side(LoadYamlFile(side_path), side_path, "");
    read_side(side);
    side.Finish();
  } else {
    read_side(m);
  }
  for (std::size_t i = 0; i < urdf.base_shapes.size(); ++i) {
    FurnitureSpec piece;
    piece.name = s.name + "/" + urdf.base_link +
                 (urdf.base_shapes.size() > 1 ? "/" + std::to_string(i) : "");
    piece.X_WF = X_WF;
    piece.shape = urdf.base_shapes[i];
    furniture->push_back(piece);
  }
  return s;
}

}  // namespace

MechanismSpec ReadMechanism(YamlMap m, std::vector<FurnitureSpec>* furniture) {
  MechanismSpec s;
  s.name = m.String("name");
  s = m.Has("urdf") ? ReadUrdfMechanism(m, s, furniture) : ReadYamlMechanism(m, s);
  m.Finish();
  return s;
}

}  // namespace internal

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
  inertial = internal::SolidInertial(box, mass_kg);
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

}  // namespace ajar::config
