#pragma once
// Primitive shapes and poses for tests that build collision worlds by hand.
#include <Eigen/Geometry>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::test_support {

inline geometry::CollisionShape Box(double x, double y, double z) {
  geometry::CollisionShape s;
  s.kind = geometry::CollisionShape::Kind::kBox;
  s.box_size_m = Eigen::Vector3d(x, y, z);
  return s;
}

inline geometry::CollisionShape Cylinder(double radius, double length) {
  geometry::CollisionShape s;
  s.kind = geometry::CollisionShape::Kind::kCylinder;
  s.radius_m = radius;
  s.length_m = length;
  return s;
}

inline geometry::CollisionShape Sphere(double radius) {
  geometry::CollisionShape s;
  s.kind = geometry::CollisionShape::Kind::kSphere;
  s.radius_m = radius;
  return s;
}

/// A pure translation to (x, y, z).
inline Eigen::Isometry3d At(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

}  // namespace ajar::test_support
