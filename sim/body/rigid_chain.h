// RigidChain: the vine body as maximal-coordinate btRigidBody capsules joined by VineJoint constraints.
//
// Why this representation (measured in ecosystem.md 2.2 on this machine with Bullet 3.24; bench_body's
// BM_BareRigidChain repeats the rigid-body half in our binary: 50..500 links on a plane, 0.32..3.6 ms/step):
//  * btMultiBody is exact but each contact row carries a dense Jacobian over all DOFs: a 500-link multibody
//    lying on a plane cost 223 ms per 1 ms step, O(contacts x DOFs) ~ O(N^2) for a vine that lies on the floor
//    along its whole length; and multibody contacts get no split impulse and no CCD.
//  * rigid bodies + point constraints cost 1.7-2.2 ms for the same 500 links, linear in N, and freezing settled
//    links (static bodies, disabled joints) removes them from the solver entirely, so the cost follows the
//    active length. Their weakness under PGS, unconverged (stretching, springy) joints, is removed by
//    WarmStartSolver, which solves all joint rows of the chain exactly as one block-tridiagonal system in O(N)
//    inside every solver iteration: the multibody's exact joints without its dense contact rows. Measured: with
//    PGS joint rows the body diverged at h >= 4 ms; with the block solve it is stable and converged at 10 ms
//    (docs/design/solver.md), so a multibody window was not needed for the larger step.
// Shapes: capsules of radius R and cylinder length l (ends overlap neighbours; pairs of pieces closer than
// collision_skip along the chain are filtered out, farther ones may self-collide). The tip body is a capsule of
// the same size whose distal end is the tip; its proximal part telescopes inside the last link. With a rigid tip
// cap the tip body collides as the cap instead: a capsule of the cap's outer radius and length placed over the tip
// (ChainGeometry::cap_*), with rigid contact (the cap does not squeeze) and Coulomb friction in every direction
// (the everting tip pushes the cap, which slides over the ground: the paper's "inhibited the vine robot's natural
// ability to grow along walls and squeeze through narrow apertures"); its inertia is that of a thin shell of the
// cap's size carrying the whole tip mass.
// Masses (never inflated): link = m' l with m' = evertedMassPerLength; tip body = m' l / 2 (the mean of the tip
// segment s in [0, l] over a spawn cycle) + tip cap; thin-walled tube inertia I_x = m R^2, I_yz = m (R^2/2 + l^2/12).
// Contact compliance (model/squeeze.h): a piece pressed from opposite sides (a hole, a gap) meets its contacts
// through linear springs with the squeeze law's stiffness per unit length at the current body pressure (secant of
// the constant-perimeter law up to the fold limit) times the tube each point stands for (a side: l shared among its
// points; the capless tip's rounded end: R), and their share of critical damping for the piece's mass; a piece
// touched from one side only has rigid contact (rigid_chain.cpp says why), so the body can squeeze into openings narrower than 2R as far
// as its pressure-limited thrust pushes it, and no further. At zero pressure the contact is Bullet's rigid one.
// Friction: links have Coulomb friction in every direction and rolling resistance about their own axis only; the
// capless tip body has no friction along its axis (eversion lays wall down without sliding) and isotropic rolling
// resistance.
// Ownership: owns its bodies, joints and the static base body through unique_ptr; the collision shape is owned by
// the PhysicsWorld, which must outlive the chain.
#pragma once

#include <memory>
#include <vector>

#include "sim/body/chain_backend.h"
#include "sim/body/physics_world.h"
#include "sim/body/vine_joint.h"

