#pragma once
// Numbers as ajar::scenario writes them: in --describe, in the reasons a draw was redrawn, and in
// the errors of a ranges file.
#include <Eigen/Core>
#include <string>

#include "ajar/scenario/random_mechanism_ranges.h"

namespace ajar::scenario::internal {

std::string Format(const char* format, double value);  ///< snprintf of one number
std::string Num(double value);                         ///< %.9g, never "-0"
std::string Vec(const Eigen::Vector3d& v);             ///< [x, y, z]
std::string RangeText(const Range& r);                 ///< [min, max]

}  // namespace ajar::scenario::internal
