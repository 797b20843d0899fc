#pragma once
// FCL 0.7 shapes (primitives and mesh hulls) built once from CollisionShapes, for the checkers that call its GJK directly
// on them (arm_collision_checker.cpp, platform_clearance.cpp): fcl::distance() on collision
// objects would allocate per query. Internal to the geometry library.
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_indep.h>

#include <Eigen/Geometry>
#include <algorithm>

#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::geometry::internal {

using FclShape = std::variant<fcl::Boxd, fcl::Cylinderd, fcl::Sphered, fcl::Convexd>;

/// FCL's convex polytope of a hull: its vertices and triangles (FCL's face list: 3, i, j, k, ...).
inline fcl::Convexd MakeFclConvex(const ConvexHull& hull) {
  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>(hull.vertices);
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(4 * hull.triangles.size());
  for (const std::array<int, 3>& t : hull.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  return fcl::Convexd(vertices, static_cast<int>(hull.triangles.size()), faces);
}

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
    case CollisionShape::Kind::kConvex:
      if (!shape.hull) throw std::invalid_argument(who + ": a convex shape without its hull");
      return MakeFclConvex(*shape.hull);
  }
  throw std::invalid_argument(who + ": unknown collision shape kind");
}

/// GJK's distance between two shapes; 0 when they touch or overlap (shapeDistance then reports
/// false and no distance).
inline double PairDistance(const fcl::detail::GJKSolver_indep<double>& gjk, const FclShape& a,
                           const Eigen::Isometry3d& X_WA, const FclShape& b,
                           const Eigen::Isometry3d& X_WB) {
  return std::visit(
      [&](const auto& shape_a, const auto& shape_b) {
        double d = 0;
        if (!gjk.shapeDistance(shape_a, X_WA, shape_b, X_WB, &d, nullptr, nullptr)) return 0.0;
        return std::max(d, 0.0);
      },
      a, b);
}

}  // namespace ajar::geometry::internal
