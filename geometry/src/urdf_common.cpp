#include "urdf_common.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>

#include "ajar/geometry/mesh.h"

namespace ajar::geometry::internal {
namespace {

// The 1-based line of the URDF file `source` on which `text` first appears; 0 when `source` is no
// readable file (a URDF given as text) or holds no such line. urdfdom keeps no line numbers.
int LineOf(const std::string& source, const std::string& text) {
  std::ifstream in(source);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.find(text) != std::string::npos) return number;
  }
  return 0;
}

// A <mesh> as the convex hull of its file (see ajar/geometry/mesh.h); every problem with the file
// fails before any episode, naming the URDF, the line of its filename and what was expected.
void ReadMesh(const urdf::Mesh& mesh, const std::string& source, const std::string& link_name,
              CollisionShape* shape) {
  const auto fail = [&](const std::string& expected, const std::string& what) {
    throw ModelError(source, LineOf(source, mesh.filename),
                     ConfigProblem{"link '" + link_name + "' collision mesh filename",
                                   mesh.filename, expected, what});
  };
  const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
  if (!scale.allFinite() || !(scale.minCoeff() > 0))
    fail("a finite scale > 0 on every axis",
         "collision mesh '" + mesh.filename + "' needs a finite positive scale");
  std::string why;
  const std::optional<std::string> path = ResolveResourceUri(mesh.filename, source, &why);
  if (!path)
    fail("an existing mesh file (package://, file:// or a path relative to the URDF)",
         "collision mesh '" + mesh.filename + "' not found: " + why);
  try {
    shape->hull = LoadMeshHull(*path, scale);
  } catch (const std::runtime_error& e) {
    fail("a mesh file assimp reads (STL, OBJ, DAE...) that spans a volume",
         "collision mesh " + *path + ": " + e.what());
  }
  shape->kind = CollisionShape::Kind::kConvex;
  shape->mesh_file = *path;
}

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

}  // namespace

urdf::ModelInterfaceSharedPtr ParseUrdfCapturingErrors(const std::string& text,
                                                       std::string* errors) {
  // console_bridge's handler is process-global: serialise the readers that swap it.
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  CapturingLogHandler handler;
  console_bridge::OutputHandler* const previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    // urdfdom throws urdf::ParseError for some malformed attribute values.
    model.reset();
    handler.log(e.what(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR, nullptr, 0);
  }
  console_bridge::useOutputHandler(previous);
  *errors = handler.text();
  return model;
}

std::string ReadUrdfFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(path, "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

urdf::ModelInterfaceSharedPtr ParseUrdfOrThrow(const std::string& text, const std::string& source) {
  std::string errors;
  urdf::ModelInterfaceSharedPtr model = ParseUrdfCapturingErrors(text, &errors);
  if (!model) {
    throw ModelError(source, "not a valid URDF" + (errors.empty() ? std::string() : ": " + errors));
  }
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

CollisionShape ToCollisionShape(const urdf::Collision& collision, const Eigen::Isometry3d& X_LF,
                                const std::string& source, const std::string& link_name) {
  const auto fail = [&](const std::string& what) {
    throw ModelError(source, "link '" + link_name + "': collision " + what);
  };
  CollisionShape shape;
  shape.X_LS = X_LF * ToIsometry(collision.origin);
  const urdf::Geometry& geometry = *collision.geometry;
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      shape.kind = CollisionShape::Kind::kBox;
      shape.box_size_m = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      if (!(shape.box_size_m.minCoeff() > 0) || !shape.box_size_m.allFinite())
        fail("box needs finite positive sizes");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      shape.kind = CollisionShape::Kind::kCylinder;
      shape.radius_m = cylinder.radius;
      shape.length_m = cylinder.length;
      if (!(shape.radius_m > 0) || !(shape.length_m > 0) || !std::isfinite(shape.radius_m) ||
          !std::isfinite(shape.length_m))
        fail("cylinder needs a finite positive radius and length");
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
      shape.kind = CollisionShape::Kind::kSphere;
      shape.radius_m = sphere.radius;
      if (!(shape.radius_m > 0) || !std::isfinite(shape.radius_m))
        fail("sphere needs a finite positive radius");
      break;
    }
    case urdf::Geometry::MESH:
      ReadMesh(static_cast<const urdf::Mesh&>(geometry), source, link_name, &shape);
      break;
    default:
      fail("must be a box, cylinder, sphere or mesh");
  }
  return shape;
}

Inertial ToInertial(const urdf::Inertial& in, const Eigen::Isometry3d& X_LF) {
  const Eigen::Isometry3d X_LI = X_LF * ToIsometry(in.origin);
  Eigen::Matrix3d I_I;  // about the COM, in the <inertial> frame's axes
  I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  Inertial out;
  out.mass_kg = in.mass;
  out.p_LC = X_LI.translation();
  out.I_C_L = X_LI.linear() * I_I * X_LI.linear().transpose();
  return out;
}

