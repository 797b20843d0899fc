#pragma once
// The arm's contacts with itself (private to sim/physics/src): the link pairs the robot's
// self-collision filter checks (geometry/self_collision.h), found by the dispatcher after the
// broadphase's pairs, without taking from the heap once the arm is built.
//
// Bullet's own way, the broadphase pairing two link colliders whenever their boxes overlap, builds
// a compound-compound algorithm for the pair each time (its child pair cache and hash tables come
// from the heap, so do the traversal stack and manifold arrays of each of its steps). Here every
// checked pair, and every pair of their shapes, has its slot from the start (ArmSelfCollision::
// AddPair, at build time). A shape pair's algorithm, one of Bullet's convex ones (sphere-sphere,
// box-box, GJK), exists while the two shapes' boxes are within the pair's contact breaking
// threshold, as under Bullet's compound algorithm; it comes from the dispatcher's pool, as does
// its manifold, which is the dispatcher's like any other (the solver, the wrist sensor and
// BulletWorld::Contacts see it). The broadphase never pairs two arm links (their groups do not
// meet), so nothing else changes while the arm's shapes are apart.
#include <btBulletCollisionCommon.h>

#include <vector>

namespace ajar::physics::internal {

class ArmSelfCollision {
 public:
  // Checks the shapes of collider a against those of b from now on: each collider's shape is a
  // btCompoundShape of convex children (BulletWorld::Impl::MakeCompound) or one convex shape.
  // dispatcher_flags: the dispatcher's (how it sets its manifolds' breaking threshold). Allocates
  // (build time).
  void AddPair(const btCollisionObject* a, const btCollisionObject* b, int dispatcher_flags);
  // The contacts of every pair, with the colliders' world transforms and boxes of this step (after
  // the broadphase's pairs). Allocates nothing while the dispatcher's pools last.
  void Dispatch(btCollisionDispatcher* dispatcher, const btDispatcherInfo& info);
  // Frees every shape pair's algorithm (and so its manifold) and forgets the pairs.
  void Clear(btCollisionDispatcher* dispatcher);
  // Shape pairs (slots) over every link pair.
  int shape_pairs() const { return static_cast<int>(shapes_.size()); }

 private:
  struct ShapePair {
    int child_a = -1, child_b = -1;  // child indices in the compounds (-1: the shape itself)
    btCollisionAlgorithm* algorithm = nullptr;  // while the shapes' boxes are near
  };
  struct LinkPair {
    const btCollisionObject* a = nullptr;
    const btCollisionObject* b = nullptr;
    btScalar threshold = 0;  // contact breaking threshold, as the dispatcher gives its manifolds
    int first = 0, count = 0;  // its shape pairs in shapes_
    int live = 0;              // of them, those with an algorithm
  };
  void Release(btCollisionDispatcher* dispatcher, LinkPair* link, ShapePair* pair);
  std::vector<LinkPair> links_;
  std::vector<ShapePair> shapes_;
};

// Bullet's dispatcher, plus the arm's own pairs after the broadphase's, and room reserved in its
// manifold list for every manifold its pool holds (a new manifold then never grows the list).
class ArmDispatcher : public btCollisionDispatcher {
 public:
  ArmDispatcher(btCollisionConfiguration* config, int manifold_pool_size);
  ~ArmDispatcher() override;
  void dispatchAllCollisionPairs(btOverlappingPairCache* pairs, const btDispatcherInfo& info,
                                 btDispatcher* dispatcher) override;
  ArmSelfCollision& self() { return self_; }

 private:
  ArmSelfCollision self_;
};

}  // namespace ajar::physics::internal
