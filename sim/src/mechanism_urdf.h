#pragma once
// Reads an articulated piece of furniture from URDF in the PartNet-Mobility style: a fixed base
// link, exactly one movable joint (revolute, prismatic or continuous) and the moving link it
// carries, primitive collision shapes, an <inertial> on the moving link. URDF has no springs and
// Bullet ignores URDF damping and friction, so those come from the world file (world_file.cpp).
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "ajar/geometry/kinematic_chain.h"
#include "ajar/sim/config.h"

namespace ajar::sim::internal {

struct UrdfMechanism {
  MechanismSpec::Type type = MechanismSpec::Type::kRevolute;
  std::string base_link, joint, moving_link;
  /// Frames: F the base link's frame, M the moving link's frame at joint position 0.
  Eigen::Isometry3d X_FM = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis_M = Eigen::Vector3d::UnitZ();  ///< unit joint axis (URDF: in the child frame)
  double lower = 0, upper = 0;  ///< <limit> (revolute, prismatic), rad or m
  geometry::Inertial inertial;  ///< the moving link's, in M
  std::vector<geometry::CollisionShape> moving_shapes;  ///< poses in M
  std::vector<geometry::CollisionShape> base_shapes;    ///< poses in F (static furniture)
};

/// Throws geometry::ModelError naming the file and what is wrong: not parsable, no movable joint
/// or more than one, a link that is neither the base nor the moving link, a missing or invalid
/// <inertial>, a mesh, a limit that does not hold the closed position 0.
UrdfMechanism ReadMechanismUrdf(const std::string& path);

}  // namespace ajar::sim::internal
