// BaseZone on FCL 0.7's narrow-phase solvers, called directly on shapes built once: fcl::distance()
// on collision objects would allocate its request, result and GJK objects on every query.
#include "ajar/geometry/base_zone.h"

#include "ajar/geometry/segment_box.h"
#include "shape_bounds.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_indep.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace ajar::geometry {
namespace {

// Below this segment distance the nearest points give no usable normal: the signed path decides.
constexpr double kSegmentContact_m = 1e-6;

std::string Format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// The zone in P (see the header for the rule), for kBox, kCylinder and kCapsule (for kCapsule the
// enclosed box, EnclosingCapsule makes the capsule).
CollisionShape ZoneShape(const PlatformModel& platform, const BaseZoneParams& params) {
  Eigen::AlignedBox3d box;  // empty
  for (const CollisionShape& shape : platform.shapes)
    box.extend(internal::BoundingBox(shape, shape.X_LS));
  const double top = params.height_m > 0 ? params.height_m : box.max().z() + params.margin_m;
  if (top < box.max().z()) {
    throw std::invalid_argument("BaseZone: height_m " + Format(params.height_m) +
                                " is below the top of platform '" + platform.name + "' (" +
                                Format(box.max().z()) + " m); the zone must cover the platform");
  }
  const double bottom = std::min(0.0, box.min().z());
  CollisionShape zone;
  zone.X_LS = Eigen::Isometry3d::Identity();
  if (params.shape == BaseZoneParams::Shape::kCapsule) {
    // The shapes' own box (the margin goes on the radius), up to height_m if that is higher.
    const double capsule_top = params.height_m > 0 ? params.height_m : box.max().z();
    zone.kind = CollisionShape::Kind::kBox;
    zone.box_size_m = Eigen::Vector3d(box.sizes().x(), box.sizes().y(), capsule_top - box.min().z());
    zone.X_LS.translation() = Eigen::Vector3d(box.center().x(), box.center().y(),
                                              (box.min().z() + capsule_top) / 2);
  } else if (params.shape == BaseZoneParams::Shape::kBox) {
    const Eigen::Vector2d lo = box.min().head<2>().array() - params.margin_m;
    const Eigen::Vector2d hi = box.max().head<2>().array() + params.margin_m;
    zone.kind = CollisionShape::Kind::kBox;
    zone.box_size_m = Eigen::Vector3d(hi.x() - lo.x(), hi.y() - lo.y(), top - bottom);
    zone.X_LS.translation() =
        Eigen::Vector3d((lo.x() + hi.x()) / 2, (lo.y() + hi.y()) / 2, (bottom + top) / 2);
  } else {
    const Eigen::Vector2d far(std::max(std::abs(box.min().x()), std::abs(box.max().x())),
                              std::max(std::abs(box.min().y()), std::abs(box.max().y())));
    zone.kind = CollisionShape::Kind::kCylinder;
    zone.radius_m = far.norm() + params.margin_m;
    zone.length_m = top - bottom;
    zone.X_LS.translation() = Eigen::Vector3d(0, 0, (bottom + top) / 2);
  }
  return zone;
}

}  // namespace

ConfigCheck BaseZoneParams::Validate() const {
  if (shape != Shape::kBox && shape != Shape::kCylinder && shape != Shape::kCapsule &&
      shape != Shape::kPlatform)
    return ConfigProblem{"shape", std::to_string(static_cast<int>(shape)),
                         "kBox, kCylinder, kCapsule or kPlatform", ""};
  if (shape == Shape::kPlatform && height_m != 0)
    return ConfigProblem{"height_m", Format(height_m),
                         "0 with shape platform (that zone follows the platform's shapes)", ""};
  return FirstProblem({
      CheckNonNegative("margin_m", margin_m),
      CheckNonNegative("height_m", height_m),
      CheckAtLeast("first_link", first_link, 0),
  });
}

