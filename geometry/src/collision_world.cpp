// CollisionWorld on FCL 0.7. The broad phase is a loop over the shapes' bounding boxes: the
// distance between the query's and a shape's AABB is a lower bound on their distance, so shapes
// are solved nearest-box first until the next box is farther than the best distance found (or,
// once something penetrates, until no box overlaps the query's). With the kitchen's 25 shapes it
// costs the same as fcl::DynamicAABBTreeCollisionManagerd, whose default distance callback stops
// at the first penetrating pair instead of the deepest.
#include "ajar/geometry/collision_world.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "fcl_shapes.h"

namespace ajar::geometry {
namespace {

void CheckShape(const CollisionShape& shape, const std::string& what) {
  const auto positive = [&](double v, const char* field) {
    if (!(std::isfinite(v) && v > 0))
      throw std::invalid_argument(what + ": " + field + " must be positive and finite, got " +
                                  std::to_string(v));
  };
  switch (shape.kind) {
    case CollisionShape::Kind::kBox:
      for (int i = 0; i < 3; ++i) positive(shape.box_size_m[i], "box_size_m");
      break;
    case CollisionShape::Kind::kCylinder:
      positive(shape.radius_m, "radius_m");
      positive(shape.length_m, "length_m");
      break;
    case CollisionShape::Kind::kSphere:
      positive(shape.radius_m, "radius_m");
      break;
    case CollisionShape::Kind::kConvex:
      if (!shape.hull || shape.hull->triangles.empty())
        throw std::invalid_argument(what + ": a convex shape needs its hull");
      positive(shape.hull->volume_m3, "hull volume_m3");
      break;
  }
}

void CheckPose(const Eigen::Isometry3d& X, const std::string& what) {
  if (!X.matrix().allFinite()) throw std::invalid_argument(what + ": the pose is not finite");
}

std::shared_ptr<fcl::CollisionGeometryd> MakeGeometry(const CollisionShape& shape) {
  switch (shape.kind) {
    case CollisionShape::Kind::kBox:
      return std::make_shared<fcl::Boxd>(shape.box_size_m);
    case CollisionShape::Kind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(shape.radius_m, shape.length_m);
    case CollisionShape::Kind::kSphere:
      return std::make_shared<fcl::Sphered>(shape.radius_m);
    case CollisionShape::Kind::kConvex:
      return std::make_shared<fcl::Convexd>(internal::MakeFclConvex(*shape.hull));
  }
  throw std::invalid_argument("unknown collision shape kind");
}

fcl::Transform3d ToFcl(const Eigen::Isometry3d& X) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = X.linear();
  t.translation() = X.translation();
  return t;
}

// The distance between a query (o1) and one world shape (o2), with witness points in W. FCL's
// plain distance first (closed forms for sphere-box and sphere-cylinder, GJK otherwise); it
// reports -1 for any overlap, so an overlapping pair is solved again with the signed distance.
struct PairDistance {
  double distance_m;
  Eigen::Vector3d p_W_on_query;
  Eigen::Vector3d p_W_on_world;
};

PairDistance Solve(const fcl::CollisionObjectd& query, const fcl::CollisionObjectd& object) {
  fcl::DistanceRequestd request(/*enable_nearest_points=*/true, /*enable_signed_distance=*/false);
  fcl::DistanceResultd result;
  fcl::distance(&query, &object, request, result);
  if (result.min_distance < 0) {
    request.enable_signed_distance = true;
    result.clear();
    fcl::distance(&query, &object, request, result);
  }
  return {result.min_distance, result.nearest_points[0], result.nearest_points[1]};
}

}  // namespace

struct CollisionWorld::Impl {
  std::vector<std::string> object_names;
  std::unordered_map<std::string, int> object_index;
  std::vector<WorldShape> shapes;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> fcl_objects;  // one per shape

  // The shapes by the lower bound on their distance to the query (its AABB's distance to
  // theirs), nearest first; within margin_m only if margin_m is finite.
  std::vector<std::pair<double, int>> Candidates(const fcl::CollisionObjectd& query,
                                                 double margin_m) const {
    std::vector<std::pair<double, int>> candidates;
    candidates.reserve(fcl_objects.size());
    const fcl::AABBd& box_Q = query.getAABB();
    for (int i = 0; i < static_cast<int>(fcl_objects.size()); ++i) {
      const double lower_bound = box_Q.distance(fcl_objects[static_cast<size_t>(i)]->getAABB());
      if (lower_bound <= margin_m) candidates.emplace_back(lower_bound, i);
    }
    std::sort(candidates.begin(), candidates.end());
    return candidates;
  }
};

CollisionWorld::CollisionWorld() : impl_(std::make_unique<Impl>()) {}
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

int CollisionWorld::AddShape(const std::string& object_name, const CollisionShape& shape,
                             const Eigen::Isometry3d& X_WS) {
  if (object_name.empty()) throw std::invalid_argument("CollisionWorld: an object needs a name");
  const std::string what = "CollisionWorld object '" + object_name + "'";
  CheckShape(shape, what);
  CheckPose(X_WS, what);
  auto [it, inserted] =
      impl_->object_index.emplace(object_name, static_cast<int>(impl_->object_names.size()));
  if (inserted) impl_->object_names.push_back(object_name);
  WorldShape placed;
  placed.object_index = it->second;
  placed.shape = shape;
  placed.X_WS = X_WS;
  auto object = std::make_unique<fcl::CollisionObjectd>(MakeGeometry(shape), ToFcl(X_WS));
  impl_->shapes.push_back(placed);
  impl_->fcl_objects.push_back(std::move(object));
  return static_cast<int>(impl_->shapes.size()) - 1;
}

