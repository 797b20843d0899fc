#include "mechanism_joint_limit.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <algorithm>
#include <cmath>

namespace ajar::physics::internal {

MechanismJointLimit::MechanismJointLimit(btMultiBody* body, int link,
                                         const config::MechanismSpec& spec)
    : btMultiBodyJointLimitConstraint(body, link, spec.lower, spec.upper),
      open_stiffness_(spec.rotates()
                          ? kOpenStopStiffness_N_per_m *
                                std::pow(std::max(spec.handle_radius_m(), kMinLeverArm_m), 2)
                          : kOpenStopStiffness_N_per_m) {}

void MechanismJointLimit::createConstraintRows(btMultiBodyConstraintArray& rows,
                                               btMultiBodyJacobianData& data,
                                               const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  const btScalar q = m_bodyA->getJointPos(m_linkA);
  const btScalar qdot = m_bodyA->getJointVel(m_linkA);
  const btScalar dt = info.m_timeStep;
  const btScalar gap[2] = {q - getLowerBound(), getUpperBound() - q};
  const btScalar closing[2] = {-qdot, qdot};  // speed towards each limit
  for (int row = 0; row < 2; ++row) {
    if (gap[row] > kSpeculativeGap && gap[row] > closing[row] * dt) continue;
    btMultiBodySolverConstraint& c = rows.expandNonInitializing();
    c.m_orgConstraint = this;
    c.m_orgDofIndex = row;
    c.m_multiBodyA = m_bodyA;
    c.m_multiBodyB = m_bodyB;
    const btVector3 zero(0, 0, 0);
    const btScalar rel_vel =
        fillMultiBodyConstraint(c, data, jacobianA(row), jacobianB(row), zero, zero, zero, zero, 0,
                                info, 0, m_maxAppliedImpulse);
    c.m_contactNormal1.setZero();
    c.m_contactNormal2.setZero();
    c.m_relpos1CrossNormal.setZero();
    c.m_relpos2CrossNormal.setZero();
    c.m_rhsPenetration = 0;
    // rel_vel > 0 moves away from this limit.
    if (row == 0 || c.m_jacDiagABInv <= 0) {
      // Rigid: approaching no faster than the gap closes in one step; inside the limit, leaving
      // at the ERP's rate.
      const btScalar target = gap[row] >= 0 ? -gap[row] / dt : -gap[row] * info.m_erp / dt;
      c.m_rhs = (target - rel_vel) * c.m_jacDiagABInv;
      continue;
    }
    const btScalar inverse_inertia = 1 / c.m_jacDiagABInv;  // A: fillMultiBodyConstraint's 1 / A
    const btScalar damping = 2 * std::sqrt(open_stiffness_ / inverse_inertia);  // critical
    const btScalar k_dt_plus_c = open_stiffness_ * dt + damping;
    const btScalar gamma = 1 / (dt * k_dt_plus_c);
    const btScalar target = -open_stiffness_ * gap[row] / k_dt_plus_c;
    c.m_jacDiagABInv = 1 / (inverse_inertia + gamma);
    c.m_cfm = gamma * c.m_jacDiagABInv;
    c.m_rhs = (target - rel_vel) * c.m_jacDiagABInv;
  }
}

}  // namespace ajar::physics::internal
