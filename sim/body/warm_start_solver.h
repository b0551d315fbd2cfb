// WarmStartSolver: Bullet's sequential-impulse (PGS) solver in which the VineJoint rows of the chain are solved
// exactly, as one block-tridiagonal system (block LDL^T, O(N)), inside every iteration and once more after the last
// one, warm-started from the last step. The normal rows of the tip's contacts with static geometry form one small LCP solved with the whole chain
// responding; friction rows stay with PGS and are projected onto the Coulomb cone
// after every iteration. The fixed point of every row is the one PGS converges to: only convergence changes.
// Why, and the measurements: docs/design/solver.md.
// Units: Bullet's solver units (impulses [N s], velocities [m/s], [rad/s]).
// Only constraints tagged VineJoint::kUserConstraintType are touched; everything else is Bullet's own solver.
// Ownership: none beyond the base class; the joints must outlive the solve (they do: the world owns the step).
#pragma once

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Dense>

#include <btBulletDynamicsCommon.h>

#include "sim/profile/step_profiler.h"

namespace vine::sim {

// Adjusts contact points after collision detection and before they are turned into solver rows (e.g. which of the
// vine's contacts are compliant, rigid_chain.cpp). Called once per solved group with that group's manifolds.
class ContactModifier {
 public:
  virtual ~ContactModifier() = default;
  virtual void beforeSolve(btPersistentManifold** manifolds, int count) = 0;
};

class WarmStartSolver final : public btSequentialImpulseConstraintSolver {
 public:
  void setContactModifier(ContactModifier* modifier) { modifier_ = modifier; }  // not owned; nullptr: none
  // Times the chain solve and the PGS iterations into `profiler` (null: off; not owned).
  void setProfiler(StepProfiler* profiler) { profiler_ = profiler; }

 protected:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                                        int num_manifolds, btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info, btIDebugDraw* debug) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                btPersistentManifold** manifolds, int num_manifolds, btTypedConstraint** constraints,
                                int num_constraints, const btContactSolverInfo& info, btIDebugDraw* debug) override;
  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int num_bodies,
                                         const btContactSolverInfo& info) override;

 private:
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  // The block rows of one joint: indices into the non-contact pool (-1: padding), and its place in the chain.
  struct JointRows {
    int order_key = 0;  // piece index of body B: the position along the chain
    int rows[6] = {-1, -1, -1, -1, -1, -1};
    int used = 0;
  };
  // One joint of the chain block, rows padded to 6 (a padding row has zero Jacobian and unit diagonal).
  struct BlockJoint {
    int rows[6] = {-1, -1, -1, -1, -1, -1};  // as JointRows::rows
    int body[2] = {-1, -1};           // solver body ids of A and B
    Matrix6 jacobian[2];              // rows: J on A / on B as (linear, angular) of the body's velocity
    Matrix6 mobility[2];              // columns: M^-1 J^T on A / on B (velocity change per unit impulse)
    Vector6 rhs;                      // per row: rhs / jacDiagABInv (velocity units)
    Vector6 compliance;               // per row: cfm / jacDiagABInv
    Matrix6 lower;                    // W_i = L_i S_{i-1}^-1 (L_i: coupling of joint i to joint i-1)
    Eigen::LLT<Matrix6> pivot;        // Cholesky factor of the Schur complement S_i
  };
  // Adds the external torques' impulse to the friction rows' target velocity, as Bullet does for its other rows.
  void includeExternalTorqueInFrictionRows();
  void buildChainBlock();
  void solveChainBlock();
  // Tip contacts (docs/design/solver.md): gather the rows and build both Delassus matrices; solve them once.
  void buildTipContacts();
  void solveTipContacts();
  // Scale each contact's two friction rows back onto the Coulomb cone (docs/design/solver.md).
  void projectFrictionCones();
  // Apply joint impulse increments dx (one Vector6 per block joint) to the rows and bodies.
  void applyChainImpulse(const std::vector<Vector6>& dx);
  // x <- K^-1 x with the factorisation of buildChainBlock (x: one Vector6 per block joint).
  void solveInPlace(std::vector<Vector6>& x) const;
  Vector6 bodyVelocity(int body) const;
  // Solver body id of the tip: body B of the sliding joint, which carries the growth motor (motor_joint_ >= 0).
  int tipBody() const { return block_[static_cast<std::size_t>(motor_joint_)].body[1]; }

  std::vector<JointRows> order_;
  std::vector<BlockJoint> block_;  // in chain order; reused between steps
  std::vector<Vector6> work_;      // per block joint: residual, then the impulse increment
  // The growth motor's bounded row inside the block: its block joint and row (-1: none), and K^-1 e_motor, the
  // response of the block to a unit impulse on it, used to clamp it exactly (solveChainBlock).
  int motor_joint_ = -1;
  int motor_row_ = -1;
  std::vector<Vector6> motor_response_;
  // One normal contact row of the tip body with static geometry.
  struct TipContact {
    int row = -1;        // index into the contact pool
    Vector6 jacobian;    // on the tip: (normal, relpos x normal)
    Vector6 mobility;    // velocity change of the tip per unit impulse, chain not responding
    double rhs = 0.0;    // rhs / jacDiagABInv (velocity units)
    double compliance = 0.0;  // cfm / jacDiagABInv
  };
  std::vector<TipContact> tip_contacts_;
  std::vector<std::vector<Vector6>> tip_response_;  // per contact: joint impulse response -K^-1 J dv_tip (motor free)
  Eigen::MatrixXd delassus_free_;                  // (D + C), motor free
  Eigen::MatrixXd delassus_held_;                  // (D + C), motor row held at its bound
  std::vector<Vector6> tip_dx_;                    // scratch: combined joint impulse increment
  ContactModifier* modifier_ = nullptr;            // not owned
  StepProfiler* profiler_ = nullptr;
};

}  // namespace vine::sim
