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
// Tip contacts: a tip stalled against a wall is a rigid loop base - chain - motor - contact - wall. Left to PGS, the
// tip's contact rows see only the tip body's mass, so block Gauss-Seidel traded only (tip mass x growth speed) of
// impulse between the motor and the wall per iteration (measured: at 10 ms and 15 iterations the buckling test's
// stalled tip pushed 0.28 N of 6.7 N; at 1 ms and 30 iterations a tip against a 4 cm aperture built 9 of the
// 13 N it needs). So the normal rows of the tip's contacts with static geometry are solved as one small coupled
// problem after every chain solve: their Delassus matrix D = G (M^-1 - M^-1 J^T K^-1 J M^-1) G^T is the tip's
// mobility with the whole chain responding through its (exact) joint rows, built once per step from one block
// solve per contact row; each iteration solves the small LCP (D + C) dl = residual, l >= 0, by projected
// Gauss-Seidel on the dense m x m matrix, and applies the contact impulses together with the chain's response
// (so the joints stay satisfied and Bullet's PGS finds those rows converged). The growth motor is bounded: while
// it sits at a bound it does not respond, so a second D with the motor row held (K^-1 minus its rank-one part,
// from K^-1 e_motor) is used then. Contacts of the tip with dynamic bodies, and all friction rows, stay with PGS.
// An earlier attempt that only scaled each tip contact's PGS step by its coupled diagonal overshot with contacts on
// all sides (an aperture): the coupling between the contacts is what the dense D adds.
// Measured (aperture sweep, competition body, 14 kPa, 30 iterations): at 1 and 2 ms a 4 cm hole passes and a
// 3 cm hole stalls the tip with the full 27.5 N thrust (before: 9.5 N and 3.7 N, and 4 cm stalled). Limitation: at
// 5-10 ms the first impact throws the tip back and a 3 cm hole lets it through, so large steps are still not valid
// for a tip against walls; the scenes step at 1 ms (RoboSoft: its pushed cylinders need it) or 2 ms (Chavin).
// Friction cones: Bullet solves each contact's two friction rows (PhysicsWorld asks for two directions; with one,
// a body at rest has friction along one arbitrary direction only and creeps sideways under a steady load, by an
// amount that grows with the step) as a box, each row bounded by mu N, which holds up to sqrt(2) mu N
// diagonally. After every iteration the pair is projected onto the Coulomb cone |f| <= mu N (a scaling of both
// rows, applied to the bodies as impulses), so the floor holds a load up to mu N in every direction.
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
#include <Eigen/Dense>

#include <btBulletDynamicsCommon.h>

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
  // Tip contacts (see above): gather the rows and build both Delassus matrices; solve them once.
  void buildTipContacts();
  void solveTipContacts();
  // Scale each contact's two friction rows back onto the Coulomb cone (see above).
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
};

}  // namespace vine::sim
