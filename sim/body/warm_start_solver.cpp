#include "sim/body/warm_start_solver.h"

#include <algorithm>
#include <cmath>

#include "sim/body/bullet_shared_state.h"
#include "sim/body/vine_joint.h"

namespace vine::sim {

namespace {

// The VineJoint a solver row belongs to, or nullptr.
VineJoint* vineJointOf(const btSolverConstraint& row) {
  auto* c = static_cast<btTypedConstraint*>(row.m_originalContactPoint);
  if (c == nullptr || c->getUserConstraintType() != VineJoint::kUserConstraintType) return nullptr;
  return static_cast<VineJoint*>(c);
}

bool unbounded(const btSolverConstraint& row) {
  return row.m_lowerLimit <= -SIMD_INFINITY && row.m_upperLimit >= SIMD_INFINITY;
}

// The LCP  w = D l - q >= 0, l >= 0, l.w = 0  for a small symmetric positive definite D, by an active-set method:
// solve D_AA l_A = q_A on the set A of rows in contact, drop the most negative l, add the most violated w, repeat.
// Exact (to round-off) when it ends; the motor-chain-contact loop makes D stiff and ill-conditioned (opposing
// contacts, the rigid chain behind the tip), which is why this is not projected Gauss-Seidel. Falls back to
// projected Gauss-Seidel from the last iterate if it cycles.
Eigen::VectorXd solveSmallLcp(const Eigen::MatrixXd& d, const Eigen::VectorXd& q, const Eigen::VectorXd& start) {
  const int m = static_cast<int>(q.size());
  std::vector<char> active(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) active[static_cast<std::size_t>(i)] = start[i] > 0.0 || q[i] > 0.0;
  Eigen::VectorXd l = Eigen::VectorXd::Zero(m);
  const double tol = 1e-12 * (1.0 + q.cwiseAbs().maxCoeff());
  for (int it = 0; it < 4 * m + 4; ++it) {
    std::vector<int> idx;
    for (int i = 0; i < m; ++i) {
      if (active[static_cast<std::size_t>(i)]) idx.push_back(i);
    }
    const int a = static_cast<int>(idx.size());
    l.setZero();
    if (a > 0) {
      Eigen::MatrixXd daa(a, a);
      Eigen::VectorXd qa(a);
      for (int r = 0; r < a; ++r) {
        qa[r] = q[idx[static_cast<std::size_t>(r)]];
        for (int c = 0; c < a; ++c) daa(r, c) = d(idx[static_cast<std::size_t>(r)], idx[static_cast<std::size_t>(c)]);
      }
      const Eigen::VectorXd la = daa.ldlt().solve(qa);
      for (int r = 0; r < a; ++r) l[idx[static_cast<std::size_t>(r)]] = la[r];
    }
    int worst = -1;
    double worst_value = 0.0;
    for (int i = 0; i < m; ++i) {
      if (active[static_cast<std::size_t>(i)] && l[i] < worst_value) {
        worst = i;
        worst_value = l[i];
      }
    }
    if (worst >= 0) {
      active[static_cast<std::size_t>(worst)] = 0;
      continue;
    }
    const Eigen::VectorXd w = d * l - q;
    worst_value = -tol;
    for (int i = 0; i < m; ++i) {
      if (!active[static_cast<std::size_t>(i)] && w[i] < worst_value) {
        worst = i;
        worst_value = w[i];
      }
    }
    if (worst < 0) return l;
    active[static_cast<std::size_t>(worst)] = 1;
  }
  for (int i = 0; i < m; ++i) l[i] = std::max(0.0, l[i]);
  for (int sweep = 0; sweep < 64; ++sweep) {
    for (int i = 0; i < m; ++i) l[i] = std::max(0.0, l[i] + (q[i] - d.row(i).dot(l)) / d(i, i));
  }
  return l;
}

}  // namespace

btScalar WarmStartSolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                                       btPersistentManifold** manifolds, int num_manifolds,
                                                       btTypedConstraint** constraints, int num_constraints,
                                                       const btContactSolverInfo& info, btIDebugDraw* debug) {
  if (modifier_ != nullptr) modifier_->beforeSolve(manifolds, num_manifolds);
  const btScalar r = btSequentialImpulseConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug);
  // Bullet's split-impulse row counts its calls in a global; this one does not (bullet_shared_state.h).
  m_resolveSplitPenetrationImpulse = splitPenetrationRowWithoutCount;
  includeExternalTorqueInFrictionRows();
  // Rows of one constraint are contiguous and in getInfo2 order; count the row index within the constraint.
  const VineJoint* previous = nullptr;
  int row_index = 0;
  for (int i = 0; i < m_tmpSolverNonContactConstraintPool.size(); ++i) {
    btSolverConstraint& row = m_tmpSolverNonContactConstraintPool[i];
    VineJoint* joint = vineJointOf(row);
    row_index = (joint != nullptr && joint == previous) ? row_index + 1 : 0;
    previous = joint;
    if (joint == nullptr) continue;
    const double impulse = std::clamp(
        info.m_warmstartingFactor *
            joint->warmStartImpulse(row_index, row.m_contactNormal1, row.m_relpos1CrossNormal, info.m_timeStep),
        static_cast<double>(row.m_lowerLimit), static_cast<double>(row.m_upperLimit));
    if (impulse == 0.0) continue;
    // Exactly what one PGS row update applies (resolveSingleConstraintRowGeneric), with the whole impulse.
    row.m_appliedImpulse = impulse;
    btSolverBody& a = m_tmpSolverBodyPool[row.m_solverBodyIdA];
    btSolverBody& b = m_tmpSolverBodyPool[row.m_solverBodyIdB];
    a.internalApplyImpulse(row.m_contactNormal1 * a.internalGetInvMass(), row.m_angularComponentA, impulse);
    b.internalApplyImpulse(row.m_contactNormal2 * b.internalGetInvMass(), row.m_angularComponentB, impulse);
  }
  startSampledLap(profiler_);
  buildChainBlock();
  buildTipContacts();
  sampledLap(profiler_, Phase::kChainSolve);
  return r;
}

