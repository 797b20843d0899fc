// Reads a KinematicChain from URDF with urdfdom. Every check on the model happens here, once, so
// that the kinematics functions can trust the chain and never throw inside a control cycle.
#include <cmath>
#include <string>
#include <vector>

#include "ajar/geometry/kinematic_chain.h"
#include "urdf_common.h"

namespace ajar::geometry {
namespace {

using internal::RigidBodyReader;
using internal::ToIsometry;

ChainJoint ToJoint(const RigidBodyReader& reader, const urdf::Joint& joint,
                   const Eigen::Isometry3d& X_PJ) {
  const std::string where = "joint '" + joint.name + "': ";
  ChainJoint out;
  out.name = joint.name;
  out.type = joint.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
  out.X_PJ = X_PJ;
  const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (!axis.allFinite() || axis.norm() < 1e-9) reader.Fail(where + "axis must be a non-zero vector");
  out.axis_J = axis.normalized();
  const char* kind = out.type == JointType::kPrismatic ? "prismatic" : "revolute";
  if (!joint.limits) reader.Fail(where + kind + " joint needs a <limit> element");
  const urdf::JointLimits& limit = *joint.limits;
  if (!(limit.lower < limit.upper)) {
    reader.Fail(where + "<limit> needs lower < upper, got lower=" + std::to_string(limit.lower) +
                " upper=" + std::to_string(limit.upper));
  }
  if (!(limit.velocity > 0) || !(limit.effort > 0)) {
    reader.Fail(where + "<limit> needs velocity > 0 and effort > 0, got velocity=" +
                std::to_string(limit.velocity) + " effort=" + std::to_string(limit.effort));
  }
  out.lower = limit.lower;
  out.upper = limit.upper;
  out.velocity_limit = limit.velocity;
  out.effort_limit = limit.effort;
  return out;
}

}  // namespace

KinematicChain KinematicChain::FromUrdfFile(const std::string& path, const std::string& base_link,
                                            const std::string& tip_link) {
  return FromUrdfString(internal::ReadUrdfFile(path), base_link, tip_link, path);
}

KinematicChain KinematicChain::FromUrdfString(const std::string& urdf_text,
                                              const std::string& base_link,
                                              const std::string& tip_link,
                                              const std::string& source_name) {
  return Read(urdf_text, base_link, tip_link, source_name, /*merge_below_tip=*/true);
}

KinematicChain KinematicChain::FromUrdfFileWithTool(const std::string& path,
                                                    const std::string& base_link,
                                                    const std::string& mount_link,
                                                    const ToolMount& tool) {
  KinematicChain chain =
      Read(internal::ReadUrdfFile(path), base_link, mount_link, path, /*merge_below_tip=*/false);
  chain.AttachTool(tool);
  return chain;
}

KinematicChain KinematicChain::Read(const std::string& urdf_text, const std::string& base_link,
                                    const std::string& tip_link, const std::string& source_name,
                                    bool merge_below_tip) {
  const urdf::ModelInterfaceSharedPtr model = internal::ParseUrdfOrThrow(urdf_text, source_name);
  const RigidBodyReader reader(*model, source_name);
  const urdf::LinkConstSharedPtr base = reader.FindLink(base_link, "base");
  const urdf::LinkConstSharedPtr tip = reader.FindLink(tip_link, "tip");

  // The URDF joints from base to tip: walk up from the tip, then reverse.
  std::vector<urdf::JointConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr link = tip; link->name != base_link;) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) {
      reader.Fail("tip link '" + tip_link + "' is not below base link '" + base_link + "'");
    }
    path.push_back(joint);
    link = reader.FindLink(joint->parent_link_name, "parent");
  }
  std::vector<urdf::JointConstSharedPtr> forward(path.rbegin(), path.rend());

  KinematicChain chain;
  chain.links_.push_back(ChainLink{base_link, {}, {}});
  const auto body = [&chain]() {
    return RigidBodyReader::Body{&chain.links_.back(), static_cast<int>(chain.links_.size()) - 1,
                                 &chain.merged_};
  };
  // X_LF: pose of the current URDF link's frame F in the current chain link's frame L; it moves
  // away from identity only across fixed joints. `merged`: the current URDF link's index in
  // chain.merged_.
  Eigen::Isometry3d X_LF = Eigen::Isometry3d::Identity();
  const auto next_on_path = [&forward](std::size_t i) {
    return i < forward.size() ? forward[i]->child_link_name : std::string();
  };
  int merged = reader.MergeLink(*base, X_LF, /*parent=*/-1, body());
  reader.MergeFixedSideBranches(*base, merged, X_LF, next_on_path(0), body());

  for (std::size_t i = 0; i < forward.size(); ++i) {
    const urdf::Joint& joint = *forward[i];
    const urdf::LinkConstSharedPtr child = reader.FindLink(joint.child_link_name, "child");
    const Eigen::Isometry3d X_LJ = X_LF * ToIsometry(joint.parent_to_joint_origin_transform);
    int parent = merged;
    switch (joint.type) {
      case urdf::Joint::FIXED:
        X_LF = X_LJ;
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::PRISMATIC:
        if (chain.num_joints() == controller::kMaxJoints) {
          reader.Fail("joint '" + joint.name + "': the chain from '" + base_link + "' to '" +
                      tip_link + "' has more than " + std::to_string(controller::kMaxJoints) +
                      " movable joints");
        }
        chain.joints_.push_back(ToJoint(reader, joint, X_LJ));
        chain.joint_parent_.push_back(merged);
        chain.links_.push_back(ChainLink{child->name, {}, {}});
        X_LF = Eigen::Isometry3d::Identity();
        parent = -1;
        break;
      case urdf::Joint::CONTINUOUS:
        reader.Fail("joint '" + joint.name +
                    "': continuous joints are not supported; expected revolute (with limits), "
                    "prismatic or fixed");
      default:
        reader.Fail("joint '" + joint.name +
                    "': expected a revolute, prismatic or fixed joint (planar and floating "
                    "joints are not supported)");
    }
    merged = reader.MergeLink(*child, X_LF, parent, body());
    if (merge_below_tip || i + 1 < forward.size())
      reader.MergeFixedSideBranches(*child, merged, X_LF, next_on_path(i + 1), body());
  }
  if (chain.joints_.empty()) {
    reader.Fail("no movable joint between base link '" + base_link + "' and tip link '" +
                tip_link + "'");
  }
  chain.X_LE_ = X_LF;
  return chain;
}

