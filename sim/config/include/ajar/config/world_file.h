#pragma once
// Reading and validating world and controller-parameter files (YAML; format in worlds/README.md).
// Every rejection is a ConfigError whose message names the file, the line, the field, the value and
// what was expected. Unknown fields are errors, and so is a missing one: there are no silent
// defaults.
#include <stdexcept>
#include <string>

#include "ajar/config/world_spec.h"
#include "ajar/controller/config_error.h"

namespace ajar::config {

/// Reads a world file and the parameter file it names (or `params_override_path` if not empty).
WorldSpec LoadWorldFile(const std::string& path, const std::string& params_override_path = "");

/// Reads a controller parameter file.
ParameterFile LoadParamsFile(const std::string& path);

/// Reads a controller parameter set from YAML text, exactly as LoadParamsFile reads a file (the
/// same checks and messages, naming `source_name` where they would name the file): for a
/// parameter file edited in memory (`ajar bench`'s parameter grids).
ParameterFile LoadParamsFromYaml(const std::string& yaml_text, const std::string& source_name);

/// Throws ConfigError if `world.params` cannot run at the world's time step (the mobile
/// manipulator's admittance, eq. (3), integrated explicitly). LoadWorldFile checks it.
void CheckParamsFitWorld(const WorldSpec& world);

/// Reads a file holding only a `faults:` section (worlds/faults/*.yaml), for `ajar run --faults`.
SensorFaults LoadFaultsFile(const std::string& path);

}  // namespace ajar::config
