#pragma once
// Bullet's solver and world with the storage of a step made up front (private to sim/physics/src).
//
// Bullet grows its per-step lists (btAlignedObjectArray) to the largest step so far: the first
// step with more contact points or manifolds than any before takes from the heap, in the solver
// (a constraint, a Jacobian and a response row per point), in the island manager and in the
// multibody world's island callback (a pointer per manifold). A control cycle must not allocate,
// and an arm's links may first touch each other, or a cupboard, in one. Room is made here for as
// many manifolds as the dispatcher's pool holds (ArmDispatcher reserves its own list) and for
// kContactPointsPerManifold points in each; past that Bullet takes from the heap again, as it does
// for a manifold past the pool. The room is address space until a step fills it.
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <algorithm>
#include <cstddef>
#include <new>

namespace ajar::physics::internal {

// Bullet's most points in one manifold (MANIFOLD_CACHE_SIZE).
inline constexpr int kContactPointsPerManifold = 4;

// Memory of our own lent to one btAlignedObjectArray (initializeFromBuffer): the array uses it as
// its room and never frees it; unlike Bullet's own allocations it is not written until a step
// fills it, so a large room costs address space only.
class LentRoom {
 public:
  LentRoom() = default;
  LentRoom(const LentRoom&) = delete;
  LentRoom& operator=(const LentRoom&) = delete;
  ~LentRoom() { Free(); }
  // Gives `array` room for `capacity` elements, its elements kept, unless it has that already.
  template <class T>
  void Reserve(btAlignedObjectArray<T>* array, int capacity);
  // Empties `array` and takes the room back (before the array goes).
  template <class T>
  void Release(btAlignedObjectArray<T>* array) {
    array->clear();
    Free();
  }

 private:
  void Free();
  void* memory_ = nullptr;
  std::size_t alignment_ = 0;
};

class PreallocatedSolver : public btMultiBodyConstraintSolver {
 public:
  PreallocatedSolver() = default;
  ~PreallocatedSolver() override;
  // Room for `contact_points` contact points, each a normal and two friction rows (colliders here
  // have no rolling or spinning friction, so those rows never exist), plus `other_rows` rows of
  // joint limits, motors and the grasp; for the Jacobians of rows between two bodies of at most
  // `max_body_dofs` (btMultiBody::getNumDofs() + 6) each; `delta_velocities` for every body's
  // (the sum of their getNumDofs() + 6); the scratch of a body of at most `max_links` links.
  // Grows only (a smaller call keeps the room made).
  void Reserve(int contact_points, int other_rows, int max_body_dofs, int delta_velocities,
               int max_links);

 private:
  enum Room { kNormal, kFriction, kOther, kJacobians, kUnitResponses, kDeltaV, kR, kV, kM, kRooms };
  LentRoom rooms_[kRooms];
};

class PreallocatedWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;
  // Room for `manifolds` manifolds in the island manager's list and in the island callback's.
  // The island manager has no way to reserve its list: it is grown by one island pass over as
  // many empty manifolds of `object` (not static, with a contact response) with itself, made and
  // released again, last first (the dispatcher's list and the pool's free list end as they
  // were). Not during a step.
  void ReserveIslands(btCollisionDispatcher* dispatcher, const btCollisionObject* object,
                      int manifolds);
};

template <class T>
void LentRoom::Reserve(btAlignedObjectArray<T>* array, int capacity) {
  if (array->capacity() >= capacity) return;
  const std::size_t alignment = std::max<std::size_t>(alignof(T), 16);
  void* memory = ::operator new(sizeof(T) * static_cast<std::size_t>(capacity),
                                std::align_val_t(alignment));
  T* data = static_cast<T*>(memory);
  const int size = array->size();
  for (int i = 0; i < size; ++i) new (&data[i]) T((*array)[i]);
  array->initializeFromBuffer(memory, size, capacity);  // frees the array's own room, if any
  Free();                                               // and ours, if it had that
  memory_ = memory;
  alignment_ = alignment;
}

}  // namespace ajar::physics::internal