namespace vine::sim {

struct ChainGeometry {
  double link_length_m = 0.025;
  double radius_m = 0.025;
  double link_mass_kg = 0.001;
  double tip_mass_kg = 0.0005;
  // Rigid tip cap (archaeology robot): a capsule of this outer radius and overall length around the tip; 0 = none.
  double cap_radius_m = 0.0;
  double cap_length_m = 0.0;
  double cap_offset_m = 0.0;         // cap centre ahead of the tip (distal end of the tip body's cylinder) [m]
  double rolling_friction_m = 0.0;   // resisting torque / normal force when a link rolls on a surface
  Eigen::Vector3d base_position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();  // base +x = growth direction
};

class RigidChain final : public ChainBackend, private ContactModifier {
 public:
  RigidChain(PhysicsWorld& world, const ChainGeometry& geometry);
  ~RigidChain() override;
  RigidChain(const RigidChain&) = delete;
  RigidChain& operator=(const RigidChain&) = delete;

  void build(const BodyState& state) override;
  void clear() override;
  int links() const override { return static_cast<int>(pieces_.size()) - 1; }
  BodyKinematics kinematics(int piece) const override;
  Eigen::Vector3d jointRotation(int joint) const override;
  void commandJoint(int joint, const JointCommand& command) override;
  JointLoad jointLoad(int joint) const override;
  void setGrowthMotor(double speed_mps, double thrust_max_n, double hold_max_n) override;
  double tipExtension() const override;
  double tipThrust() const override;
  void spawnLinkAtTip() override;
  void removeLinkAtTip() override;
  void setFrozen(int piece, bool frozen) override;
  bool frozen(int piece) const override { return pieces_[static_cast<std::size_t>(piece)].frozen; }
  void contacts(std::vector<PieceContact>& out) const override;
  Eigen::Matrix3d jointBasis(int joint) const override;
  // The piece index of a collision object that is a vine piece, -1 for anything else (contact reports).
  static int pieceIndexOf(const btCollisionObject& object);

  // Body gauge pressure [Pa] that sets the pieces' contact stiffness (model::linkContactStiffness for a side,
  // model::tipEndContactStiffness for the tip's end); updates every
  // piece and the contact points already in the world when it changes. setGrowthMotor calls it with the pressure
  // implied by its hold force (VineBody passes hold = p pi R^2 / 2).
  void setBodyPressure(double pressure_pa) override;
  double contactPressure() const override { return contact_pressure_pa_; }
  double contactStiffness() const;  // a piece's side at the current pressure [N/m]; 0 at p <= 0 (rigid contact)

  // Pieces closer than this along the chain never collide with each other.
  int collisionSkip() const { return filter_.skip; }

 private:
  struct Piece {
    std::unique_ptr<btRigidBody> body;
    bool frozen = false;
  };
  struct ChainFilter final : btOverlapFilterCallback {
    int skip = 2;
    bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override;
  };

  std::unique_ptr<btRigidBody> makePiece(const BodyKinematics& k, bool tip, int index);
  void makeJoint(int joint);
  btRigidBody& pieceOrBase(int piece);
  void addBody(btRigidBody& body);
  void updateJointEnabled(int joint);
  bool hasCap() const { return geometry_.cap_radius_m > 0.0; }
  double massOf(bool tip) const;
  btVector3 inertiaOf(bool tip) const;
  void applyContactCompliance(btRigidBody& body, bool tip) const;
  // Before every solve: which points squeeze (see rigid_chain.cpp).
  void beforeSolve(btPersistentManifold** manifolds, int count) override;

  PhysicsWorld& world_;
  ChainGeometry geometry_;
  btCollisionShape* shape_;      // links (and a capless tip); owned by world_
  btCollisionShape* tip_shape_;  // the tip body: shape_, or the cap capsule offset along the tip axis; owned by world_
  std::unique_ptr<btRigidBody> base_;
  std::vector<Piece> pieces_;
  std::vector<std::unique_ptr<VineJoint>> joints_;
  ChainFilter filter_;
  double contact_pressure_pa_ = 0.0;
  std::vector<unsigned char> squeezed_;   // per piece, scratch of updateContactPoints: pressed from opposite sides
  std::vector<btVector3> first_normal_;   // per piece, scratch: its first contact normal this step
};

}  // namespace vine::sim