void WarmStartSolver::includeExternalTorqueInFrictionRows() {
  // Bullet (3.24, setupFrictionConstraint and setupTorsionalFrictionConstraint) targets a friction row's velocity
  // from v + F h / m and w, leaving out the external torque's impulse that its contact and joint rows, and the
  // write-back, include. Every joint law here is applied as a torque, so without this friction would not resist the
  // motion those torques drive within the step (docs/design/steering.md, "Root cause").
  const auto add = [this](btAlignedObjectArray<btSolverConstraint>& pool) {
    for (int i = 0; i < pool.size(); ++i) {
      btSolverConstraint& row = pool[i];
      const btSolverBody& a = m_tmpSolverBodyPool[row.m_solverBodyIdA];
      const btSolverBody& b = m_tmpSolverBodyPool[row.m_solverBodyIdB];
      const btScalar missing = row.m_relpos1CrossNormal.dot(a.m_externalTorqueImpulse) +
                               row.m_relpos2CrossNormal.dot(b.m_externalTorqueImpulse);
      row.m_rhs -= missing * row.m_jacDiagABInv;
    }
  };
  add(m_tmpSolverContactFrictionConstraintPool);
  add(m_tmpSolverContactRollingFrictionConstraintPool);
}

WarmStartSolver::Vector6 WarmStartSolver::bodyVelocity(int body) const {
  const btSolverBody& b = m_tmpSolverBodyPool[body];
  Vector6 v;
  v << b.m_deltaLinearVelocity.x(), b.m_deltaLinearVelocity.y(), b.m_deltaLinearVelocity.z(),
      b.m_deltaAngularVelocity.x(), b.m_deltaAngularVelocity.y(), b.m_deltaAngularVelocity.z();
  return v;
}

