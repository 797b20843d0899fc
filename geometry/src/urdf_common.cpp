#include "urdf_common.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>

namespace ajar::geometry::internal {
namespace {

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

urdf::ModelInterfaceSharedPtr ParseUrdfCapturingErrors(const std::string& text, std::string* errors) {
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
  if (!in) throw ModelError(path + ": cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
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
    throw ModelError(source + ": link '" + link_name + "': collision " + what);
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
    default:
      fail("must be a box, cylinder or sphere (meshes are not supported)");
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

}  // namespace ajar::geometry::internal
