#include "mechanism_urdf.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

namespace ajar::sim::internal {
namespace {

// urdfdom says why it rejects a file only through console_bridge's process-global log; collect
// those lines for the error message instead of letting them reach stderr.
class CapturingLogHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!text_.empty()) text_ += "; ";
    text_ += text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

urdf::ModelInterfaceSharedPtr Parse(const std::string& text, std::string* errors) {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  CapturingLogHandler handler;
  console_bridge::OutputHandler* const previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    model.reset();
    handler.log(e.what(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR, nullptr, 0);
  }
  console_bridge::useOutputHandler(previous);
  *errors = handler.text();
  return model;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  double qx = 0, qy = 0, qz = 0, qw = 1;
  pose.rotation.getQuaternion(qx, qy, qz, qw);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void Fail(const std::string& what) const {
    throw geometry::ModelError(path_ + ": " + what);
  }

  std::vector<geometry::CollisionShape> Shapes(const urdf::Link& link) const {
    std::vector<geometry::CollisionShape> shapes;
    for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      const std::string where = "link '" + link.name + "': collision ";
      geometry::CollisionShape shape;
      shape.X_LS = ToIsometry(collision->origin);
      const urdf::Geometry& g = *collision->geometry;
      switch (g.type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(g);
          shape.kind = geometry::CollisionShape::Kind::kBox;
          shape.box_size_m = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
          if (!(shape.box_size_m.minCoeff() > 0) || !shape.box_size_m.allFinite())
            Fail(where + "box needs finite positive sizes");
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
          shape.kind = geometry::CollisionShape::Kind::kCylinder;
          shape.radius_m = cylinder.radius;
          shape.length_m = cylinder.length;
          if (!(shape.radius_m > 0) || !(shape.length_m > 0) || !std::isfinite(shape.radius_m) ||
              !std::isfinite(shape.length_m))
            Fail(where + "cylinder needs a finite positive radius and length");
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& sphere = static_cast<const urdf::Sphere&>(g);
          shape.kind = geometry::CollisionShape::Kind::kSphere;
          shape.radius_m = sphere.radius;
          if (!(shape.radius_m > 0) || !std::isfinite(shape.radius_m))
            Fail(where + "sphere needs a finite positive radius");
          break;
        }
        default:
          Fail(where + "must be a box, cylinder or sphere (meshes are not supported)");
      }
      shapes.push_back(shape);
    }
    return shapes;
  }

  geometry::Inertial MovingInertial(const urdf::Link& link) const {
    const std::string where = "moving link '" + link.name + "': ";
    if (!link.inertial) Fail(where + "needs an <inertial> (mass, origin, inertia)");
    const urdf::Inertial& in = *link.inertial;
    if (!std::isfinite(in.mass) || in.mass < 1e-3 || in.mass > 1e3) {
      std::ostringstream what;
      what << where << "mass " << in.mass << " kg is out of range, expected in [0.001, 1000]";
      Fail(what.str());
    }
    Eigen::Matrix3d I_I;  // about the COM, in the <inertial> frame's axes
    I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!I_I.allFinite()) Fail(where + "inertia must be finite");
    const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I_I).eigenvalues();
    if (!(principal.minCoeff() > 1e-12)) {
      std::ostringstream what;
      what << where << "inertia must be positive definite, got principal moments "
           << principal.transpose() << " kg m^2";
      Fail(what.str());
    }
    // A physical body also obeys the triangle inequality I1 + I2 >= I3.
    if (principal[0] + principal[1] < principal[2] * (1 - 1e-9)) {
      std::ostringstream what;
      what << where << "inertia violates the triangle inequality (no rigid body has principal moments "
           << principal.transpose() << " kg m^2)";
      Fail(what.str());
    }
    const Eigen::Isometry3d X_MI = ToIsometry(in.origin);
    geometry::Inertial out;
    out.mass_kg = in.mass;
    out.p_LC = X_MI.translation();
    out.I_C_L = X_MI.linear() * I_I * X_MI.linear().transpose();
    return out;
  }

 private:
  std::string path_;
};

}  // namespace

UrdfMechanism ReadMechanismUrdf(const std::string& path) {
  const Reader reader(path);
  std::ifstream in(path);
  if (!in) reader.Fail("cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  std::string errors;
  const urdf::ModelInterfaceSharedPtr model = Parse(text.str(), &errors);
  if (!model) reader.Fail("not a valid URDF" + (errors.empty() ? std::string() : ": " + errors));

  std::vector<urdf::JointSharedPtr> movable;
  std::string names;
  for (const auto& [name, joint] : model->joints_) {
    switch (joint->type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::PRISMATIC:
      case urdf::Joint::CONTINUOUS:
        movable.push_back(joint);
        names += (names.empty() ? "'" : ", '") + name + "'";
        break;
      case urdf::Joint::FIXED:
        break;
      default:
        reader.Fail("joint '" + name + "': expected a revolute, prismatic, continuous or fixed joint");
    }
  }
  if (movable.empty()) reader.Fail("has no movable joint, expected exactly one (revolute, prismatic or continuous)");
  if (movable.size() > 1)
    reader.Fail("has " + std::to_string(movable.size()) + " movable joints (" + names +
                "), expected exactly one");
  if (model->links_.size() != 2)
    reader.Fail("has " + std::to_string(model->links_.size()) +
                " links, expected two: the fixed base and the moving link");
  const urdf::Joint& joint = *movable.front();
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root || joint.parent_link_name != root->name)
    reader.Fail("joint '" + joint.name + "': its parent must be the root (base) link");
  const urdf::LinkConstSharedPtr moving = model->getLink(joint.child_link_name);
  if (!moving) reader.Fail("joint '" + joint.name + "': no child link");

  UrdfMechanism out;
  out.base_link = root->name;
  out.joint = joint.name;
  out.moving_link = moving->name;
  out.type = joint.type == urdf::Joint::PRISMATIC ? MechanismSpec::Type::kPrismatic
             : joint.type == urdf::Joint::CONTINUOUS ? MechanismSpec::Type::kContinuous
                                                     : MechanismSpec::Type::kRevolute;
  out.X_FM = ToIsometry(joint.parent_to_joint_origin_transform);
  const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (!axis.allFinite() || axis.norm() < 1e-9)
    reader.Fail("joint '" + joint.name + "': axis must be a non-zero vector");
  out.axis_M = axis.normalized();
  if (out.type != MechanismSpec::Type::kContinuous) {
    if (!joint.limits) reader.Fail("joint '" + joint.name + "': needs a <limit lower upper>");
    out.lower = joint.limits->lower;
    out.upper = joint.limits->upper;
    const double bound = out.type == MechanismSpec::Type::kRevolute ? 2 * M_PI : 5.0;
    if (!(out.lower <= 0 && out.lower >= -bound && out.upper > 0 && out.upper <= bound)) {
      std::ostringstream what;
      what << "joint '" << joint.name << "': <limit> lower=" << out.lower << " upper=" << out.upper
           << " must hold the closed position 0: expected " << -bound << " <= lower <= 0 < upper <= "
           << bound;
      reader.Fail(what.str());
    }
  } else {
    out.lower = -std::numeric_limits<double>::infinity();
    out.upper = std::numeric_limits<double>::infinity();
  }
  out.inertial = reader.MovingInertial(*moving);
  out.moving_shapes = reader.Shapes(*moving);
  if (out.moving_shapes.empty())
    reader.Fail("moving link '" + moving->name + "': needs at least one <collision> (the robot must touch it)");
  out.base_shapes = reader.Shapes(*root);
  return out;
}

}  // namespace ajar::sim::internal