void WarmStartSolver::buildChainBlock() {
  // Which pool rows belong to which joint, in chain order (sorting the small records, not the blocks).
  order_.clear();
  const VineJoint* previous = nullptr;
  bool bounded_taken = false;
  for (int i = 0; i < m_tmpSolverNonContactConstraintPool.size(); ++i) {
    const btSolverConstraint& row = m_tmpSolverNonContactConstraintPool[i];
    const VineJoint* joint = vineJointOf(row);
    if (joint == nullptr || joint->getRigidBodyB().isStaticOrKinematicObject()) {
      previous = nullptr;
      continue;
    }
    if (joint != previous) {
      order_.push_back(JointRows{joint->getRigidBodyB().getUserIndex(), {-1, -1, -1, -1, -1, -1}, 0});
    }
    previous = joint;
    // One bounded row (the growth motor) can be clamped exactly in the block; any further one would stay with PGS.
    if (!unbounded(row)) {
      if (bounded_taken) continue;
      bounded_taken = true;
    }
    JointRows& jr = order_.back();
    jr.rows[jr.used++] = i;
  }
  std::stable_sort(order_.begin(), order_.end(),
                   [](const JointRows& x, const JointRows& y) { return x.order_key < y.order_key; });
  block_.resize(order_.size());
  motor_joint_ = -1;
  motor_row_ = -1;
  for (std::size_t i = 0; i < block_.size(); ++i) {
    BlockJoint& bj = block_[i];
    std::copy(std::begin(order_[i].rows), std::end(order_[i].rows), std::begin(bj.rows));
    for (int s = 0; s < 2; ++s) {
      bj.jacobian[s].setZero();
      bj.mobility[s].setZero();
    }
    bj.rhs.setZero();
    bj.compliance.setZero();
    for (int k = 0; k < 6; ++k) {
      if (bj.rows[k] < 0) continue;
      btSolverConstraint& row = m_tmpSolverNonContactConstraintPool[bj.rows[k]];
      bj.body[0] = row.m_solverBodyIdA;
      bj.body[1] = row.m_solverBodyIdB;
      const btVector3* lin[2] = {&row.m_contactNormal1, &row.m_contactNormal2};
      const btVector3* ang[2] = {&row.m_relpos1CrossNormal, &row.m_relpos2CrossNormal};
      const btVector3* ang_mob[2] = {&row.m_angularComponentA, &row.m_angularComponentB};
      for (int s = 0; s < 2; ++s) {
        const btSolverBody& body = m_tmpSolverBodyPool[bj.body[s]];
        // The velocity change PGS applies per unit impulse (btSolverBody::internalApplyImpulse).
        const btVector3 dv = *lin[s] * body.m_invMass * body.m_linearFactor;
        const btVector3 dw = *ang_mob[s] * body.m_angularFactor;
        for (int c = 0; c < 3; ++c) {
          bj.jacobian[s](k, c) = (*lin[s])[c];
          bj.jacobian[s](k, 3 + c) = (*ang[s])[c];
          bj.mobility[s](c, k) = dv[c];
          bj.mobility[s](3 + c, k) = dw[c];
        }
      }
      if (!unbounded(row)) {
        motor_joint_ = static_cast<int>(i);
        motor_row_ = k;
      }
      bj.rhs[k] = row.m_rhs / row.m_jacDiagABInv;
      bj.compliance[k] = row.m_cfm / row.m_jacDiagABInv;
      row.m_overrideNumSolverIterations = 0;  // PGS skips the row; solveChainBlock() owns it
    }
    // D_i = K_ii + C_i (+ 1 on padding rows), L_i = K_{i,i-1} through the bodies the two joints share.
    Matrix6 d = bj.jacobian[0] * bj.mobility[0] + bj.jacobian[1] * bj.mobility[1];
    for (int k = 0; k < 6; ++k) d(k, k) += bj.rows[k] < 0 ? 1.0 : bj.compliance[k];
    if (i > 0) {
      const BlockJoint& prev = block_[i - 1];
      Matrix6 l = Matrix6::Zero();
      for (int s = 0; s < 2; ++s) {
        for (int t = 0; t < 2; ++t) {
          if (bj.body[s] == prev.body[t]) l += bj.jacobian[s] * prev.mobility[t];
        }
      }
      // Block LDL^T: W_i = L_i S_{i-1}^-1, S_i = D_i - W_i L_i^T.
      bj.lower = prev.pivot.solve(l.transpose()).transpose();
      d -= bj.lower * l.transpose();
    }
    bj.pivot.compute(d);
  }
  work_.resize(block_.size());
  if (motor_joint_ >= 0) {
    motor_response_.assign(block_.size(), Vector6::Zero());
    motor_response_[static_cast<std::size_t>(motor_joint_)][motor_row_] = 1.0;
    solveInPlace(motor_response_);
  }
}

