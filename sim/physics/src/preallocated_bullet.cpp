#include "preallocated_bullet.h"

#include <BulletDynamics/Featherstone/btMultiBodyInplaceSolverIslandCallback.h>

#include <vector>

namespace ajar::physics::internal {

void LentRoom::Free() {
  if (memory_ != nullptr) ::operator delete(memory_, std::align_val_t(alignment_));
  memory_ = nullptr;
}

PreallocatedSolver::~PreallocatedSolver() {
  rooms_[kNormal].Release(&m_multiBodyNormalContactConstraints);
  rooms_[kFriction].Release(&m_multiBodyFrictionContactConstraints);
  rooms_[kOther].Release(&m_multiBodyNonContactConstraints);
  rooms_[kJacobians].Release(&m_data.m_jacobians);
  rooms_[kUnitResponses].Release(&m_data.m_deltaVelocitiesUnitImpulse);
  rooms_[kDeltaV].Release(&m_data.m_deltaVelocities);
  rooms_[kR].Release(&m_data.scratch_r);
  rooms_[kV].Release(&m_data.scratch_v);
  rooms_[kM].Release(&m_data.scratch_m);
}

void PreallocatedSolver::Reserve(int contact_points, int other_rows, int max_body_dofs,
                                 int delta_velocities, int max_links) {
  rooms_[kNormal].Reserve(&m_multiBodyNormalContactConstraints, contact_points);
  rooms_[kFriction].Reserve(&m_multiBodyFrictionContactConstraints, 2 * contact_points);
  rooms_[kOther].Reserve(&m_multiBodyNonContactConstraints, other_rows);
  // Every row's Jacobian and unit-impulse response: body A's entries, then body B's.
  const int entries = (3 * contact_points + other_rows) * 2 * max_body_dofs;
  rooms_[kJacobians].Reserve(&m_data.m_jacobians, entries);
  rooms_[kUnitResponses].Reserve(&m_data.m_deltaVelocitiesUnitImpulse, entries);
  rooms_[kDeltaV].Reserve(&m_data.m_deltaVelocities, delta_velocities);
  // btMultiBody's scratch (fillConstraintJacobianMultiDof, calcAccelerationDeltasMultiDof).
  rooms_[kR].Reserve(&m_data.scratch_r, 2 * (max_body_dofs + max_links));
  rooms_[kV].Reserve(&m_data.scratch_v, 4 * max_links + 4);
  rooms_[kM].Reserve(&m_data.scratch_m, max_links + 1);
}

void PreallocatedWorld::ReserveIslands(btCollisionDispatcher* dispatcher,
                                       const btCollisionObject* object, int manifolds) {
  m_solverMultiBodyIslandCallback->m_manifolds.reserve(manifolds);
  std::vector<btPersistentManifold*> empty;
  empty.reserve(static_cast<std::size_t>(manifolds));
  for (int i = 0; i < manifolds; ++i) empty.push_back(dispatcher->getNewManifold(object, object));
  // An island pass that solves nothing: every empty manifold goes into the manager's list.
  struct NoSolve : btSimulationIslandManager::IslandCallback {
    void processIsland(btCollisionObject**, int, btPersistentManifold**, int, int) override {}
  } no_solve;
  getSimulationIslandManager()->buildAndProcessIslands(dispatcher, this, &no_solve);
  // Last made, first released: the dispatcher's list shrinks from its end and the pool's free
  // list is as it was.
  for (auto it = empty.rbegin(); it != empty.rend(); ++it) dispatcher->releaseManifold(*it);
}

}  // namespace ajar::physics::internal