LinkCapsule EnclosingCapsule(int link_index, const CollisionShape& shape) {
  LinkCapsule capsule;
  capsule.link_index = link_index;
  capsule.X_LC = shape.X_LS;
  switch (shape.kind) {
    case CollisionShape::Kind::kCylinder:
      capsule.radius_m = shape.radius_m;
      capsule.length_m = shape.length_m;
      break;
    case CollisionShape::Kind::kSphere:
      capsule.radius_m = shape.radius_m;
      capsule.length_m = 0;
      break;
    case CollisionShape::Kind::kBox: {
      Eigen::Index axis = 0;
      shape.box_size_m.maxCoeff(&axis);
      // A rotation of the box's frame that takes z onto its longest axis.
      if (axis == 0) capsule.X_LC.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
      if (axis == 1) capsule.X_LC.rotate(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()));
      const Eigen::Index a = (axis + 1) % 3, b = (axis + 2) % 3;
      capsule.radius_m = std::hypot(shape.box_size_m[a], shape.box_size_m[b]) / 2;
      capsule.length_m = shape.box_size_m[axis];
      break;
    }
    case CollisionShape::Kind::kConvex: {
      // The capsule of the hull's bounding box in S: its axis along the box's longest side
      // through the box's centre, its radius the farthest vertex from that axis.
      Eigen::AlignedBox3d box;
      for (const Eigen::Vector3d& v : shape.hull->vertices) box.extend(v);
      Eigen::Index axis = 0;
      box.sizes().maxCoeff(&axis);
      const Eigen::Vector3d centre = box.center();
      double radius = 0;
      for (const Eigen::Vector3d& v : shape.hull->vertices) {
        Eigen::Vector3d off = v - centre;
        off[axis] = 0;
        radius = std::max(radius, off.norm());
      }
      capsule.X_LC = shape.X_LS * Eigen::Translation3d(centre);
      if (axis == 0) capsule.X_LC.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
      if (axis == 1) capsule.X_LC.rotate(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()));
      capsule.radius_m = radius;
      capsule.length_m = box.sizes()[axis];
      break;
    }
  }
  return capsule;
}

// One shape of the zone, in FCL, with its pose in P.
struct ZonePart {
  CollisionShape::Kind kind = CollisionShape::Kind::kBox;
  bool capsule = false;  // a capsule (kind unused)
  fcl::Boxd box{1, 1, 1};
  fcl::Cylinderd cylinder{1, 1};
  fcl::Sphered sphere{1};
  fcl::Capsuled capsule_shape{1, 1};
  Eigen::Isometry3d X_PZ = Eigen::Isometry3d::Identity();
};

struct BaseZone::Impl {
  CollisionShape zone_P;
  std::vector<CollisionShape> zone_shapes_P;
  std::optional<LinkCapsule> capsule_P;
  std::vector<ZonePart> parts;
  double inflation_m = 0;               // kPlatform: margin_m, added to every capsule's radius
  std::vector<LinkCapsule> capsules;
  std::vector<fcl::Capsuled> segments;  // each capsule's segment: radius 0
  std::vector<fcl::Capsuled> solids;    // each capsule itself, its radius + inflation_m
  std::vector<int> first_capsule;       // per entry, then one past the last capsule
  fcl::detail::GJKSolver_indep<double> gjk;
  fcl::detail::GJKSolver_libccd<double> signed_gjk;