void WarmStartSolver::solveInPlace(std::vector<Vector6>& x) const {
  const std::size_t n = block_.size();
  for (std::size_t i = 1; i < n; ++i) x[i] -= block_[i].lower * x[i - 1];
  x[n - 1] = block_[n - 1].pivot.solve(x[n - 1]);
  for (std::size_t i = n - 1; i-- > 0;) x[i] = block_[i].pivot.solve(x[i]) - block_[i + 1].lower.transpose() * x[i + 1];
}

void WarmStartSolver::solveChainBlock() {
  const std::size_t n = block_.size();
  if (n == 0) return;
  // Residual of every block row, (rhs - cfm lambda) / jacDiagABInv - J dv: the PGS row update before clamping.
  for (std::size_t i = 0; i < n; ++i) {
    const BlockJoint& bj = block_[i];
    Vector6 lambda = Vector6::Zero();
    for (int k = 0; k < 6; ++k) {
      if (bj.rows[k] >= 0) lambda[k] = m_tmpSolverNonContactConstraintPool[bj.rows[k]].m_appliedImpulse;
    }
    work_[i] = bj.rhs - bj.compliance.cwiseProduct(lambda) - bj.jacobian[0] * bodyVelocity(bj.body[0]) -
               bj.jacobian[1] * bodyVelocity(bj.body[1]);
  }
  solveInPlace(work_);
  if (motor_joint_ >= 0) {
    // Hold the motor at the bound its unbounded solution crosses: subtract the response to the multiplier mu
    // that makes its increment land there (x - mu K^-1 e_m has x_m = target and satisfies every other row).
    const std::size_t m = static_cast<std::size_t>(motor_joint_);
    const btSolverConstraint& row = m_tmpSolverNonContactConstraintPool[block_[m].rows[motor_row_]];
    const double increment = work_[m][motor_row_];
    const double target =
        std::clamp(row.m_appliedImpulse + increment, static_cast<double>(row.m_lowerLimit),
                   static_cast<double>(row.m_upperLimit)) - row.m_appliedImpulse;
    if (target != increment) {
      const double mu = (increment - target) / motor_response_[m][motor_row_];
      for (std::size_t i = 0; i < n; ++i) work_[i] -= mu * motor_response_[i];
      work_[m][motor_row_] = target;  // exactly at the bound, without round-off
    }
  }
  applyChainImpulse(work_);
}

void WarmStartSolver::applyChainImpulse(const std::vector<Vector6>& dx) {
  for (std::size_t i = 0; i < block_.size(); ++i) {
    const BlockJoint& bj = block_[i];
    for (int k = 0; k < 6; ++k) {
      if (bj.rows[k] >= 0) m_tmpSolverNonContactConstraintPool[bj.rows[k]].m_appliedImpulse += dx[i][k];
    }
    for (int s = 0; s < 2; ++s) {
      btSolverBody& body = m_tmpSolverBodyPool[bj.body[s]];
      const Vector6 dv = bj.mobility[s] * dx[i];
      body.m_deltaLinearVelocity += btVector3(dv[0], dv[1], dv[2]);
      body.m_deltaAngularVelocity += btVector3(dv[3], dv[4], dv[5]);
    }
  }
}

