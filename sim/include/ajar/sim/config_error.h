#pragma once
#include <stdexcept>

namespace ajar::sim {

/// Unusable input: a world, parameter or suite file, an option, a data folder. The message names
/// the file (and line and field where there is one), what came and what was expected.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ajar::sim
