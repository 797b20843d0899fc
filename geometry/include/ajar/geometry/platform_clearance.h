#pragma once
// The mobile platform's distances to the robot's map of the static world, every control cycle: what
// the base law's obstacle field needs (ajar/controller/mobile_base.h, ObstacleInput). FCL 0.7's GJK
// (GJKSolver_indep::shapeDistance) on shapes built once in the constructor, behind a bounding-box
// prefilter, as in arm_collision_checker.h: no allocation per query.
//
// For every pair (platform shape, world shape) whose boxes come within range_m: GJK's distance and
// witness points. Overlapping shapes (GJK reports no distance) get distance 0, the witness on the
// platform at its shape's centre and the direction from the world shape's centre to it, flattened
// onto the floor (the way out a base can drive); the field keeps platforms far from that.
//
// Frames: W world, P platform (platform.h). Units SI.
#include <Eigen/Geometry>
#include <memory>

#include "ajar/geometry/collision_world.h"
#include "ajar/geometry/platform.h"

namespace ajar::geometry {

/// One world shape near the platform.
struct PlatformObstacle {
  int object_index = -1;  ///< the CollisionWorld object it belongs to
  double distance_m = 0;  ///< >= 0; 0 when touching or overlapping
  Eigen::Vector3d p_W_on_platform = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_W_on_world = Eigen::Vector3d::Zero();
  /// Unit, in W: from the world shape towards the platform (p_on_platform - p_on_world over the
  /// distance when separated).
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitX();
};

/// Immutable once built; copies share the geometry. Nearest is const and may run on several
/// threads at once.
class PlatformClearance {
 public:
  /// Throws std::invalid_argument for a platform without collision shapes.
  PlatformClearance(const PlatformModel& platform, const CollisionWorld& world);

  /// The world shapes within range_m of the platform at X_WP, the nearest of each world shape
  /// to any platform shape, nearest first: at most max_out of them into `out` (a caller-owned
  /// buffer); returns how many. Allocates nothing.
  int Nearest(const Eigen::Isometry3d& X_WP, double range_m, PlatformObstacle* out,
              int max_out) const;

  int num_world_shapes() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace ajar::geometry
