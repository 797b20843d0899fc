#pragma once
// The readers of the files' parts (private to sim/config/src), one file each: world_file.cpp (a
// world file and its scene), robot_reader.cpp (`robot:`), mechanism_reader.cpp (a mechanism, its
// shapes, handle and task) and params_file.cpp (parameter and faults files). Each reads its
// section through YamlMap, checks the structs it fills where it reads them, and fails at the
// file's line and field.
#include <optional>
#include <string>
#include <vector>

#include "ajar/config/world_spec.h"
#include "ajar/config/yaml_reader.h"

namespace ajar::config::internal {

/// The shape fields of a mapping: `size_m` (a box, full edges) or `radius_m` and `length_m` (a
/// cylinder along the pose's z axis), and `pose` when `with_pose`; sizes in [0.001, max_size_m].
geometry::CollisionShape ReadShapeFields(YamlMap& s, double max_size_m, bool with_pose);

/// One entry of `mechanisms:`; the shapes of a URDF mechanism's base link become `furniture`.
MechanismSpec ReadMechanism(YamlMap m, std::vector<FurnitureSpec>* furniture);

/// `robot:` of the world file at `world_path`, checked against its URDF.
robot::RobotSpec ReadRobot(YamlMap r, const std::string& world_path);

/// A platform frame stands on the floor and turns about z only.
bool OnTheFloor(const Eigen::Isometry3d& X_WP);
/// What a platform pose must be (OnTheFloor), and why one is refused.
extern const char* const kOnTheFloor;
extern const char* const kNotOnTheFloor;

/// A whole parameter file, checked (robot::ValidateControllerParams) at `control_period_s` when
/// given (a world's time step).
ParameterFile ReadParams(YamlMap top, std::optional<double> control_period_s);

}  // namespace ajar::config::internal
