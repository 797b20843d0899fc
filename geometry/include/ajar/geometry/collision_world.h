#pragma once
// The robot's collision model of the world: named static objects, each one or more primitive
// shapes placed in W, and distance and collision queries of one shape against all of them.
// The robot's belief, not the simulator's truth (that is Bullet, in sim/).
//
// FCL 0.7 computes every answer; its types stay in collision_world.cpp and every result is
// re-expressed here in Eigen, in W. What FCL 0.7 does (seen while writing this; the tests in
// tests/geometry/collision_world_test.cpp check the results against hand-worked values):
// - its witness points come back in W, in the order of the two objects asked about;
// - its plain distance reports -1 and zero points for any penetration; its signed distance
//   (libccd GJK/EPA) reports minus the penetration depth, with witness points on both surfaces.
//   SignedDistance below uses the first, then the second for the pairs that penetrate.
//
// Frames: W the world; S the frame of a shape (a box centred on S, a cylinder centred on S along
// its z axis, a sphere centred on S). Units SI, conventions in ajar/controller/types.h.
//
// Allocation and cost: queries allocate (FCL builds a geometry for the query and a GJK object for
// every pair it solves; the candidate list is a std::vector). They are meant for planning and
// checks, not for a 1 kHz control cycle. One LWR link shape (a cylinder) against the kitchen's
// 27 shapes costs about 4 us when separated, the LWR's 9 link shapes 36 us
// (bench/micro_benchmarks.cpp, BM_ArmDistanceToKitchen); a penetrating pair adds an EPA solve.
// Queries are const and keep no state.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::geometry {

/// The nearest object to a query shape.
struct WorldDistance {
  /// Signed distance, m: the gap when separated (> 0), 0 touching, minus the penetration depth
  /// (the shortest translation that separates the two) when they overlap (< 0). Accurate to
  /// about 1e-6 m (FCL's GJK tolerance), the penetration depth too.
  double distance_m = 0;
  /// Witness point on the nearest object's surface, in W, to about 1e-6 m. In penetration the
  /// object's point deepest inside the query, to about 2e-4 m (FCL's EPA on curved shapes); on a
  /// face-to-face contact or overlap, any point of it.
  Eigen::Vector3d p_W_on_world = Eigen::Vector3d::Zero();
  /// Witness point on the query's surface, in W; p_W_on_query - p_W_on_world has length
  /// |distance_m| and points from the object to the query when separated.
  Eigen::Vector3d p_W_on_query = Eigen::Vector3d::Zero();
  int object_index = -1;    ///< the nearest object (CollisionWorld::object_name)
  std::string object_name;  ///< its name
  int shape_index = -1;     ///< which of the world's shapes (CollisionWorld::shape)
};

/// One shape of a CollisionWorld.
struct WorldShape {
  int object_index = -1;  ///< the object it belongs to
  CollisionShape shape;   ///< its kind and size (its X_LS is not used: X_WS is the whole pose)
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();  ///< shape frame S in W
};

/// Static objects in W, each a name and one or more box, cylinder, sphere or convex (mesh hull)
/// shapes. Build once,
/// query many times. Movable, not copyable.
class CollisionWorld {
 public:
  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Adds `shape` with its frame S at X_WS to the object called `object_name`, creating the
  /// object if there is none of that name yet; returns the shape's index. Only the shape's kind
  /// and size are read: its X_LS is not applied (compose it into X_WS, as X_WL * shape.X_LS).
  /// Throws std::invalid_argument on an empty name, a size that is not positive and finite, or
  /// a pose that is not finite.
  int AddShape(const std::string& object_name, const CollisionShape& shape,
               const Eigen::Isometry3d& X_WS);

  /// A copy with the same objects and shapes in the same order (so with the same indices), to
  /// add to: what a moving robot's belief at one of its poses is built from. Allocates.
  CollisionWorld Clone() const;

  int num_objects() const;
  const std::string& object_name(int object_index) const;
  std::optional<int> FindObject(const std::string& object_name) const;
  int num_shapes() const;
  const WorldShape& shape(int shape_index) const;

  /// The object nearest to `query` (kind and size; X_LS not used) with its frame at X_WQ, and
  /// the signed distance to it; nullopt if the world is empty. In penetration the deepest of
  /// the overlapping shapes is reported. Ties between shapes go to the lower shape index.
  std::optional<WorldDistance> SignedDistance(const CollisionShape& query,
                                              const Eigen::Isometry3d& X_WQ) const;
  /// The same for a caller that needs the distance only if it is below below_m (a running
  /// minimum): nullopt also when no shape's bounding box comes within below_m of the query's;
  /// otherwise SignedDistance()'s answer whenever that is below below_m, and a distance at or
  /// above below_m when it is not.
  std::optional<WorldDistance> SignedDistanceBelow(const CollisionShape& query,
                                                   const Eigen::Isometry3d& X_WQ,
                                                   double below_m) const;

  /// Whether `query` at X_WQ comes within margin_m (>= 0) of any object: SignedDistance(...)
  /// ->distance_m <= margin_m (touching counts), without computing the nearest object. An empty
  /// world collides with nothing. Throws std::invalid_argument on a negative or non-finite margin.
  bool Collides(const CollisionShape& query, const Eigen::Isometry3d& X_WQ, double margin_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One collision shape of a kinematic chain's link, placed in W.
struct LinkShape {
  int link_index = 0;    ///< 0 (the base) .. num_joints (KinematicChain::links())
  CollisionShape shape;  ///< as in the chain: its X_LS is the shape's pose in the link frame
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();  ///< X_WL * X_LS at the configuration
};

/// Every collision shape of every link of `chain` (base first, then link by link, each link's
/// shapes in their order) at the configuration of the last ForwardKinematics call on `data`.
std::vector<LinkShape> ArmCollisionShapes(const KinematicChain& chain, const KinematicsData& data);

/// The same into `shapes` (resized; allocates nothing once it has held as many).
void ArmCollisionShapes(const KinematicChain& chain, const KinematicsData& data,
                        std::vector<LinkShape>* shapes);

}  // namespace ajar::geometry
