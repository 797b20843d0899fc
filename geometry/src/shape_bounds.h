#pragma once
// Axis-aligned bounding boxes of collision shapes (primitives and mesh hulls), shared by the FCL users of geometry/
// (base_zone.cpp, approach_planner.cpp). Internal to the geometry library.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::geometry::internal {

/// The tightest axis-aligned box, in the frame F that X_FS is given in, of `shape` (kind and size)
/// with its frame S at X_FS. Exact for boxes, cylinders (their end discs' extent plus half the
/// axis), spheres and hulls (their vertices' extent).
inline Eigen::AlignedBox3d BoundingBox(const CollisionShape& shape, const Eigen::Isometry3d& X_FS) {
  const Eigen::Matrix3d& R = X_FS.linear();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (shape.kind) {
    case CollisionShape::Kind::kBox:
      half = R.cwiseAbs() * (shape.box_size_m / 2);
      break;
    case CollisionShape::Kind::kCylinder:
      for (int i = 0; i < 3; ++i) {
        const double a = R(i, 2);
        half[i] = shape.radius_m * std::sqrt(std::max(0.0, 1 - a * a)) +
                  shape.length_m / 2 * std::abs(a);
      }
      break;
    case CollisionShape::Kind::kSphere:
      half.setConstant(shape.radius_m);
      break;
    case CollisionShape::Kind::kConvex: {
      Eigen::AlignedBox3d box;
      if (shape.hull)
        for (const Eigen::Vector3d& v : shape.hull->vertices) box.extend(X_FS * v);
      return box;
    }
  }
  const Eigen::Vector3d& centre = X_FS.translation();
  return Eigen::AlignedBox3d(centre - half, centre + half);
}

/// The Euclidean distance between two axis-aligned boxes (0 when they touch or overlap): a lower
/// bound on the distance between any two shapes they hold.
inline double BoxDistance(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  const Eigen::Vector3d gap =
      (b.min() - a.max()).cwiseMax(a.min() - b.max()).cwiseMax(Eigen::Vector3d::Zero());
  return gap.norm();
}

}  // namespace ajar::geometry::internal