void WarmStartSolver::buildTipContacts() {
  tip_contacts_.clear();
  // The growth motor is a row of the sliding joint, whose body B is the tip; no motor in the block, no tip here.
  if (motor_joint_ < 0) return;
  const BlockJoint& sliding = block_[static_cast<std::size_t>(motor_joint_)];
  const int tip_body = tipBody();
  const btSolverBody& tip = m_tmpSolverBodyPool[tip_body];
  // A bound on the dense problem's size; further rows (never seen with one tip) stay with PGS.
  constexpr int kMaxTipContacts = 16;
  for (int i = 0; i < m_tmpSolverContactConstraintPool.size(); ++i) {
    if (static_cast<int>(tip_contacts_.size()) == kMaxTipContacts) break;
    const btSolverConstraint& row = m_tmpSolverContactConstraintPool[i];
    const bool tip_is_a = row.m_solverBodyIdA == tip_body;
    if (!tip_is_a && row.m_solverBodyIdB != tip_body) continue;
    const btSolverBody& other = m_tmpSolverBodyPool[tip_is_a ? row.m_solverBodyIdB : row.m_solverBodyIdA];
    if (other.m_originalBody != nullptr && !other.m_originalBody->isStaticObject()) continue;
    const btVector3& n = tip_is_a ? row.m_contactNormal1 : row.m_contactNormal2;
    const btVector3& rxn = tip_is_a ? row.m_relpos1CrossNormal : row.m_relpos2CrossNormal;
    const btVector3& ang = tip_is_a ? row.m_angularComponentA : row.m_angularComponentB;
    const btVector3 dv = n * tip.m_invMass * tip.m_linearFactor;  // as btSolverBody::internalApplyImpulse
    const btVector3 dw = ang * tip.m_angularFactor;
    TipContact c;
    c.row = i;
    c.jacobian << n.x(), n.y(), n.z(), rxn.x(), rxn.y(), rxn.z();
    c.mobility << dv.x(), dv.y(), dv.z(), dw.x(), dw.y(), dw.z();
    c.rhs = row.m_rhs / row.m_jacDiagABInv;
    c.compliance = row.m_cfm / row.m_jacDiagABInv;
    tip_contacts_.push_back(c);
  }
  const int m = static_cast<int>(tip_contacts_.size());
  if (m == 0) return;
  // Response of the chain's joint rows to a unit impulse on contact j: the block solve removes the residual
  // -J dv_tip that the tip's velocity change leaves on the sliding joint's rows.
  const std::size_t mj = static_cast<std::size_t>(motor_joint_);
  tip_response_.resize(static_cast<std::size_t>(m));
  delassus_free_.resize(m, m);
  delassus_held_.resize(m, m);
  const Vector6& motor_x = motor_response_[mj];
  for (int j = 0; j < m; ++j) {
    std::vector<Vector6>& x = tip_response_[static_cast<std::size_t>(j)];
    x.assign(block_.size(), Vector6::Zero());
    x[mj] = -(sliding.jacobian[1] * tip_contacts_[static_cast<std::size_t>(j)].mobility);
    solveInPlace(x);
    // Tip velocity per unit impulse with the chain responding, motor free and motor held (x minus the multiple
    // of K^-1 e_motor that keeps the motor's increment at zero).
    const Vector6 free = tip_contacts_[static_cast<std::size_t>(j)].mobility + sliding.mobility[1] * x[mj];
    const double hold = x[mj][motor_row_] / motor_x[motor_row_];
    const Vector6 held = free - hold * (sliding.mobility[1] * motor_x);
    for (int i = 0; i < m; ++i) {
      const Vector6& g = tip_contacts_[static_cast<std::size_t>(i)].jacobian;
      delassus_free_(i, j) = g.dot(free);
      delassus_held_(i, j) = g.dot(held);
    }
  }
  for (int i = 0; i < m; ++i) {
    delassus_free_(i, i) += tip_contacts_[static_cast<std::size_t>(i)].compliance;
    delassus_held_(i, i) += tip_contacts_[static_cast<std::size_t>(i)].compliance;
  }
}