  // The distance of capsule c at X_WC to the zone shape at X_WZ grown by inflation_m: the raw
  // shape's distance to the capsule grown by inflation_m (the same number, exact), with the
  // witness points moved back by inflation_m along the normal onto the capsule and the grown zone.
  template <typename ZoneGeometry>
  ZoneDistance Solve(std::size_t c, const Eigen::Isometry3d& X_WC, const ZoneGeometry& zone,
                     const Eigen::Isometry3d& X_WZ, const Eigen::Isometry3d& X_ZW) const {
    const double radius = capsules[c].radius_m;
    const double r = radius + inflation_m;
    ZoneDistance out;
    out.link_index = capsules[c].link_index;
    double d_segment = 0;
    Eigen::Vector3d p_segment, p_zone;
    if (SegmentDistance(c, X_WC, zone, X_WZ, X_ZW, &d_segment, &p_segment, &p_zone) &&
        d_segment > kSegmentContact_m) {
      out.n_W = (p_segment - p_zone) / d_segment;
      out.distance_m = d_segment - r;
      out.p_W_on_zone = inflation_m > 0 ? Eigen::Vector3d(p_zone + inflation_m * out.n_W) : p_zone;
      out.p_W_on_link = p_segment - radius * out.n_W;
      return out;
    }
    try {
      double d = 0;
      Eigen::Vector3d p_link;
      signed_gjk.shapeSignedDistance(solids[c], X_WC, zone, X_WZ, &d, &p_link, &p_zone);
      const Eigen::Vector3d out_of_zone = p_zone - p_link;  // moves the link out
      if (d < 0 && out_of_zone.norm() > 0) {
        out.distance_m = d;
        out.n_W = out_of_zone.normalized();
        out.p_W_on_link = inflation_m > 0 ? Eigen::Vector3d(p_link + inflation_m * out.n_W) : p_link;
        out.p_W_on_zone = inflation_m > 0 ? Eigen::Vector3d(p_zone + inflation_m * out.n_W) : p_zone;
        return out;
      }
    } catch (const std::exception&) {  // FCL's "failed at this configuration"; bad_alloc
    }
    // FCL failed: at least r deep (the segment touches the zone), out the top.
    out.distance_m = -r;
    out.n_W = Eigen::Vector3d::UnitZ();
    out.p_W_on_link = X_WC.translation();
    out.p_W_on_zone = out.p_W_on_link + r * out.n_W;
    return out;
  }

  // The distance of capsule c's segment to the raw zone shape and the nearest points, in W: a
  // box's in closed form (ClosestSegmentBox), other shapes' by GJK.
  template <typename ZoneGeometry>
  bool SegmentDistance(std::size_t c, const Eigen::Isometry3d& X_WC, const ZoneGeometry& zone,
                       const Eigen::Isometry3d& X_WZ, const Eigen::Isometry3d& X_ZW,
                       double* distance_m, Eigen::Vector3d* p_W_segment,
                       Eigen::Vector3d* p_W_zone) const {
    if constexpr (std::is_same_v<ZoneGeometry, fcl::Boxd>) {
      const Eigen::Isometry3d X_ZC = X_ZW * X_WC;
      const Eigen::Vector3d half_length_C(0, 0, 0.5 * capsules[c].length_m);
      const SegmentBoxClosest closest =
          ClosestSegmentBox(X_ZC * -half_length_C, X_ZC * half_length_C, 0.5 * zone.side);
      *distance_m = closest.distance_m;
      *p_W_segment = X_WZ * closest.p_B_on_segment;
      *p_W_zone = X_WZ * closest.p_B_on_box;
      return true;
    } else {
      return gjk.shapeDistance(segments[c], X_WC, zone, X_WZ, distance_m, p_W_segment, p_W_zone);
    }
  }

  // X_ZW: X_WZ's inverse (used by a box part only).
  ZoneDistance SolvePart(std::size_t c, const Eigen::Isometry3d& X_WC, const ZonePart& part,
                         const Eigen::Isometry3d& X_WZ, const Eigen::Isometry3d& X_ZW) const {
    if (part.capsule) return Solve(c, X_WC, part.capsule_shape, X_WZ, X_ZW);
    switch (part.kind) {
      case CollisionShape::Kind::kBox: return Solve(c, X_WC, part.box, X_WZ, X_ZW);
      case CollisionShape::Kind::kCylinder: return Solve(c, X_WC, part.cylinder, X_WZ, X_ZW);
      case CollisionShape::Kind::kSphere: return Solve(c, X_WC, part.sphere, X_WZ, X_ZW);
      case CollisionShape::Kind::kConvex: break;  // never a part: PartOf boxes a hull
    }
    return Solve(c, X_WC, part.box, X_WZ, X_ZW);
  }
};

