#include "arm_self_collision.h"

#include <LinearMath/btAabbUtil2.h>

#include <algorithm>

namespace ajar::physics::internal {
namespace {

int ChildCount(const btCollisionShape* shape) {
  return shape->isCompound() ? static_cast<const btCompoundShape*>(shape)->getNumChildShapes()
                             : 1;
}

// Child `index` of a collider's shape (-1: the shape itself) and its pose in the collider's frame.
const btCollisionShape* Child(const btCollisionShape* shape, int index, btTransform* X_CS) {
  if (index < 0) {
    X_CS->setIdentity();
    return shape;
  }
  const auto* compound = static_cast<const btCompoundShape*>(shape);
  *X_CS = compound->getChildTransform(index);
  return compound->getChildShape(index);
}

}  // namespace

void ArmSelfCollision::AddPair(const btCollisionObject* a, const btCollisionObject* b,
                               int dispatcher_flags) {
  LinkPair link;
  link.a = a;
  link.b = b;
  // The threshold btCollisionDispatcher::getNewManifold gives the pair's manifolds: contact points
  // farther apart than it are dropped, so shapes farther apart need no algorithm.
  link.threshold =
      (dispatcher_flags & btCollisionDispatcher::CD_USE_RELATIVE_CONTACT_BREAKING_THRESHOLD) != 0
          ? std::min(a->getCollisionShape()->getContactBreakingThreshold(gContactBreakingThreshold),
                     b->getCollisionShape()->getContactBreakingThreshold(gContactBreakingThreshold))
          : gContactBreakingThreshold;
  link.first = static_cast<int>(shapes_.size());
  const bool compound_a = a->getCollisionShape()->isCompound();
  const bool compound_b = b->getCollisionShape()->isCompound();
  for (int i = 0; i < ChildCount(a->getCollisionShape()); ++i) {
    for (int j = 0; j < ChildCount(b->getCollisionShape()); ++j) {
      ShapePair pair;
      pair.child_a = compound_a ? i : -1;
      pair.child_b = compound_b ? j : -1;
      shapes_.push_back(pair);
    }
  }
  link.count = static_cast<int>(shapes_.size()) - link.first;
  links_.push_back(link);
}

void ArmSelfCollision::Release(btCollisionDispatcher* dispatcher, LinkPair* link,
                               ShapePair* pair) {
  if (pair->algorithm == nullptr) return;
  pair->algorithm->~btCollisionAlgorithm();  // releases the manifold it made
  dispatcher->freeCollisionAlgorithm(pair->algorithm);
  pair->algorithm = nullptr;
  --link->live;
}

void ArmSelfCollision::Dispatch(btCollisionDispatcher* dispatcher, const btDispatcherInfo& info) {
  for (LinkPair& link : links_) {
    const btBroadphaseProxy* proxy_a = link.a->getBroadphaseHandle();
    const btBroadphaseProxy* proxy_b = link.b->getBroadphaseHandle();
    // The broadphase's boxes (this step's, grown by Bullet's contact threshold) first.
    const bool near = proxy_a != nullptr && proxy_b != nullptr &&
                      TestAabbAgainstAabb2(proxy_a->m_aabbMin, proxy_a->m_aabbMax,
                                           proxy_b->m_aabbMin, proxy_b->m_aabbMax) &&
                      dispatcher->needsCollision(link.a, link.b);
    if (!near && link.live == 0) continue;  // apart, and nothing to release
    const btCollisionShape* shape_a = link.a->getCollisionShape();
    const btCollisionShape* shape_b = link.b->getCollisionShape();
    const btTransform& X_WA = link.a->getWorldTransform();
    const btTransform& X_WB = link.b->getWorldTransform();
    const btVector3 grow(link.threshold, link.threshold, link.threshold);
    for (int k = link.first; k < link.first + link.count; ++k) {
      ShapePair& pair = shapes_[static_cast<std::size_t>(k)];
      if (!near) {
        Release(dispatcher, &link, &pair);
        continue;
      }
      btTransform X_AS, X_BT;
      const btCollisionShape* child_a = Child(shape_a, pair.child_a, &X_AS);
      const btCollisionShape* child_b = Child(shape_b, pair.child_b, &X_BT);
      const btTransform X_WS = X_WA * X_AS;
      const btTransform X_WT = X_WB * X_BT;
      btVector3 min_a, max_a, min_b, max_b;
      child_a->getAabb(X_WS, min_a, max_a);
      child_b->getAabb(X_WT, min_b, max_b);
      if (!TestAabbAgainstAabb2(min_a - grow, max_a + grow, min_b, max_b)) {
        Release(dispatcher, &link, &pair);
        continue;
      }
      // The wrappers as btCompoundCompoundCollisionAlgorithm makes them: the child's shape and
      // world pose on the link's collision object.
      const btCollisionObjectWrapper top_a(nullptr, shape_a, link.a, X_WA, -1, -1);
      const btCollisionObjectWrapper top_b(nullptr, shape_b, link.b, X_WB, -1, -1);
      const btCollisionObjectWrapper wrap_a(&top_a, child_a, link.a, X_WS, -1, pair.child_a);
      const btCollisionObjectWrapper wrap_b(&top_b, child_b, link.b, X_WT, -1, pair.child_b);
      if (pair.algorithm == nullptr) {
        pair.algorithm =
            dispatcher->findAlgorithm(&wrap_a, &wrap_b, nullptr, BT_CONTACT_POINT_ALGORITHMS);
        if (pair.algorithm == nullptr) continue;
        ++link.live;
      }
      btManifoldResult result(&wrap_a, &wrap_b);
      result.setShapeIdentifiersA(-1, pair.child_a);
      result.setShapeIdentifiersB(-1, pair.child_b);
      pair.algorithm->processCollision(&wrap_a, &wrap_b, info, &result);
    }
  }
}

void ArmSelfCollision::Clear(btCollisionDispatcher* dispatcher) {
  for (LinkPair& link : links_) {
    for (int k = link.first; k < link.first + link.count; ++k)
      Release(dispatcher, &link, &shapes_[static_cast<std::size_t>(k)]);
  }
  shapes_.clear();
  links_.clear();
}

ArmDispatcher::ArmDispatcher(btCollisionConfiguration* config, int manifold_pool_size)
    : btCollisionDispatcher(config) {
  m_manifoldsPtr.reserve(manifold_pool_size);
}

ArmDispatcher::~ArmDispatcher() { self_.Clear(this); }

void ArmDispatcher::dispatchAllCollisionPairs(btOverlappingPairCache* pairs,
                                              const btDispatcherInfo& info,
                                              btDispatcher* dispatcher) {
  btCollisionDispatcher::dispatchAllCollisionPairs(pairs, info, dispatcher);
  self_.Dispatch(this, info);
}

}  // namespace ajar::physics::internal
