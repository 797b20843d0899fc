#include "text.h"

#include <cstdio>

namespace ajar::scenario::internal {

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}
std::string Num(double value) { return Format("%.9g", value + 0.0); }  // + 0.0: no "-0"
std::string Vec(const Eigen::Vector3d& v) {
  return "[" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + "]";
}
std::string RangeText(const Range& r) { return "[" + Num(r.min) + ", " + Num(r.max) + "]"; }

}  // namespace ajar::scenario::internal