namespace {

// A mesh hull of the platform as the box around it in its own frame (a zone a little larger than
// the hull, never smaller); a primitive as it is.
CollisionShape AsPrimitive(const CollisionShape& shape) {
  if (shape.kind != CollisionShape::Kind::kConvex) return shape;
  const Eigen::AlignedBox3d box_S = internal::BoundingBox(shape, Eigen::Isometry3d::Identity());
  CollisionShape box;
  box.kind = CollisionShape::Kind::kBox;
  box.box_size_m = box_S.sizes();
  box.X_LS = shape.X_LS * Eigen::Translation3d(box_S.center());
  return box;
}

ZonePart PartOf(const CollisionShape& primitive) {
  const CollisionShape shape = AsPrimitive(primitive);
  ZonePart part;
  part.kind = shape.kind;
  part.X_PZ = shape.X_LS;
  switch (shape.kind) {
    case CollisionShape::Kind::kBox: part.box = fcl::Boxd(shape.box_size_m); break;
    case CollisionShape::Kind::kCylinder:
      part.cylinder = fcl::Cylinderd(shape.radius_m, shape.length_m);
      break;
    case CollisionShape::Kind::kSphere: part.sphere = fcl::Sphered(shape.radius_m); break;
    case CollisionShape::Kind::kConvex: break;  // AsPrimitive made it a box
  }
  return part;
}

// A shape grown by margin in every direction, enclosed in a shape of the same kind.
CollisionShape Grown(CollisionShape shape, double margin) {
  shape.box_size_m.array() += 2 * margin;
  shape.radius_m += margin;
  if (shape.kind == CollisionShape::Kind::kCylinder) shape.length_m += 2 * margin;
  if (shape.kind != CollisionShape::Kind::kBox) shape.box_size_m.setZero();
  return shape;
}

}  // namespace

BaseZone::BaseZone(const KinematicChain& chain, const PlatformModel& platform,
                   const BaseZoneParams& params) {
  ThrowIfInvalid("BaseZone", params.Validate());
  if (params.first_link > chain.num_joints()) {
    throw std::invalid_argument("BaseZone: first_link must be at most the chain's last link " +
                                std::to_string(chain.num_joints()) + ", got " +
                                std::to_string(params.first_link));
  }
  if (platform.shapes.empty()) {
    throw std::invalid_argument("BaseZone: platform '" + platform.name +
                                "' has no collision shape to build the zone from");
  }
  auto impl = std::make_shared<Impl>();
  switch (params.shape) {
    case BaseZoneParams::Shape::kBox:
    case BaseZoneParams::Shape::kCylinder:
      impl->zone_P = ZoneShape(platform, params);
      impl->zone_shapes_P = {impl->zone_P};
      impl->parts = {PartOf(impl->zone_P)};
      break;
    case BaseZoneParams::Shape::kCapsule: {
      LinkCapsule capsule = EnclosingCapsule(0, ZoneShape(platform, params));
      capsule.radius_m += params.margin_m;
      impl->capsule_P = capsule;
      ZonePart part;
      part.capsule = true;
      part.capsule_shape = fcl::Capsuled(capsule.radius_m, capsule.length_m);
      part.X_PZ = capsule.X_LC;
      impl->parts = {part};
      CollisionShape cylinder;
      cylinder.kind = CollisionShape::Kind::kCylinder;
      cylinder.radius_m = capsule.radius_m;
      cylinder.length_m = capsule.length_m;
      cylinder.X_LS = capsule.X_LC;
      impl->zone_shapes_P.push_back(cylinder);
      for (const double end : {-0.5, 0.5}) {
        CollisionShape sphere;
        sphere.kind = CollisionShape::Kind::kSphere;
        sphere.radius_m = capsule.radius_m;
        sphere.X_LS = capsule.X_LC * Eigen::Translation3d(0, 0, end * capsule.length_m);
        impl->zone_shapes_P.push_back(sphere);
      }
      impl->zone_P = impl->zone_shapes_P.front();
      break;
    }
    case BaseZoneParams::Shape::kPlatform:
      impl->inflation_m = params.margin_m;
      for (const CollisionShape& shape : platform.shapes) {
        impl->parts.push_back(PartOf(shape));
        impl->zone_shapes_P.push_back(Grown(AsPrimitive(shape), params.margin_m));
      }
      impl->zone_P = impl->zone_shapes_P.front();
      break;
  }
  for (int i = params.first_link; i <= chain.num_joints(); ++i) {
    const ChainLink& link = chain.links()[static_cast<std::size_t>(i)];
    if (link.collisions.empty()) continue;
    impl->first_capsule.push_back(static_cast<int>(impl->capsules.size()));
    for (const CollisionShape& shape : link.collisions) {
      const LinkCapsule capsule = EnclosingCapsule(i, shape);
      impl->capsules.push_back(capsule);
      impl->segments.emplace_back(0.0, capsule.length_m);
      impl->solids.emplace_back(capsule.radius_m + impl->inflation_m, capsule.length_m);
    }
  }
  if (impl->capsules.empty()) {
    throw std::invalid_argument("BaseZone: no collision shape on chain links " +
                                std::to_string(params.first_link) + ".." +
                                std::to_string(chain.num_joints()) + " to check");
  }
  impl->first_capsule.push_back(static_cast<int>(impl->capsules.size()));
  impl_ = std::move(impl);
}

