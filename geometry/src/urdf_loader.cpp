// Reads a KinematicChain from URDF with urdfdom. Every check on the model happens here, once, so
// that the kinematics functions can trust the chain and never throw inside a control cycle.
#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "ajar/geometry/kinematic_chain.h"
#include "urdf_common.h"

namespace ajar::geometry {
namespace {

using internal::ToIsometry;

// Builds a chain; `where` prefixes every message with the file, so errors read
// "lwr4.urdf: joint 'j3': ...".
class ChainBuilder {
 public:
  ChainBuilder(const urdf::ModelInterface& model, std::string source)
      : model_(model), source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& what) const { throw ModelError(source_ + ": " + what); }

  urdf::LinkConstSharedPtr FindLink(const std::string& name, const char* role) const {
    urdf::LinkConstSharedPtr link = model_.getLink(name);
    if (!link) Fail(std::string(role) + " link '" + name + "' is not in the model");
    return link;
  }

  // Adds the mass and collision shapes of URDF link `link`, whose frame F sits at X_LF in chain
  // link `target`'s frame L.
  void MergeLinkInto(const urdf::Link& link, const Eigen::Isometry3d& X_LF, ChainLink* target) const {
    if (link.inertial) {
      const urdf::Inertial& in = *link.inertial;
      const std::string where = "link '" + link.name + "': ";
      if (!std::isfinite(in.mass) || in.mass < 0) {
        Fail(where + "mass must be finite and >= 0, got " + std::to_string(in.mass));
      }
      const Inertial added = internal::ToInertial(in, X_LF);
      if (!added.I_C_L.allFinite() || !added.p_LC.allFinite()) Fail(where + "inertia must be finite");
      target->inertial = CombineInertials(target->inertial, added);
    }
    for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      target->collisions.push_back(internal::ToCollisionShape(*collision, X_LF, source_, link.name));
    }
  }

  // Merges the links hanging off `link` by fixed joints that are not on the chain's path (sensor
  // mounts, covers): they move with the link, so their mass and shapes belong to it. Movable
  // side branches (fingers, say) are outside the chain and ignored.
  void MergeFixedSideBranches(const urdf::Link& link, const Eigen::Isometry3d& X_LF,
                              const std::string& on_path_child, ChainLink* target) const {
    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      if (!joint || joint->type != urdf::Joint::FIXED) continue;
      if (joint->child_link_name == on_path_child) continue;
      urdf::LinkConstSharedPtr child = model_.getLink(joint->child_link_name);
      if (!child) continue;
      const Eigen::Isometry3d X_LC = X_LF * ToIsometry(joint->parent_to_joint_origin_transform);
      MergeLinkInto(*child, X_LC, target);
      MergeFixedSideBranches(*child, X_LC, /*on_path_child=*/"", target);
    }
  }

  ChainJoint ToJoint(const urdf::Joint& joint, const Eigen::Isometry3d& X_PJ) const {
    const std::string where = "joint '" + joint.name + "': ";
    ChainJoint out;
    out.name = joint.name;
    out.type = joint.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
    out.X_PJ = X_PJ;
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-9) Fail(where + "axis must be a non-zero vector");
    out.axis_J = axis.normalized();
    const char* kind = out.type == JointType::kPrismatic ? "prismatic" : "revolute";
    if (!joint.limits) Fail(where + kind + " joint needs a <limit> element");
    const urdf::JointLimits& limit = *joint.limits;
    if (!(limit.lower < limit.upper)) {
      Fail(where + "<limit> needs lower < upper, got lower=" + std::to_string(limit.lower) +
           " upper=" + std::to_string(limit.upper));
    }
    if (!(limit.velocity > 0) || !(limit.effort > 0)) {
      Fail(where + "<limit> needs velocity > 0 and effort > 0, got velocity=" +
           std::to_string(limit.velocity) + " effort=" + std::to_string(limit.effort));
    }
    out.lower = limit.lower;
    out.upper = limit.upper;
    out.velocity_limit = limit.velocity;
    out.effort_limit = limit.effort;
    return out;
  }

  // Mass properties of two bodies rigidly joined, about their common COM (parallel-axis theorem).
  static Inertial CombineInertials(const Inertial& a, const Inertial& b) {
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

 private:
  const urdf::ModelInterface& model_;
  std::string source_;
};

}  // namespace

