#pragma once
// The critical zone around a mobile platform (paper Sec. 2.3: "artificial repelling potential or
// velocity fields between arm and base ... prevent intrusion of the arm into a critical zone around
// the platform"), and what such a field needs every control cycle: the signed distance of each
// checked arm link to the zone, with witness points and the direction in which it grows. FCL
// computes it on geometry built once, in the constructor.
//
// The zone, in the platform frame P (platform.h), from the axis-aligned bounding box in P of the
// platform's collision shapes (boxes, cylinders, spheres):
// - its top: z = height_m if height_m > 0 (it must not be below the shapes' top), else the shapes'
//   top + margin_m; its bottom: z = 0 (the floor), or the shapes' bottom if that is lower;
// - kBox: that bounding box widened by margin_m on every side in x and y;
// - kCylinder: a vertical cylinder about P's z axis whose radius is the distance from the axis to
//   the bounding box footprint's farthest corner plus margin_m (a base that turns on the spot
//   sweeps it).
// - kCapsule: the capsule enclosing the shapes' own bounding box (bottom at the shapes' bottom, not
//   the floor; top raised to height_m if that is > 0), as an arm link's box is enclosed below
//   (EnclosingCapsule: along the box's longest axis, of radius half its cross-section's diagonal),
//   its radius plus margin_m. For ur5_mobile's 0.6 x 0.5 x 0.36 m platform: along x, radius
//   0.308 m + margin_m.
// - kPlatform: the platform's own collision shapes (the URDF's), each grown by margin_m in every
//   direction (the set of points within margin_m of a shape). No bounding box, no floor: height_m
//   must be 0. A link's distance to it is its distance to the raw shapes minus margin_m, which is
//   exact for that set; inside two overlapping shapes it is the deeper of the two depths (a lower
//   bound on the depth in their union).
//
// The arm: every collision shape of the checked links (first_link .. num_joints; the base link and
// the shoulder stand on the platform, always inside) is enclosed in a capsule (a segment swept by
// a sphere), because a capsule's distance is its segment's distance minus its radius:
// - a cylinder of radius r and length l: the capsule of radius r over the same axis segment; its
//   caps stick out r beyond the end faces (conservative by up to r at the ends);
// - a box: the capsule along its longest axis over its length, of the smallest radius that holds
//   the box (half its cross-section's diagonal; conservative at the ends and along the faces);
// - a sphere: the sphere (a capsule of length 0).
// - a mesh hull: the capsule along its bounding box's longest side through the box's centre, of
//   the radius of the vertex farthest from that axis.
//
// Signed distance of a capsule (segment s, radius r) to the zone Z, three cases:
// - s clear of Z (the link clear of Z, or in it less than r deep): FCL's GJK (GJKSolver_indep::
//   shapeDistance) on s and Z gives d_s and the nearest points; distance = d_s - r, exact (to
//   GJK's 1e-6 m) in shallow penetration too, and no heap allocation;
// - s touching or inside Z (the link more than r deep): FCL's signed distance (libccd GJK/EPA,
//   GJKSolver_libccd::shapeSignedDistance) on the capsule and Z: minus the penetration depth, to
//   about 1e-5 m. This path ALLOCATES (FCL 0.7 builds libccd objects and the EPA polytope on the
//   heap: 179 allocations measured for a capsule in a box) and costs tens of microseconds; the
//   repelling field keeps links out long before.
// - should FCL fail on a degenerate pair (it throws), the entry reads -r (the least depth a
//   touching segment implies), n_W straight up, p_W_on_link the capsule's centre: Distances
//   never throws.
// Either way, for each entry: p_W_on_link - p_W_on_zone = distance_m * n_W, with n_W the unit
// direction from the zone towards the link. Separated: the nearest points, the gap pointing from
// the zone to the link. Penetrating: p_W_on_link is the link's point deepest in the zone,
// p_W_on_zone the point on the zone's surface where it would come out, and moving the link by
// p_W_on_zone - p_W_on_link (|distance_m| along n_W) makes the two touch.
//
// Units SI, frames as in ajar/controller/types.h: W world, P platform, L a chain link, Z the zone's
// frame (its centre, axes of P), C a capsule's frame (its centre, the segment along its z).
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/platform.h"

