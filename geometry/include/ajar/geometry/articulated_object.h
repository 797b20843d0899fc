#pragma once
// An articulated piece of furniture read from URDF in the PartNet-Mobility style: a fixed base
// link, exactly one movable joint (revolute, prismatic or continuous) and the moving link it
// carries, primitive collision shapes or meshes (each as its convex hull, ajar/geometry/mesh.h), an
// <inertial> on the moving link. URDF has no springs and
// Bullet ignores URDF damping and friction, so a world file adds those (sim/config/src/world_file.cpp).
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::geometry {

struct ArticulatedObject {
  enum class Joint { kRevolute, kPrismatic, kContinuous };
  Joint joint_type = Joint::kRevolute;
  std::string base_link, joint, moving_link;
  /// Frames: F the base link's frame, M the moving link's frame at joint position 0.
  Eigen::Isometry3d X_FM = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis_M =
      Eigen::Vector3d::UnitZ();  ///< unit joint axis (URDF: in the child frame)
  double lower = 0, upper = 0;  ///< <limit> (revolute, prismatic), rad or m; +-inf for continuous
  Inertial inertial;            ///< the moving link's, in M
  std::vector<CollisionShape> moving_shapes;  ///< poses in M
  std::vector<CollisionShape> base_shapes;    ///< poses in F (static furniture)
};

/// Throws ModelError naming the file and what is wrong: not parsable, no movable joint or more
/// than one, a link that is neither the base nor the moving link, a missing or invalid <inertial>,
/// a mesh file that is missing or unreadable (at its line), a limit that does not hold the closed
/// position 0.
ArticulatedObject ReadArticulatedObjectUrdf(const std::string& path);

}  // namespace ajar::geometry
