#pragma once
// The mobile platform an arm stands on, read from the robot's URDF: the rigid body an
// omnidirectional base moves (paper Sec. 2.3), with its mass, its collision shapes (what the
// critical zone around it is built from, base_zone.h) and the fixed pose of the arm's base link on
// it. The arm itself is a KinematicChain from that base link on; the two models meet at X_PA.
//
// Frames: P the platform link's frame (for ajar's robots: on the floor at the footprint centre,
// x forward, z up), A the arm's base link frame (the chain's base frame B). Units SI, conventions
// in ajar/controller/types.h.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::geometry {

/// The platform as one rigid body: the platform link, every link between it and the arm's base
/// link (mounting plates), and every link fixed to those that is not on the way to the arm
/// (sensors, covers), merged as KinematicChain merges fixed links. Links on movable joints off
/// the platform (wheels, say) are not part of it.
struct PlatformModel {
  std::string name;  ///< the platform's URDF link
  /// Mass, centre of mass (the field p_LC is p_PC) and inertia about it (I_C_L is I_C_P), in P.
  Inertial inertial;
  std::vector<CollisionShape> shapes;  ///< collision shapes, poses in P (the field X_LS is X_PS)
  Eigen::Isometry3d X_PA = Eigen::Isometry3d::Identity();  ///< the arm's base link frame A in P
};

/// The platform frame P in W from its planar pose (x, y in m, yaw in rad, in W): on the floor,
/// turned about W's z axis (the odometry of an omnidirectional base).
Eigen::Isometry3d PlatformPoseFromPlanar(const Eigen::Vector3d& pose_W);

/// Reads the platform link `platform_link` of a URDF file and the arm base link
/// `arm_base_link` below it. Throws ModelError naming the file and what is wrong: unparsable, a
/// link missing, the arm's base not below the platform (or the same link), a movable joint between
/// them, no mass, an invalid mass or collision shape.
PlatformModel ReadPlatform(const std::string& urdf_path, const std::string& platform_link,
                           const std::string& arm_base_link);

/// The same from URDF text; `source_name` stands for the file in messages.
PlatformModel ReadPlatformFromString(const std::string& urdf, const std::string& platform_link,
                                     const std::string& arm_base_link,
                                     const std::string& source_name);

}  // namespace ajar::geometry
