#include "sim/body/bullet_shared_state.h"

#include <mutex>

namespace vine::sim {

std::unique_ptr<btRigidBody> makeRigidBody(const btRigidBody::btRigidBodyConstructionInfo& info) {
  // The one lock of the simulator: it guards Bullet's own counter, which
  // lives outside every world.
  static std::mutex construction;
  const std::lock_guard<std::mutex> lock(construction);
  return std::make_unique<btRigidBody>(info);
}

btScalar splitPenetrationRowWithoutCount(btSolverBody& body_a, btSolverBody& body_b, const btSolverConstraint& row) {
  btScalar delta = 0.0;
  if (row.m_rhsPenetration != 0.0) {
    // Projected Gauss-Seidel on the push velocities: the impulse change that
    // zeroes the row's residual, J v_push = rhs - cfm * impulse.
    delta = row.m_rhsPenetration - btScalar(row.m_appliedPushImpulse) * row.m_cfm;
    const btScalar vel_a = row.m_contactNormal1.dot(body_a.internalGetPushVelocity()) +
                           row.m_relpos1CrossNormal.dot(body_a.internalGetTurnVelocity());
    const btScalar vel_b = row.m_contactNormal2.dot(body_b.internalGetPushVelocity()) +
                           row.m_relpos2CrossNormal.dot(body_b.internalGetTurnVelocity());
    delta -= vel_a * row.m_jacDiagABInv;
    delta -= vel_b * row.m_jacDiagABInv;
    // A contact only pushes: the accumulated impulse stays at or above the lower limit.
    const btScalar sum = btScalar(row.m_appliedPushImpulse) + delta;
    if (sum < row.m_lowerLimit) {
      delta = row.m_lowerLimit - row.m_appliedPushImpulse;
      row.m_appliedPushImpulse = row.m_lowerLimit;
    } else {
      row.m_appliedPushImpulse = sum;
    }
    body_a.internalApplyPushImpulse(row.m_contactNormal1 * body_a.internalGetInvMass(), row.m_angularComponentA, delta);
    body_b.internalApplyPushImpulse(row.m_contactNormal2 * body_b.internalGetInvMass(), row.m_angularComponentB, delta);
  }
  return delta * (1. / row.m_jacDiagABInv);
}

}  // namespace vine::sim
