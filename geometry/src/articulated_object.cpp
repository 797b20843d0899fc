#include "ajar/geometry/articulated_object.h"

#include <urdf_model/model.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <sstream>

#include "urdf_common.h"

namespace ajar::geometry {
namespace {

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void Fail(const std::string& what) const {
    throw ModelError(path_, what);
  }

  std::vector<CollisionShape> Shapes(const urdf::Link& link) const {
    std::vector<CollisionShape> shapes;
    for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      shapes.push_back(
          internal::ToCollisionShape(*collision, Eigen::Isometry3d::Identity(), path_, link.name));
    }
    return shapes;
  }

  Inertial MovingInertial(const urdf::Link& link) const {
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
    const Eigen::Vector3d principal =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I_I).eigenvalues();
    if (!(principal.minCoeff() > 1e-12)) {
      std::ostringstream what;
      what << where << "inertia must be positive definite, got principal moments "
           << principal.transpose() << " kg m^2";
      Fail(what.str());
    }
    // A physical body also obeys the triangle inequality I1 + I2 >= I3.
    if (principal[0] + principal[1] < principal[2] * (1 - 1e-9)) {
      std::ostringstream what;
      what << where
           << "inertia violates the triangle inequality (no rigid body has principal moments "
           << principal.transpose() << " kg m^2)";
      Fail(what.str());
    }
    return internal::ToInertial(in, Eigen::Isometry3d::Identity());
  }

 private:
  std::string path_;
};

}  // namespace

ArticulatedObject ReadArticulatedObjectUrdf(const std::string& path) {
  const Reader reader(path);
  std::string errors;
  const urdf::ModelInterfaceSharedPtr model =
      internal::ParseUrdfCapturingErrors(internal::ReadUrdfFile(path), &errors);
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
        reader.Fail("joint '" + name +
                    "': expected a revolute, prismatic, continuous or fixed joint");
    }
  }
  if (movable.empty())
    reader.Fail("has no movable joint, expected exactly one (revolute, prismatic or continuous)");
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

  ArticulatedObject out;
  out.base_link = root->name;
  out.joint = joint.name;
  out.moving_link = moving->name;
  using Joint = ArticulatedObject::Joint;
  out.joint_type = joint.type == urdf::Joint::PRISMATIC    ? Joint::kPrismatic
                   : joint.type == urdf::Joint::CONTINUOUS ? Joint::kContinuous
                                                           : Joint::kRevolute;
  out.X_FM = internal::ToIsometry(joint.parent_to_joint_origin_transform);
  const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (!axis.allFinite() || axis.norm() < 1e-9)
    reader.Fail("joint '" + joint.name + "': axis must be a non-zero vector");
  out.axis_M = axis.normalized();
  if (out.joint_type != Joint::kContinuous) {
    if (!joint.limits) reader.Fail("joint '" + joint.name + "': needs a <limit lower upper>");
    out.lower = joint.limits->lower;
    out.upper = joint.limits->upper;
    const double bound = out.joint_type == Joint::kRevolute ? 2 * M_PI : 5.0;
    if (!(out.lower <= 0 && out.lower >= -bound && out.upper > 0 && out.upper <= bound)) {
      std::ostringstream what;
      what << "joint '" << joint.name << "': <limit> lower=" << out.lower << " upper=" << out.upper
           << " must hold the closed position 0: expected " << -bound
           << " <= lower <= 0 < upper <= " << bound;
      reader.Fail(what.str());
    }
  } else {
    out.lower = -std::numeric_limits<double>::infinity();
    out.upper = std::numeric_limits<double>::infinity();
  }
  out.inertial = reader.MovingInertial(*moving);
  out.moving_shapes = reader.Shapes(*moving);
  if (out.moving_shapes.empty())
    reader.Fail("moving link '" + moving->name +
                "': needs at least one <collision> (the robot must touch it)");
  out.base_shapes = reader.Shapes(*root);
  return out;
}

}  // namespace ajar::geometry