Inertial Transformed(const Inertial& inertial_F, const Eigen::Isometry3d& X_LF) {
  Inertial out;
  out.mass_kg = inertial_F.mass_kg;
  out.p_LC = X_LF * inertial_F.p_LC;
  out.I_C_L = X_LF.linear() * inertial_F.I_C_L * X_LF.linear().transpose();
  return out;
}

Inertial CombineInertials(const Inertial& a, const Inertial& b) {
  Inertial out;
  out.mass_kg = a.mass_kg + b.mass_kg;
  if (out.mass_kg <= 0) {
    out.p_LC = a.mass_kg == 0 && b.mass_kg == 0 ? b.p_LC : a.p_LC;
    out.I_C_L = a.I_C_L + b.I_C_L;
    return out;
  }
  out.p_LC = (a.mass_kg * a.p_LC + b.mass_kg * b.p_LC) / out.mass_kg;
  const auto shifted = [&out](const Inertial& part) -> Eigen::Matrix3d {
    const Eigen::Vector3d d = part.p_LC - out.p_LC;
    return part.I_C_L +
           part.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  };
  out.I_C_L = shifted(a) + shifted(b);
  return out;
}

void RigidBodyReader::Fail(const std::string& what) const { throw ModelError(source_, what); }

urdf::LinkConstSharedPtr RigidBodyReader::FindLink(const std::string& name,
                                                   const char* role) const {
  urdf::LinkConstSharedPtr link = model_.getLink(name);
  if (!link) Fail(std::string(role) + " link '" + name + "' is not in the model");
  return link;
}

int RigidBodyReader::MergeLink(const urdf::Link& link, const Eigen::Isometry3d& X_LF, int parent,
                               const Body& body) const {
  MergedLink record;
  record.name = link.name;
  record.link_index = body.link_index;
  record.parent = parent;
  record.X_LF = X_LF;
  if (link.inertial) {
    const urdf::Inertial& in = *link.inertial;
    const std::string where = "link '" + link.name + "': ";
    if (!std::isfinite(in.mass) || in.mass < 0) {
      Fail(where + "mass must be finite and >= 0, got " + std::to_string(in.mass));
    }
    record.inertial_F = ToInertial(in, Eigen::Isometry3d::Identity());
    const Inertial added = Transformed(record.inertial_F, X_LF);
    if (!added.I_C_L.allFinite() || !added.p_LC.allFinite()) Fail(where + "inertia must be finite");
    body.link->inertial = CombineInertials(body.link->inertial, added);
  }
  for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    body.link->collisions.push_back(ToCollisionShape(*collision, X_LF, source_, link.name));
  }
  body.merged->push_back(std::move(record));
  return static_cast<int>(body.merged->size()) - 1;
}

void RigidBodyReader::MergeFixedSideBranches(const urdf::Link& link, int link_merged,
                                             const Eigen::Isometry3d& X_LF,
                                             const std::string& on_path_child,
                                             const Body& body) const {
  for (const urdf::JointSharedPtr& joint : link.child_joints) {
    if (!joint || joint->type != urdf::Joint::FIXED) continue;
    if (joint->child_link_name == on_path_child) continue;
    urdf::LinkConstSharedPtr child = model_.getLink(joint->child_link_name);
    if (!child) continue;
    const Eigen::Isometry3d X_LC = X_LF * ToIsometry(joint->parent_to_joint_origin_transform);
    const int child_merged = MergeLink(*child, X_LC, link_merged, body);
    MergeFixedSideBranches(*child, child_merged, X_LC, /*on_path_child=*/"", body);
  }
}

void RigidBodyReader::MergeRigidSubtree(const urdf::Link& link, int link_merged,
                                        const Eigen::Isometry3d& X_LF, const Body& body) const {
  for (const urdf::JointSharedPtr& joint : link.child_joints) {
    if (!joint) continue;
    if (joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::PLANAR)
      Fail("joint '" + joint->name + "': a tool's joints are held at zero, which a floating or "
           "planar joint has not; expected fixed, revolute, continuous or prismatic");
    const urdf::LinkConstSharedPtr child = FindLink(joint->child_link_name, "child");
    const Eigen::Isometry3d X_LC = X_LF * ToIsometry(joint->parent_to_joint_origin_transform);
    const int child_merged = MergeLink(*child, X_LC, link_merged, body);
    MergeRigidSubtree(*child, child_merged, X_LC, body);
  }
}

}  // namespace ajar::geometry::internal
