#pragma once
// Vector arithmetic of the draws and their checks in a fixed order of operations: own dot and cross
// products instead of Eigen's reductions, whose summation order may follow the SIMD width. With
// every file of ajar::scenario compiled without floating-point contraction
// (sim/scenario/CMakeLists.txt), they give the same numbers on every IEEE 754 machine.
#include <Eigen/Core>
#include <cmath>

namespace ajar::scenario::internal {

constexpr double kDeg = M_PI / 180.0;
constexpr double kTwoPi = 2.0 * M_PI;

using Vec3 = Eigen::Vector3d;

inline double Dot(const Vec3& a, const Vec3& b) {
  return a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
}
inline Vec3 Cross(const Vec3& a, const Vec3& b) {
  return Vec3(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
              a.x() * b.y() - a.y() * b.x());
}
inline Vec3 Normalized(const Vec3& v) { return v / std::sqrt(Dot(v, v)); }

}  // namespace ajar::scenario::internal
