// WarmStartSolver: Bullet's sequential-impulse (PGS) solver in which the VineJoint rows of the chain are solved
// exactly, as one block, inside every iteration, and warm-started from the last step.
//
// Why a direct solve of the joint rows (measured with a scratch driver on the competition robot, l = 2.5 cm,
// 30 iterations): PGS propagates a load about one joint per iteration, and the joints of this chain are very stiff
// for its very light links (1.1 g; bending stiffness 20 N m/rad per joint: a natural period of 0.9 ms), so the
// joint rows were far from converged and the unconverged remainder acted as an explicit force. A 0.5 m cantilever
// under gravity sagged 0.019 m at h = 2 ms against 0.0077 m at 1 ms and grew 0.27 m by itself at 4 ms (the
// sliding joint gave way); with 200 PGS iterations h = 2 ms gave the 1 ms result (0.0078 m). So the large-step
// divergence was non-convergence of the solver, not the joint law or its implicit linearisation.
// The joint rows of a chain form a block-tridiagonal system (joint k shares a body only with joints k-1 and k+1),
// which a block LDL^T factorisation solves in O(N) (Baraff 1996, "Linear-time dynamics using Lagrange
// multipliers"). Here:
//  * setup: the rows of every VineJoint (a fixed joint's three linear rows, the sliding joint's two normal rows
//    and its growth motor, all angular rows) are taken out of PGS, ordered along the chain (by the piece index of
//    body B), and the block-tridiagonal matrix J M^-1 J^T + C (C: each row's compliance, cfm / jacDiagABInv in Bullet's
//    scaling) is factorised once per step;
//  * the growth motor's row (bounded: thrust and hold) is in the block too, clamped exactly: if the unbounded
//    solution takes its impulse out of bounds, it is held at the bound and the others are re-solved, which for a
//    single bounded row of a convex problem is the exact solution (one extra solve per step gives K^-1 e_motor);
//  * every iteration: the residual of those rows, given the velocities reached so far (i.e. the contact
//    impulses found so far), is removed exactly by one block solve, then Bullet's PGS sweeps the remaining rows
//    (contacts, friction). This is block Gauss-Seidel with the whole chain as one block; contacts act over a few
//    links only (a beam on an elastic foundation), so few iterations suffice.
//  * a joint onto a static (frozen) piece B stays with PGS: it closes a loop (its segment is already anchored at
//    its proximal end) and a straight segment held at both ends is axially over-constrained, which makes the
//    block singular (measured: a single woken link between two frozen ones gave a failed factorisation).
// The fixed point of every row (J v + cfm lambda = rhs, bounds) is the one PGS converges to: only convergence
// changes. Stable and converged at h = 10 ms: the 0.5 m cantilever sags 0.00779 m at 10 ms and 0.00773 m at 1 ms.
// Limitation (measured): a tip stalled against a wall is a rigid loop base - chain - motor - contact - wall, and
// block Gauss-Seidel trades only (tip mass x growth speed) of impulse between the motor and the wall contact per
// iteration. At 1 ms that reaches the full thrust within a few steps; at 10 ms and 15 iterations the push of the
// buckling test's stalled tip stayed at 0.28 N of 6.7 N. Scaling the tip contacts' PGS step by the coupled
// diagonal (chain responding) fixed that case but overshot when the tip squeezed into an aperture (contacts on all
// sides), so it was dropped: large steps are not yet valid for stall-and-buckle against walls.
// Warm start: Bullet 3.24 restarts every joint row from zero each step (convertJoint sets m_appliedImpulse = 0).
// Each VineJoint keeps the force / torque its rows carried in the last step (vine_joint.h) and every row starts
// from that value (projected onto the row's current axis, clamped to its bounds), scaled by Bullet's contact
// warm-starting factor m_warmstartingFactor (0.85). The block rows' first exact solve removes any error of that
// start; it matters for the motor row, and it keeps the contacts' starting point consistent with the joint loads.
// Only constraints tagged VineJoint::kUserConstraintType are touched; everything else is Bullet's own solver.
// Ownership: none beyond the base class; the joints must outlive the solve (they do: the world owns the step).
#pragma once

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <btBulletDynamicsCommon.h>

namespace vine::sim {

class WarmStartSolver final : public btSequentialImpulseConstraintSolver {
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
  void buildChainBlock();
  void solveChainBlock();
  // x <- K^-1 x with the factorisation of buildChainBlock (x: one Vector6 per block joint).
  void solveInPlace(std::vector<Vector6>& x) const;
  Vector6 bodyVelocity(int body) const;

  std::vector<JointRows> order_;
  std::vector<BlockJoint> block_;  // in chain order; reused between steps
  std::vector<Vector6> work_;      // per block joint: residual, then the impulse increment
  // The growth motor's bounded row inside the block: its block joint and row (-1: none), and K^-1 e_motor, the
  // response of the block to a unit impulse on it, used to clamp it exactly (solveChainBlock).
  int motor_joint_ = -1;
  int motor_row_ = -1;
  std::vector<Vector6> motor_response_;
};

}  // namespace vine::sim
