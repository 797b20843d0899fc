#pragma once
// Convex hulls of point sets: what ajar makes of a collision mesh (a URDF <mesh>). Bullet
// (btConvexHullShape) and FCL (fcl::Convex) both take the same hull, so the robot's belief and
// the simulator's truth agree on a mesh's shape. Units SI.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace ajar::geometry {

/// A closed convex polyhedron: its corner points and its faces as triangles. Every triangle's
/// corners are listed counter-clockwise seen from outside (its normal (v1 - v0) x (v2 - v0) points
/// out); every vertex is a corner of some triangle.
struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;      ///< (n x 3) corner points, m, in the shape frame S
  std::vector<std::array<int, 3>> triangles;  ///< (f x 3) indices into vertices
  double volume_m3 = 0;                       ///< enclosed volume
};

/// The convex hull of `points` (in any frame; the hull's vertices are a subset of them). Points
/// closer than 1e-9 of the point set's extent to a face count as on it. Throws
/// std::invalid_argument with the reason when the points span no volume (fewer than four, or all
/// on one plane) or one is not finite.
ConvexHull ComputeConvexHull(const std::vector<Eigen::Vector3d>& points);

}  // namespace ajar::geometry
