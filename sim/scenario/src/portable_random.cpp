// Compiled without floating-point contraction (sim/scenario/CMakeLists.txt), as random_mechanism.cpp.
#include "ajar/scenario/portable_random.h"

#include <cmath>

namespace ajar::scenario {

double PortableRandom::Gaussian() {
  const double u1 = 1.0 - Uniform01();  // in (0, 1]: log(u1) is finite
  const double u2 = Uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace ajar::scenario