int BaseZone::num_links() const { return static_cast<int>(impl_->first_capsule.size()) - 1; }

const CollisionShape& BaseZone::zone_P() const { return impl_->zone_P; }

const std::vector<CollisionShape>& BaseZone::zone_shapes_P() const { return impl_->zone_shapes_P; }

std::optional<LinkCapsule> BaseZone::capsule_P() const { return impl_->capsule_P; }

const std::vector<LinkCapsule>& BaseZone::capsules() const { return impl_->capsules; }

int BaseZone::Distances(const KinematicsData& data, const Eigen::Isometry3d& X_WP,
                        ZoneDistance* out) const {
  const Impl& m = *impl_;
  const int n = num_links();
  const std::size_t num_parts = m.parts.size();
  // The zone's parts placed once a query, not once per capsule (on the stack: the first
  // kPlacedOnce of them; a zone of more, kPlatform's of a many-shaped platform, places the rest
  // per pair).
  constexpr std::size_t kPlacedOnce = 8;
  std::array<Eigen::Isometry3d, kPlacedOnce> X_WZ_once, X_ZW_once;
  const std::size_t placed_once = std::min(num_parts, kPlacedOnce);
  for (std::size_t z = 0; z < placed_once; ++z) {
    X_WZ_once[z] = X_WP * m.parts[z].X_PZ;
    X_ZW_once[z] = X_WZ_once[z].inverse();
  }
  for (int e = 0; e < n; ++e) {
    const auto begin = static_cast<std::size_t>(m.first_capsule[static_cast<std::size_t>(e)]);
    const auto end = static_cast<std::size_t>(m.first_capsule[static_cast<std::size_t>(e) + 1]);
    ZoneDistance& nearest = out[e];
    nearest.distance_m = std::numeric_limits<double>::infinity();
    for (std::size_t c = begin; c < end; ++c) {
      const auto link = static_cast<std::size_t>(m.capsules[c].link_index);
      assert(link < data.X_WL.size());
      const Eigen::Isometry3d X_WC = data.X_WL[link] * m.capsules[c].X_LC;
      for (std::size_t z = 0; z < num_parts; ++z) {
        ZoneDistance d;
        if (z < placed_once) {
          d = m.SolvePart(c, X_WC, m.parts[z], X_WZ_once[z], X_ZW_once[z]);
        } else {
          const Eigen::Isometry3d X_WZ = X_WP * m.parts[z].X_PZ;
          d = m.SolvePart(c, X_WC, m.parts[z], X_WZ, X_WZ.inverse());
        }
        if (d.distance_m < nearest.distance_m) nearest = d;
      }
    }
  }
  return n;
}

}  // namespace ajar::geometry