void WarmStartSolver::solveTipContacts() {
  const int m = static_cast<int>(tip_contacts_.size());
  if (m == 0) return;
  const std::size_t mj = static_cast<std::size_t>(motor_joint_);
  const btSolverConstraint& motor = m_tmpSolverNonContactConstraintPool[block_[mj].rows[motor_row_]];
  const Vector6& motor_x = motor_response_[mj];
  Eigen::VectorXd lambda(m);
  for (int i = 0; i < m; ++i) lambda[i] = m_tmpSolverContactConstraintPool[tip_contacts_[static_cast<std::size_t>(i)].row].m_appliedImpulse;
  // q = b + D lambda with b the rows' residual at the current velocities: the LCP in the total impulse.
  const auto lcpRhs = [&](const Eigen::MatrixXd& d) {
    const Vector6 v = bodyVelocity(tipBody());
    Eigen::VectorXd q(m);
    for (int i = 0; i < m; ++i) {
      const TipContact& c = tip_contacts_[static_cast<std::size_t>(i)];
      q[i] = c.rhs - c.compliance * lambda[i] - c.jacobian.dot(v);
    }
    return Eigen::VectorXd(q + d * lambda);
  };
  const auto apply = [&](const Eigen::VectorXd& dl, bool held) {
    tip_dx_.assign(block_.size(), Vector6::Zero());
    btSolverBody& tip = m_tmpSolverBodyPool[tipBody()];
    for (int j = 0; j < m; ++j) {
      if (dl[j] == 0.0) continue;
      const TipContact& c = tip_contacts_[static_cast<std::size_t>(j)];
      m_tmpSolverContactConstraintPool[c.row].m_appliedImpulse += dl[j];
      const Vector6 dv = c.mobility * dl[j];
      tip.m_deltaLinearVelocity += btVector3(dv[0], dv[1], dv[2]);
      tip.m_deltaAngularVelocity += btVector3(dv[3], dv[4], dv[5]);
      const std::vector<Vector6>& x = tip_response_[static_cast<std::size_t>(j)];
      const double hold = held ? x[mj][motor_row_] / motor_x[motor_row_] : 0.0;
      for (std::size_t k = 0; k < block_.size(); ++k) tip_dx_[k] += dl[j] * (x[k] - hold * motor_response_[k]);
    }
    if (held) tip_dx_[mj][motor_row_] = 0.0;  // exactly: the held motor does not move, not even by round-off
    applyChainImpulse(tip_dx_);
  };
  // Motor free: exact if the motor's impulse then stays within its bounds.
  Eigen::VectorXd dl = solveSmallLcp(delassus_free_, lcpRhs(delassus_free_), lambda) - lambda;
  double motor_after = motor.m_appliedImpulse;
  for (int j = 0; j < m; ++j) motor_after += tip_response_[static_cast<std::size_t>(j)][mj][motor_row_] * dl[j];
  const double bound = std::clamp(motor_after, static_cast<double>(motor.m_lowerLimit),
                                  static_cast<double>(motor.m_upperLimit));
  if (bound == motor_after) {
    apply(dl, false);
    return;
  }
  // Otherwise the motor sits at that bound: move it there (the chain following), then solve with it held.
  const double move = (bound - motor.m_appliedImpulse) / motor_x[motor_row_];
  tip_dx_.resize(block_.size());
  for (std::size_t k = 0; k < block_.size(); ++k) tip_dx_[k] = move * motor_response_[k];
  tip_dx_[mj][motor_row_] = bound - motor.m_appliedImpulse;
  applyChainImpulse(tip_dx_);
  dl = solveSmallLcp(delassus_held_, lcpRhs(delassus_held_), lambda) - lambda;
  apply(dl, true);
}

