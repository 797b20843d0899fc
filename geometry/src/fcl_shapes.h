#pragma once
// FCL 0.7 primitives built once from CollisionShapes, for the checkers that call its GJK directly
// on them (arm_collision_checker.cpp, platform_clearance.cpp): fcl::distance() on collision
// objects would allocate per query. Internal to the geometry library.
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <stdexcept>
#include <string>
#include <variant>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::geometry::internal {

using FclShape = std::variant<fcl::Boxd, fcl::Cylinderd, fcl::Sphered>;

/// The FCL primitive of `shape`'s kind and size (its pose is the caller's); `who` names the caller
/// in the error for an unknown kind.
inline FclShape MakeFclShape(const CollisionShape& shape, const std::string& who) {
  switch (shape.kind) {
    case CollisionShape::Kind::kBox:
      return fcl::Boxd(shape.box_size_m);
    case CollisionShape::Kind::kCylinder:
      return fcl::Cylinderd(shape.radius_m, shape.length_m);
    case CollisionShape::Kind::kSphere:
      return fcl::Sphered(shape.radius_m);
  }
  throw std::invalid_argument(who + ": unknown collision shape kind");
}

}  // namespace ajar::geometry::internal
