#include "mechanism_joint_limit.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <algorithm>
#include <cmath>

namespace ajar::physics::internal {

namespace {

double JointStiffness(const config::MechanismSpec& spec) {
  return spec.rotates() ? MechanismJointLimit::kStopStiffness_N_per_m *
                              std::pow(std::max(spec.handle_radius_m(),
                                                MechanismJointLimit::kMinLeverArm_m),
                                       2)
                        : MechanismJointLimit::kStopStiffness_N_per_m;
}

// Where a stop's unloaded surface lies so that the load pressing the mechanism into it at q = 0
// compresses its spring exactly to q = 0.
double Surface(double bound, double load_into_stop, double stiffness) {
  return bound == 0 && load_into_stop > 0 ? load_into_stop / stiffness : bound;
}

}  // namespace

MechanismJointLimit::MechanismJointLimit(btMultiBody* body, int link,
                                         const config::MechanismSpec& spec, double load_at_zero)
    : btMultiBodyJointLimitConstraint(
          body, link, Surface(spec.lower, -load_at_zero, JointStiffness(spec)),
          -Surface(-spec.upper, load_at_zero, JointStiffness(spec))),
      stiffness_(JointStiffness(spec)) {}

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
    if (c.m_jacDiagABInv <= 0) {
      // No inertia to damp (a degenerate row): rigid, approaching no faster than the gap closes
      // in one step; inside the limit, leaving at the ERP's rate.
      const btScalar target = gap[row] >= 0 ? -gap[row] / dt : -gap[row] * info.m_erp / dt;
      c.m_rhs = (target - rel_vel) * c.m_jacDiagABInv;
      continue;
    }
    const btScalar inverse_inertia = 1 / c.m_jacDiagABInv;  // A: fillMultiBodyConstraint's 1 / A
    const btScalar damping = 2 * kStopDampingRatio * std::sqrt(stiffness_ / inverse_inertia);
    const btScalar k_dt_plus_c = stiffness_ * dt + damping;
    const btScalar gamma = 1 / (dt * k_dt_plus_c);
    const btScalar target = -stiffness_ * gap[row] / k_dt_plus_c;
    c.m_jacDiagABInv = 1 / (inverse_inertia + gamma);
    c.m_cfm = gamma * c.m_jacDiagABInv;
    c.m_rhs = (target - rel_vel) * c.m_jacDiagABInv;
  }
}

}  // namespace ajar::physics::internal