CollisionWorld CollisionWorld::Clone() const {
  // Objects are numbered in the order of their first shape, so adding the shapes in order
  // gives every object its index again.
  CollisionWorld copy;
  for (int i = 0; i < num_shapes(); ++i) {
    const WorldShape& s = shape(i);
    copy.AddShape(object_name(s.object_index), s.shape, s.X_WS);
  }
  return copy;
}

int CollisionWorld::num_objects() const { return static_cast<int>(impl_->object_names.size()); }

const std::string& CollisionWorld::object_name(int object_index) const {
  return impl_->object_names.at(static_cast<size_t>(object_index));
}

std::optional<int> CollisionWorld::FindObject(const std::string& object_name) const {
  const auto it = impl_->object_index.find(object_name);
  if (it == impl_->object_index.end()) return std::nullopt;
  return it->second;
}

int CollisionWorld::num_shapes() const { return static_cast<int>(impl_->shapes.size()); }

const WorldShape& CollisionWorld::shape(int shape_index) const {
  return impl_->shapes.at(static_cast<size_t>(shape_index));
}

std::optional<WorldDistance> CollisionWorld::SignedDistance(const CollisionShape& query,
                                                            const Eigen::Isometry3d& X_WQ) const {
  return SignedDistanceBelow(query, X_WQ, std::numeric_limits<double>::infinity());
}

std::optional<WorldDistance> CollisionWorld::SignedDistanceBelow(const CollisionShape& query,
                                                                 const Eigen::Isometry3d& X_WQ,
                                                                 double below_m) const {
  CheckShape(query, "CollisionWorld::SignedDistance query");
  CheckPose(X_WQ, "CollisionWorld::SignedDistance query");
  if (impl_->shapes.empty()) return std::nullopt;
  fcl::CollisionObjectd query_object(MakeGeometry(query), ToFcl(X_WQ));  // computes its AABB

  // The candidates within below_m are a prefix of all of them (sorted by their boxes' distance),
  // and the loop below reaches past that prefix only once its best is at or above below_m: an
  // answer below below_m is the same either way.
  std::optional<WorldDistance> best;
  int best_shape = std::numeric_limits<int>::max();
  for (const auto& [lower_bound, i] : impl_->Candidates(query_object, below_m)) {
    // Past the best found no shape can be nearer; a penetration may still be deeper in any
    // shape whose box overlaps the query's (lower bound 0).
    if (best && lower_bound > 0 && lower_bound > best->distance_m) break;
    const PairDistance d = Solve(query_object, *impl_->fcl_objects[static_cast<size_t>(i)]);
    if (best && (d.distance_m > best->distance_m ||
                 (d.distance_m == best->distance_m && i > best_shape)))
      continue;
    if (!best) best.emplace();
    best_shape = i;
    best->distance_m = d.distance_m;
    best->p_W_on_world = d.p_W_on_world;
    best->p_W_on_query = d.p_W_on_query;
    best->shape_index = i;
  }
  if (!best) return std::nullopt;  // no box within below_m
  best->object_index = impl_->shapes[static_cast<size_t>(best_shape)].object_index;
  best->object_name = impl_->object_names[static_cast<size_t>(best->object_index)];
  return best;
}

bool CollisionWorld::Collides(const CollisionShape& query, const Eigen::Isometry3d& X_WQ,
                              double margin_m) const {
  if (!(std::isfinite(margin_m) && margin_m >= 0))
    throw std::invalid_argument("CollisionWorld::Collides: margin_m must be >= 0 and finite, got " +
                                std::to_string(margin_m));
  CheckShape(query, "CollisionWorld::Collides query");
  CheckPose(X_WQ, "CollisionWorld::Collides query");
  if (impl_->shapes.empty()) return false;
  fcl::CollisionObjectd query_object(MakeGeometry(query), ToFcl(X_WQ));  // computes its AABB
  const fcl::DistanceRequestd request(/*enable_nearest_points=*/false,
                                      /*enable_signed_distance=*/false);
  for (const auto& candidate : impl_->Candidates(query_object, margin_m)) {
    fcl::DistanceResultd result;
    fcl::distance(&query_object, impl_->fcl_objects[static_cast<size_t>(candidate.second)].get(),
                  request, result);
    if (result.min_distance <= margin_m) return true;  // -1 for any overlap
  }
  return false;
}

std::vector<LinkShape> ArmCollisionShapes(const KinematicChain& chain, const KinematicsData& data) {
  std::vector<LinkShape> shapes;
  ArmCollisionShapes(chain, data, &shapes);
  return shapes;
}

void ArmCollisionShapes(const KinematicChain& chain, const KinematicsData& data,
                        std::vector<LinkShape>* shapes) {
  size_t count = 0;
  for (const auto& link : chain.links()) count += link.collisions.size();
  shapes->resize(count);
  size_t k = 0;
  for (int i = 0; i < static_cast<int>(chain.links().size()); ++i) {
    for (const auto& collision : chain.links()[static_cast<size_t>(i)].collisions) {
      LinkShape& out = (*shapes)[k++];
      out.link_index = i;
      out.shape = collision;
      out.X_WS = data.X_WL[static_cast<size_t>(i)] * collision.X_LS;
    }
  }
}

}  // namespace ajar::geometry
