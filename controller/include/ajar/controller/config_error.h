#pragma once
// ajar's one error type for unusable input, thrown by every layer (so it lives here, in the bottom
// one): a world, parameter or suite file, an option, a data folder, a robot description, a
// parameter struct handed to a constructor.
#include <stdexcept>

namespace ajar {

/// Unusable input. The message names the file (and line and field where there is one), what came
/// and what was expected.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ajar
