// An incremental 3-D convex hull (Clarkson-Shor style, without conflict graphs): a tetrahedron of
// four extreme points, then every remaining point, farthest from the centre first, replaces the
// faces it sees by a fan to their horizon. O(n f) for n points and f hull faces: a collision mesh of
// 10^4 vertices with a hull of a few hundred faces takes a few milliseconds.
#include "ajar/geometry/convex_hull.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace ajar::geometry {
namespace {

struct Face {
  std::array<int, 3> v;
  Eigen::Vector3d normal;  // unit, outward
  double offset = 0;       // normal . x = offset on the face's plane
  bool alive = true;
};

Face MakeFace(const std::vector<Eigen::Vector3d>& p, int a, int b, int c) {
  Face f;
  f.v = {a, b, c};
  const Eigen::Vector3d n = (p[b] - p[a]).cross(p[c] - p[a]);
  f.normal = n.normalized();
  f.offset = f.normal.dot(p[a]);
  return f;
}

}  // namespace

ConvexHull ComputeConvexHull(const std::vector<Eigen::Vector3d>& points) {
  const int n = static_cast<int>(points.size());
  if (n < 4)
    throw std::invalid_argument("a convex hull needs at least 4 points, got " + std::to_string(n));
  for (const Eigen::Vector3d& p : points)
    if (!p.allFinite()) throw std::invalid_argument("a point is not finite");
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).norm();
  if (!(extent > 0)) throw std::invalid_argument("all points coincide");
  const double eps = 1e-9 * extent;

  // The initial tetrahedron: the two points farthest apart along an axis, the point farthest from
  // their line, the point farthest from their plane.
  int i0 = 0, i1 = 0;
  {
    double best = -1;
    for (int axis = 0; axis < 3; ++axis) {
      int lo_i = 0, hi_i = 0;
      for (int i = 0; i < n; ++i) {
        if (points[i][axis] < points[lo_i][axis]) lo_i = i;
        if (points[i][axis] > points[hi_i][axis]) hi_i = i;
      }
      const double d = (points[hi_i] - points[lo_i]).norm();
      if (d > best) best = d, i0 = lo_i, i1 = hi_i;
    }
  }
  const Eigen::Vector3d u = (points[i1] - points[i0]).normalized();
  int i2 = -1;
  double best_line = eps;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d w = points[i] - points[i0];
    const double d = (w - w.dot(u) * u).norm();
    if (d > best_line) best_line = d, i2 = i;
  }
  if (i2 < 0) throw std::invalid_argument("all points lie on one line: the mesh spans no volume");
  const Eigen::Vector3d plane_n = (points[i1] - points[i0]).cross(points[i2] - points[i0]).normalized();
  int i3 = -1;
  double best_plane = eps;
  for (int i = 0; i < n; ++i) {
    const double d = std::abs(plane_n.dot(points[i] - points[i0]));
    if (d > best_plane) best_plane = d, i3 = i;
  }
  if (i3 < 0) throw std::invalid_argument("all points lie on one plane: the mesh spans no volume");

  std::vector<Face> faces;
  std::map<std::pair<int, int>, int> edge_face;  // directed edge (a, b) -> the face that has it
  const auto add_face = [&](int a, int b, int c) {
    faces.push_back(MakeFace(points, a, b, c));
    const int f = static_cast<int>(faces.size()) - 1;
    edge_face[{a, b}] = f;
    edge_face[{b, c}] = f;
    edge_face[{c, a}] = f;
  };
  const Eigen::Vector3d inside = (points[i0] + points[i1] + points[i2] + points[i3]) / 4;
  const auto add_outward = [&](int a, int b, int c) {
    const Eigen::Vector3d nrm = (points[b] - points[a]).cross(points[c] - points[a]);
    if (nrm.dot(points[a] - inside) < 0) std::swap(b, c);
    add_face(a, b, c);
  };
  add_outward(i0, i1, i2);
  add_outward(i0, i1, i3);
  add_outward(i0, i2, i3);
  add_outward(i1, i2, i3);

  // Farthest from the centre first: the early points make most of the hull, so most later ones
  // fall inside it and cost one pass over the faces.
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> r2(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) r2[i] = (points[i] - inside).squaredNorm();
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return r2[a] > r2[b]; });

  std::vector<int> visible;
  std::vector<std::pair<int, int>> horizon;
  for (const int i : order) {
    if (i == i0 || i == i1 || i == i2 || i == i3) continue;
    const Eigen::Vector3d& p = points[i];
    visible.clear();
    for (int f = 0; f < static_cast<int>(faces.size()); ++f)
      if (faces[f].alive && faces[f].normal.dot(p) - faces[f].offset > eps) visible.push_back(f);
    if (visible.empty()) continue;
    for (const int f : visible) faces[f].alive = false;
    // The horizon: edges of seen faces whose other face is not seen, kept in their direction so
    // the new faces (a, b, i) face out.
    horizon.clear();
    for (const int f : visible) {
      const std::array<int, 3>& v = faces[f].v;
      for (int k = 0; k < 3; ++k) {
        const int a = v[k], b = v[(k + 1) % 3];
        const auto twin = edge_face.find({b, a});
        if (twin != edge_face.end() && faces[twin->second].alive) horizon.emplace_back(a, b);
      }
    }
    for (const int f : visible)
      for (int k = 0; k < 3; ++k) {
        const auto it = edge_face.find({faces[f].v[k], faces[f].v[(k + 1) % 3]});
        if (it != edge_face.end() && it->second == f) edge_face.erase(it);
      }
    for (const auto& [a, b] : horizon) add_face(a, b, i);
  }

  ConvexHull hull;
  std::vector<int> index(static_cast<std::size_t>(n), -1);
  for (const Face& f : faces) {
    if (!f.alive) continue;
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      int& j = index[f.v[k]];
      if (j < 0) {
        j = static_cast<int>(hull.vertices.size());
        hull.vertices.push_back(points[f.v[k]]);
      }
      t[k] = j;
    }
    hull.triangles.push_back(t);
  }
  // The volume: the sum of the tetrahedra from the first vertex to every face.
  const Eigen::Vector3d& o = hull.vertices[0];
  for (const std::array<int, 3>& t : hull.triangles)
    hull.volume_m3 += (hull.vertices[t[0]] - o).dot((hull.vertices[t[1]] - o).cross(hull.vertices[t[2]] - o)) / 6;
  return hull;
}

}  // namespace ajar::geometry