btScalar WarmStartSolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                               btPersistentManifold** manifolds, int num_manifolds,
                                               btTypedConstraint** constraints, int num_constraints,
                                               const btContactSolverInfo& info, btIDebugDraw* debug) {
  sampledLap(profiler_, Phase::kPgsIterations);  // the previous sweep (or the split-impulse pass)
  solveChainBlock();
  solveTipContacts();
  projectFrictionCones();  // the tip's normal impulses just moved: keep its friction inside the new cones
  sampledLap(profiler_, Phase::kChainSolve);
  const btScalar residual = btSequentialImpulseConstraintSolver::solveSingleIteration(
      iteration, bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug);
  projectFrictionCones();
  return residual;
}

void WarmStartSolver::projectFrictionCones() {
  const int contacts = m_tmpSolverContactConstraintPool.size();
  // Two rows per contact, at m_frictionIndex and m_frictionIndex + 1 (btSequentialImpulseConstraintSolver::
  // convertContact with SOLVER_USE_2_FRICTION_DIRECTIONS); any other layout is left to Bullet.
  if (m_tmpSolverContactFrictionConstraintPool.size() != 2 * contacts) return;
  for (int i = 0; i < contacts; ++i) {
    const btSolverConstraint& contact = m_tmpSolverContactConstraintPool[i];
    btSolverConstraint* rows[2] = {&m_tmpSolverContactFrictionConstraintPool[contact.m_frictionIndex],
                                   &m_tmpSolverContactFrictionConstraintPool[contact.m_frictionIndex + 1]};
    // The friction force the pair applies: the rows' directions are unit, or shortened by anisotropic friction.
    const btVector3 force = rows[0]->m_contactNormal1 * rows[0]->m_appliedImpulse +
                            rows[1]->m_contactNormal1 * rows[1]->m_appliedImpulse;
    const double limit = std::max(0.0, static_cast<double>(rows[0]->m_friction * contact.m_appliedImpulse));
    const double magnitude = force.length();
    if (magnitude <= limit) continue;
    const double scale = limit / magnitude;
    for (btSolverConstraint* row : rows) {
      const double delta = (scale - 1.0) * row->m_appliedImpulse;
      row->m_appliedImpulse += delta;
      btSolverBody& a = m_tmpSolverBodyPool[row->m_solverBodyIdA];
      btSolverBody& b = m_tmpSolverBodyPool[row->m_solverBodyIdB];
      a.internalApplyImpulse(row->m_contactNormal1 * a.internalGetInvMass(), row->m_angularComponentA, delta);
      b.internalApplyImpulse(row->m_contactNormal2 * b.internalGetInvMass(), row->m_angularComponentB, delta);
    }
  }
}

btScalar WarmStartSolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int num_bodies,
                                                        const btContactSolverInfo& info) {
  sampledLap(profiler_, Phase::kPgsIterations);  // the last iteration's sweep
  // The iterations end with a PGS sweep, in which each contact row sees only its own piece's mass; on the light
  // squeezed links behind a tip in a hole one sweep moved the joint rows off by 0.1-0.3 m/s (the growth motor's
  // row, at an impulse of 0), and the tip backed out of the hole (docs/design/steering.md). One more chain solve,
  // with the tip's contacts, ends the step with the joints exact for the contacts' last impulses.
  solveChainBlock();
  solveTipContacts();
  sampledLap(profiler_, Phase::kChainSolve);
  const VineJoint* previous = nullptr;
  int row_index = 0;
  for (int i = 0; i < m_tmpSolverNonContactConstraintPool.size(); ++i) {
    const btSolverConstraint& row = m_tmpSolverNonContactConstraintPool[i];
    VineJoint* joint = vineJointOf(row);
    row_index = (joint != nullptr && joint == previous) ? row_index + 1 : 0;
    previous = joint;
    if (joint == nullptr) continue;
    joint->recordRowImpulse(row_index, row.m_contactNormal1, row.m_relpos1CrossNormal, row.m_appliedImpulse,
                            info.m_timeStep);
  }
  return btSequentialImpulseConstraintSolver::solveGroupCacheFriendlyFinish(bodies, num_bodies, info);
}

}  // namespace vine::sim