namespace ajar::geometry {

struct BaseZoneParams {
  enum class Shape { kBox, kCylinder, kCapsule, kPlatform };
  Shape shape = Shape::kBox;
  /// How far the zone reaches beyond the platform's shapes in x and y (and above them when
  /// height_m is 0), m, >= 0.
  double margin_m = 0.1;
  /// The zone's top above P's z = 0, m; 0: the platform shapes' top + margin_m. >= 0; 0 with
  /// kPlatform (that zone follows the shapes).
  double height_m = 0;
  /// The first chain link checked (KinematicChain::links() index, >= 0). The links below it
  /// stand on the platform: inside the zone in every posture, they would cost the signed path
  /// (and its allocations) every cycle. For ur5_mobile.urdf 3, the forearm: the upper arm's
  /// capsule reaches down to 0.41 m above the floor in every posture, into any zone higher than
  /// that, and its lift limits keep it above the platform anyway.
  int first_link = 3;
  ConfigCheck Validate() const;  ///< nothing when usable, else the first problem
};

/// One checked link's distance to the zone: the nearest of its capsules.
struct ZoneDistance {
  int link_index = 0;  ///< the chain link (KinematicChain::links() index)
  /// Signed distance, m: > 0 clear of the zone, 0 touching, minus the penetration depth (the
  /// shortest translation that brings the link out) inside it.
  double distance_m = 0;
  /// Witness points in W: on the link's capsule, on the zone's surface (see the header comment).
  Eigen::Vector3d p_W_on_link = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_W_on_zone = Eigen::Vector3d::Zero();
  /// Unit, in W: from the zone towards the link; moving the link point along it increases
  /// distance_m at unit rate. p_W_on_link - p_W_on_zone = distance_m * n_W.
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();
};

/// A capsule enclosing one collision shape of a checked link.
struct LinkCapsule {
  int link_index = 0;
  /// The capsule's frame C in the link frame L: its segment along C's z, centred on C.
  Eigen::Isometry3d X_LC = Eigen::Isometry3d::Identity();
  double radius_m = 0;
  double length_m = 0;  ///< the segment's length; the capsule is length_m + 2 radius_m long
};

/// The critical zone of one platform and the capsules of one chain's checked links. Immutable once
/// built; copies share the geometry. Distances is const, keeps no state and may run on several
/// threads at once.
class BaseZone {
 public:
  /// Builds the zone and the capsules (allocates). Throws std::invalid_argument for parameters
  /// BaseZoneParams::Validate() rejects, a first_link beyond the chain's last link, no collision
  /// shape on the checked links or on the platform, or a height_m below the platform's top.
  BaseZone(const KinematicChain& chain, const PlatformModel& platform,
           const BaseZoneParams& params);

  /// The checked links that have collision shapes: the entries Distances writes.
  int num_links() const;

  /// The distance of every checked link to the zone, with the links at the poses of the last
  /// ForwardKinematics call on `data` (for `chain` of the constructor, its base at
  /// X_WA = X_WP * platform.X_PA) and the platform at X_WP. Writes num_links() entries, link by
  /// link in chain order, into `out` (a caller-owned buffer of at least num_links()) and returns
  /// that count. Allocates nothing unless a link's capsule segment touches the zone (see above);
  /// never throws. Cost, separated: about 0.55 us a capsule against a box zone, 1.2 us against a
  /// cylinder (GJK iterates on its curved side); ur5_mobile's 5 capsules with forward kinematics
  /// 2.8 and 6.2 us (bench/micro_benchmarks.cpp, BM_BaseZoneDistances). The deep path: 20-30 us.
  int Distances(const KinematicsData& data, const Eigen::Isometry3d& X_WP, ZoneDistance* out) const;

  /// The zone in P, for kBox and kCylinder zones: kind kBox (box_size_m) or kCylinder (radius_m,
  /// length_m along z), its pose in P in the field X_LS (X_PZ: the zone's centre, axes of P). For
  /// the other shapes, the first of zone_shapes_P().
  const CollisionShape& zone_P() const;
  /// The zone as collision shapes in P (poses in X_LS), for a collision world (CollisionWorld
  /// has no capsule and does not grow shapes): kBox and kCylinder the zone itself; kCapsule a
  /// cylinder over the segment and a sphere at each end (exactly the capsule); kPlatform each
  /// platform shape grown by margin_m, a box by 2 margin_m on each edge and a cylinder by margin_m
  /// in radius and 2 margin_m in length (both enclose the rounded shape Distances measures; at
  /// most (sqrt(3) - 1) margin_m beyond it at a box's corner), a sphere by margin_m (exact).
  const std::vector<CollisionShape>& zone_shapes_P() const;
  /// kCapsule: the zone's capsule in P (link_index 0, X_LC its pose X_PC, radius with the
  /// margin); nullopt for the other shapes.
  std::optional<LinkCapsule> capsule_P() const;
  /// Every capsule, link by link in chain order, each link's in the order of its shapes.
  const std::vector<LinkCapsule>& capsules() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

/// The smallest-radius capsule along the shape's axis (cylinder), longest axis (box), or the
/// sphere itself, as described above; X_LC in the shape's link frame.
LinkCapsule EnclosingCapsule(int link_index, const CollisionShape& shape);

}  // namespace ajar::geometry