KinematicChain KinematicChain::FromUrdfFile(const std::string& path, const std::string& base_link,
                                            const std::string& tip_link) {
  return FromUrdfString(internal::ReadUrdfFile(path), base_link, tip_link, path);
}

KinematicChain KinematicChain::FromUrdfString(const std::string& urdf_text,
                                              const std::string& base_link,
                                              const std::string& tip_link,
                                              const std::string& source_name) {
  std::string parse_errors;
  const urdf::ModelInterfaceSharedPtr model = internal::ParseUrdfCapturingErrors(urdf_text, &parse_errors);
  if (!model) {
    throw ModelError(source_name + ": not a valid URDF" +
                     (parse_errors.empty() ? std::string() : ": " + parse_errors));
  }
  const ChainBuilder builder(*model, source_name);
  const urdf::LinkConstSharedPtr base = builder.FindLink(base_link, "base");
  const urdf::LinkConstSharedPtr tip = builder.FindLink(tip_link, "tip");

  // The URDF joints from base to tip: walk up from the tip, then reverse.
  std::vector<urdf::JointConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr link = tip; link->name != base_link;) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) {
      builder.Fail("tip link '" + tip_link + "' is not below base link '" + base_link + "'");
    }
    path.push_back(joint);
    link = builder.FindLink(joint->parent_link_name, "parent");
  }
  std::vector<urdf::JointConstSharedPtr> forward(path.rbegin(), path.rend());

  KinematicChain chain;
  chain.links_.push_back(ChainLink{base_link, {}, {}});
  // X_LF: pose of the current URDF link's frame F in the current chain link's frame L; it moves
  // away from identity only across fixed joints.
  Eigen::Isometry3d X_LF = Eigen::Isometry3d::Identity();
  const auto next_on_path = [&forward](std::size_t i) {
    return i < forward.size() ? forward[i]->child_link_name : std::string();
  };
  builder.MergeLinkInto(*base, X_LF, &chain.links_.back());
  builder.MergeFixedSideBranches(*base, X_LF, next_on_path(0), &chain.links_.back());

  for (std::size_t i = 0; i < forward.size(); ++i) {
    const urdf::Joint& joint = *forward[i];
    const urdf::LinkConstSharedPtr child = builder.FindLink(joint.child_link_name, "child");
    const Eigen::Isometry3d X_LJ = X_LF * ToIsometry(joint.parent_to_joint_origin_transform);
    switch (joint.type) {
      case urdf::Joint::FIXED:
        X_LF = X_LJ;
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::PRISMATIC:
        if (chain.num_joints() == controller::kMaxJoints) {
          builder.Fail("joint '" + joint.name + "': the chain from '" + base_link + "' to '" +
                       tip_link + "' has more than " + std::to_string(controller::kMaxJoints) +
                       " movable joints");
        }
        chain.joints_.push_back(builder.ToJoint(joint, X_LJ));
        chain.links_.push_back(ChainLink{child->name, {}, {}});
        X_LF = Eigen::Isometry3d::Identity();
        break;
      case urdf::Joint::CONTINUOUS:
        builder.Fail("joint '" + joint.name +
                     "': continuous joints are not supported; expected revolute (with limits), "
                     "prismatic or fixed");
      default:
        builder.Fail("joint '" + joint.name +
                     "': expected a revolute, prismatic or fixed joint (planar and floating "
                     "joints are not supported)");
    }
    builder.MergeLinkInto(*child, X_LF, &chain.links_.back());
    builder.MergeFixedSideBranches(*child, X_LF, next_on_path(i + 1), &chain.links_.back());
  }
  if (chain.joints_.empty()) {
    builder.Fail("no movable joint between base link '" + base_link + "' and tip link '" +
                 tip_link + "'");
  }
  chain.X_LE_ = X_LF;
  return chain;
}

}  // namespace ajar::geometry
