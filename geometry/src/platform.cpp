// Reads a PlatformModel from URDF: the fixed path from the platform link down to the arm's base
// link, and the rigid body of everything fixed to the platform that is not the arm.
#include "ajar/geometry/platform.h"

#include <string>
#include <vector>

#include "urdf_common.h"

namespace ajar::geometry {

PlatformModel ReadPlatform(const std::string& urdf_path, const std::string& platform_link,
                           const std::string& arm_base_link) {
  return ReadPlatformFromString(internal::ReadUrdfFile(urdf_path), platform_link, arm_base_link,
                                urdf_path);
}

PlatformModel ReadPlatformFromString(const std::string& urdf, const std::string& platform_link,
                                     const std::string& arm_base_link,
                                     const std::string& source_name) {
  const urdf::ModelInterfaceSharedPtr model = internal::ParseUrdfOrThrow(urdf, source_name);
  const internal::RigidBodyReader reader(*model, source_name);
  const urdf::LinkConstSharedPtr platform = reader.FindLink(platform_link, "platform");
  const urdf::LinkConstSharedPtr arm_base = reader.FindLink(arm_base_link, "arm base");
  if (platform_link == arm_base_link) {
    reader.Fail("platform link and arm base link are both '" + platform_link +
                "'; the arm's base must be a link of its own, fixed to the platform");
  }

  // The links from the arm's base up to the platform, each with the pose of its parent joint.
  std::vector<urdf::LinkConstSharedPtr> up{arm_base};
  std::vector<Eigen::Isometry3d> X_parent_child;
  while (up.back()->name != platform_link) {
    const urdf::JointConstSharedPtr joint = up.back()->parent_joint;
    if (!joint) {
      reader.Fail("arm base link '" + arm_base_link + "' is not below platform link '" +
                  platform_link + "'");
    }
    if (joint->type != urdf::Joint::FIXED) {
      reader.Fail("joint '" + joint->name + "' between platform link '" + platform_link +
                  "' and arm base link '" + arm_base_link +
                  "' is movable; the arm's base must be fixed to the platform");
    }
    X_parent_child.push_back(internal::ToIsometry(joint->parent_to_joint_origin_transform));
    up.push_back(reader.FindLink(joint->parent_link_name, "parent"));
  }

  // Down again from the platform: every link before the arm's base is part of the platform, with
  // what hangs off it by fixed joints except the way on to the arm.
  PlatformModel out;
  out.name = platform_link;
  ChainLink body{platform_link, {}, {}};
  std::vector<MergedLink> merged;
  const internal::RigidBodyReader::Body sink{&body, 0, &merged};
  Eigen::Isometry3d X_PF = Eigen::Isometry3d::Identity();
  int parent = -1;
  for (std::size_t k = up.size() - 1; k > 0; --k) {
    parent = reader.MergeLink(*up[k], X_PF, parent, sink);
    reader.MergeFixedSideBranches(*up[k], parent, X_PF, up[k - 1]->name, sink);
    X_PF = X_PF * X_parent_child[k - 1];
  }
  if (!(body.inertial.mass_kg > 0)) {
    reader.Fail("platform link '" + platform_link +
                "' and the links fixed to it have no mass; an <inertial> with mass > 0 is needed");
  }
  out.inertial = body.inertial;
  out.shapes = std::move(body.collisions);
  out.X_PA = X_PF;
  return out;
}

Eigen::Isometry3d PlatformPoseFromPlanar(const Eigen::Vector3d& pose_W) {
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  X_WP.linear() = Eigen::AngleAxisd(pose_W.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WP.translation() = Eigen::Vector3d(pose_W.x(), pose_W.y(), 0);
  return X_WP;
}

}  // namespace ajar::geometry
