#pragma once
// Collision meshes: where a URDF's mesh file is (package://, file:// and relative names) and the
// convex hull ajar makes of it. One resolver for every reader of file names (the URDF readers and
// the suite's input hashing), so a name means the same file everywhere.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "ajar/geometry/convex_hull.h"

namespace ajar::geometry {

/// Folders searched first for `package://NAME/...`, ':'-separated; ROS_PACKAGE_PATH after it.
inline constexpr const char* kPackagePathEnvVar = "AJAR_PACKAGE_PATH";

/// Where the file named `uri` in `referencing_file` (a URDF path) is:
/// - `package://NAME/REST`: for each folder D of AJAR_PACKAGE_PATH, then of ROS_PACKAGE_PATH,
///   D/NAME/REST if the folder D/NAME exists, or D/REST if D itself is called NAME; the first
///   folder holding package NAME decides. Without one, A/NAME/REST for the referencing file's
///   folder A and each folder above it (a package's folder lies above the URDF that names it).
/// - `file://PATH`: PATH (absolute, or relative to the referencing file's folder).
/// - anything else: an absolute path, or one relative to the referencing file's folder.
/// Returns the existing file's normalised absolute path, or nullopt with `why` set to what was
/// searched ("package 'x' is on no folder of AJAR_PACKAGE_PATH='...', ROS_PACKAGE_PATH='...' nor
/// above <file>", "no file <path>").
std::optional<std::string> ResolveResourceUri(const std::string& uri,
                                              const std::string& referencing_file,
                                              std::string* why);

/// The convex hull of every triangle of the mesh file `path` (STL, OBJ, DAE and the other formats
/// assimp reads; every sub-mesh and node transform included), each vertex scaled per axis by
/// `scale` first: the hull of the whole mesh, also for a concave one (worlds/README.md). A loaded
/// file is kept for the process (keyed by path, size, modification time and scale), so a sweep
/// reads each mesh once. Throws std::runtime_error with the reason (assimp's, or "no vertices",
/// "spans no volume").
std::shared_ptr<const ConvexHull> LoadMeshHull(const std::string& path,
                                               const Eigen::Vector3d& scale);

}  // namespace ajar::geometry
