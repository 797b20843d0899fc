#pragma once
// urdfdom helpers shared by geometry's URDF readers (private to geometry/src). Every check on a
// model happens in the readers, once, and fails as ModelError naming the file ("<source>: ...").
#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::geometry::internal {

/// Parses URDF text. urdfdom says why it rejects a file only through console_bridge's
/// process-global log; the lines are collected into `errors` instead of reaching stderr. Returns a
/// null model on failure.
urdf::ModelInterfaceSharedPtr ParseUrdfCapturingErrors(const std::string& text, std::string* errors);

/// Reads a whole file for ParseUrdfCapturingErrors; throws ModelError("<path>: cannot open file").
std::string ReadUrdfFile(const std::string& path);

/// ParseUrdfCapturingErrors, throwing ModelError("<source>: not a valid URDF: <why>") on failure.
urdf::ModelInterfaceSharedPtr ParseUrdfOrThrow(const std::string& text, const std::string& source);

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose);

/// A <collision> as a shape whose pose is X_LF * origin (F the URDF link's frame, L the frame the
/// shape is expressed in): a primitive, or a <mesh> as its file's convex hull (the file resolved
/// from `source`'s folder, ajar/geometry/mesh.h). Throws ModelError for a non-positive or
/// non-finite size ("<source>: link '<link>': collision ..."), and for a mesh file that is not
/// found or not readable, at the line of its filename ("<source>:<line>: field ...").
CollisionShape ToCollisionShape(const urdf::Collision& collision, const Eigen::Isometry3d& X_LF,
                                const std::string& source, const std::string& link_name);

/// An <inertial> as mass, centre of mass and inertia about it, in frame L (its frame F at X_LF).
/// Unchecked: the readers check what they need.
Inertial ToInertial(const urdf::Inertial& inertial, const Eigen::Isometry3d& X_LF);

/// `inertial_F` (centre of mass and inertia in frame F) re-expressed in frame L, F at X_LF.
Inertial Transformed(const Inertial& inertial_F, const Eigen::Isometry3d& X_LF);

/// Mass properties of two bodies rigidly joined, both in the same frame: the total mass, the common
/// centre of mass, the inertia about it (parallel-axis theorem).
Inertial CombineInertials(const Inertial& a, const Inertial& b);

/// Folds URDF links rigidly joined by fixed joints into one body, the way the chain reader merges
/// fixed links into their moving parent and the platform reader builds the platform. Every
/// message names the source: "<source>: link 'x': ...".
class RigidBodyReader {
 public:
  RigidBodyReader(const urdf::ModelInterface& model, std::string source)
      : model_(model), source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& what) const;
  /// The link called `name`; fails with "<role> link '<name>' is not in the model" without one.
  urdf::LinkConstSharedPtr FindLink(const std::string& name, const char* role) const;

  /// The body being built (mass and shapes in its frame L, a record of every URDF link in it).
  struct Body {
    ChainLink* link = nullptr;
    int link_index = 0;                     ///< MergedLink::link_index of what is added
    std::vector<MergedLink>* merged = nullptr;
  };

  /// Adds the mass and collision shapes of URDF link `link`, whose frame F sits at X_LF in the
  /// body's frame L, and records it with `parent` (an index in body.merged, -1 for none). Returns
  /// its index in body.merged.
  int MergeLink(const urdf::Link& link, const Eigen::Isometry3d& X_LF, int parent,
                const Body& body) const;

  /// Merges the links hanging off `link` (merged at index `link_merged`, frame at X_LF) by fixed
  /// joints, except the child `on_path_child` (the way on to the next movable joint or to another
  /// body): they move with the link, so their mass and shapes belong to it (sensor mounts, covers).
  /// Movable side branches (fingers, say) and what hangs off them are left out.
  void MergeFixedSideBranches(const urdf::Link& link, int link_merged,
                              const Eigen::Isometry3d& X_LF, const std::string& on_path_child,
                              const Body& body) const;

  /// Merges every link below `link` (merged at index `link_merged`, frame at X_LF), each joint
  /// held at its zero: a tool is one rigid body in ajar (its grasp is a constraint, not fingers).
  /// Fails for a floating or planar joint, which has no zero to hold.
  void MergeRigidSubtree(const urdf::Link& link, int link_merged, const Eigen::Isometry3d& X_LF,
                         const Body& body) const;

 private:
  const urdf::ModelInterface& model_;
  std::string source_;
};

}  // namespace ajar::geometry::internal