void KinematicChain::AttachTool(const ToolMount& tool) {
  const urdf::ModelInterfaceSharedPtr model =
      internal::ParseUrdfOrThrow(internal::ReadUrdfFile(tool.urdf_path), tool.urdf_path);
  const RigidBodyReader reader(*model, tool.urdf_path);
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) reader.Fail("a tool needs a root link");
  for (const auto& [name, link] : model->links_) {
    if (FindFrame(name))
      reader.Fail("link '" + name + "' has the name of a link of the robot it is mounted on");
  }
  // The tip's URDF link is the last one on the way from the base, and the last merged so far
  // (the links fixed below it were left out for the tool).
  const int mount = static_cast<int>(merged_.size()) - 1;
  const RigidBodyReader::Body body{&links_.back(), static_cast<int>(links_.size()) - 1, &merged_};
  const Eigen::Isometry3d X_LT = X_LE_ * tool.X_MT;
  const int root_merged = reader.MergeLink(*root, X_LT, mount, body);
  reader.MergeRigidSubtree(*root, root_merged, X_LT, body);
  for (std::size_t i = static_cast<std::size_t>(root_merged); i < merged_.size(); ++i) {
    if (merged_[i].name != tool.grasp_link) continue;
    X_LE_ = merged_[i].X_LF;
    return;
  }
  reader.Fail("grasp link '" + tool.grasp_link + "' is not a link of the tool");
}

std::optional<std::pair<int, Eigen::Isometry3d>> KinematicChain::FindFrame(
    const std::string& urdf_link) const {
  for (const MergedLink& link : merged_) {
    if (link.name == urdf_link) return std::make_pair(link.link_index, link.X_LF);
  }
  return std::nullopt;
}

std::optional<Payload> KinematicChain::PayloadBeyond(const std::string& urdf_link) const {
  std::size_t s = 0;
  while (s < merged_.size() && merged_[s].name != urdf_link) ++s;
  if (s == merged_.size()) return std::nullopt;
  // below[i]: merged link i is S or hangs below it by fixed joints. Parents come before their
  // children in merged_, so one pass from S finds them all.
  std::vector<bool> below(merged_.size(), false);
  below[s] = true;
  for (std::size_t i = s + 1; i < merged_.size(); ++i) {
    const int parent = merged_[i].parent;
    below[i] = parent >= 0 && below[static_cast<std::size_t>(parent)];
  }
  for (const int parent : joint_parent_) {
    if (below[static_cast<std::size_t>(parent)]) return std::nullopt;
  }
  Payload payload;
  payload.link_index = merged_[s].link_index;
  payload.X_LS = merged_[s].X_LF;
  const Eigen::Isometry3d X_SL = payload.X_LS.inverse();
  for (std::size_t i = s; i < merged_.size(); ++i) {
    if (!below[i]) continue;
    payload.inertial_S = internal::CombineInertials(
        payload.inertial_S, internal::Transformed(merged_[i].inertial_F, X_SL * merged_[i].X_LF));
  }
  return payload;
}

}  // namespace ajar::geometry
