#pragma once
// Writing the ConfigProblem a Validate() should return: Problem("band_N", "0", "a finite value > 0").
#include <string>

#include "ajar/controller/config_error.h"

namespace ajar::test_support {

/// A problem of the "expected <expected>, got <value>" kind (no sentence of its own).
inline ConfigCheck Problem(std::string field, std::string value, std::string expected) {
  return ConfigProblem{std::move(field), std::move(value), std::move(expected), ""};
}

/// What Validate() returns for usable parameters.
inline const ConfigCheck kValid = std::nullopt;

}  // namespace ajar::test_support
