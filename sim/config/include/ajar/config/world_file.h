#pragma once
// Reading and validating world and controller-parameter files (YAML; format in worlds/README.md).
// Every rejection is a ConfigError naming the file, the line, the field, the value and what was
// expected (its message and its accessors alike). Unknown fields are errors, and so is a missing
// one: there are no silent defaults. The readers are in src/ (readers.h), one per part of a file,
// on the one checked reader of yaml_reader.h.
#include <optional>
#include <string>

#include "ajar/config/world_spec.h"
#include "ajar/controller/config_error.h"

namespace ajar::config {

/// Reads a world file and the parameter file it names (or `params_override_path` if not empty).
WorldSpec LoadWorldFile(const std::string& path, const std::string& params_override_path = "");

/// Reads a controller parameter file. Every section is checked as the controllers will check it
/// (robot::ValidateControllerParams, law_params.h), and, given `control_period_s` (the time step
/// of the world it runs in, as LoadWorldFile gives it), at that period too: the mobile
/// manipulator's admittance, eq. (3), is integrated explicitly and is stable only below a step.
ParameterFile LoadParamsFile(const std::string& path,
                             std::optional<double> control_period_s = std::nullopt);

/// Reads a controller parameter set from YAML text, exactly as LoadParamsFile reads a file (the
/// same checks and messages, naming `source_name` where they would name the file): for a
/// parameter file edited in memory (`ajar bench`'s parameter grids).
ParameterFile LoadParamsFromYaml(const std::string& yaml_text, const std::string& source_name,
                                 std::optional<double> control_period_s = std::nullopt);

/// The tool ajar ships as `name` (robot.tool: worlds/robots/tools/, worlds/README.md): its model
/// name, URDF (absolute) and grasp link, its mount left to the caller; nullopt for another name.
std::optional<robot::ToolSpec> ShippedTool(const std::string& name);

/// The names of the shipped tools, "'a', 'b'" (for messages).
std::string ShippedToolNames();

/// Reads a file holding only a `faults:` section (worlds/faults/*.yaml), for `ajar run --faults`.
SensorFaults LoadFaultsFile(const std::string& path);

}  // namespace ajar::config
