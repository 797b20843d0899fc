#pragma once
// urdfdom helpers shared by geometry's URDF readers (private to geometry/src). Every check on a
// model happens in the readers, once, and fails as ModelError naming the file ("<source>: ...").
#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <Eigen/Geometry>
#include <string>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::geometry::internal {

/// Parses URDF text. urdfdom says why it rejects a file only through console_bridge's
/// process-global log; the lines are collected into `errors` instead of reaching stderr. Returns a
/// null model on failure.
urdf::ModelInterfaceSharedPtr ParseUrdfCapturingErrors(const std::string& text, std::string* errors);

/// Reads a whole file for ParseUrdfCapturingErrors; throws ModelError("<path>: cannot open file").
std::string ReadUrdfFile(const std::string& path);

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose);

/// A <collision> as a primitive shape whose pose is X_LF * origin (F the URDF link's frame, L the
/// frame the shape is expressed in). Throws ModelError for a mesh or a non-positive or non-finite
/// size: "<source>: link '<link>': collision ...".
CollisionShape ToCollisionShape(const urdf::Collision& collision, const Eigen::Isometry3d& X_LF,
                                const std::string& source, const std::string& link_name);

/// An <inertial> as mass, centre of mass and inertia about it, in frame L (its frame F at X_LF).
/// Unchecked: the readers check what they need.
Inertial ToInertial(const urdf::Inertial& inertial, const Eigen::Isometry3d& X_LF);

}  // namespace ajar::geometry::internal
