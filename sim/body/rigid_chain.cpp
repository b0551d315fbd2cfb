#include "sim/body/rigid_chain.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>

#include "model/squeeze.h"
#include "sim/body/bullet_shared_state.h"

namespace vine::sim {

namespace {

// Marks vine pieces (btCollisionObject user index 2); the user index holds the piece index.
constexpr int kVineTag = 0x56494e45;

// The capless tip's friction along its axis, as a fraction of the Coulomb value: none in principle (eversion lays
// wall down without sliding), but not exactly 0: Bullet scales each friction direction by the anisotropy and then
// normalises the second direction built from the first, which is NaN for a first direction of zero length (a tip
// sliding exactly along its axis). 1e-3 leaves mu N / 1000 along the axis.
constexpr double kTipAxialFrictionScale = 1e-3;

btVector3 toBt(const std::array<double, 3>& a) { return btVector3(a[0], a[1], a[2]); }
std::array<double, 3> fromBt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btTransform poseOf(const BodyKinematics& k) {
  const auto& q = k.orientation_xyzw;
  return btTransform(btQuaternion(q[0], q[1], q[2], q[3]), toBt(k.position_m));
}

}  // namespace

bool RigidChain::ChainFilter::needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const {
  const bool collides = (p0->m_collisionFilterGroup & p1->m_collisionFilterMask) != 0 &&
                        (p1->m_collisionFilterGroup & p0->m_collisionFilterMask) != 0;
  if (!collides) return false;
  const auto* o0 = static_cast<const btCollisionObject*>(p0->m_clientObject);
  const auto* o1 = static_cast<const btCollisionObject*>(p1->m_clientObject);
  if (o0->getUserIndex2() == kVineTag && o1->getUserIndex2() == kVineTag) {
    return std::abs(o0->getUserIndex() - o1->getUserIndex()) > skip;
  }
  return true;
}

RigidChain::RigidChain(PhysicsWorld& world, const ChainGeometry& geometry)
    : world_(world),
      geometry_(geometry),
      shape_(world.ownShape(std::make_unique<btCapsuleShapeX>(geometry.radius_m, geometry.link_length_m))),
      tip_shape_(shape_) {
  if (hasCap()) {
    // The tip body's centre is l / 2 behind the tip; the cap's centre is cap_offset ahead of it.
    auto cap = std::make_unique<btCompoundShape>(false, 1);
    btCollisionShape* capsule = world.ownShape(std::make_unique<btCapsuleShapeX>(
        geometry.cap_radius_m, std::max(0.0, geometry.cap_length_m - 2.0 * geometry.cap_radius_m)));
    btTransform at = btTransform::getIdentity();
    at.setOrigin(btVector3(0.5 * geometry.link_length_m + geometry.cap_offset_m, 0.0, 0.0));
    cap->addChildShape(at, capsule);
    tip_shape_ = world.ownShape(std::move(cap));
  }
  // Straight chain: pieces i and i+k are (k-1) l apart end to end, and touch while that is < 2R. The tip body
  // reaches back up to one more l inside the last link, hence the +2.
  filter_.skip = static_cast<int>(std::ceil(2.0 * geometry.radius_m / geometry.link_length_m)) + 2;
  world_.setOverlapFilter(&filter_);
  world_.setContactModifier(this);
  const Eigen::Quaterniond& q = geometry.base_orientation;
  const Eigen::Vector3d& p = geometry.base_position_m;
  btRigidBody::btRigidBodyConstructionInfo ci(0.0, nullptr, nullptr, btVector3(0, 0, 0));
  ci.m_startWorldTransform = btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), btVector3(p.x(), p.y(), p.z()));
  base_ = makeRigidBody(ci);
}

RigidChain::~RigidChain() {
  clear();
  world_.setOverlapFilter(nullptr);
  world_.setContactModifier(nullptr);
}

double RigidChain::massOf(bool tip) const { return tip ? geometry_.tip_mass_kg : geometry_.link_mass_kg; }

btVector3 RigidChain::inertiaOf(bool tip) const {
  const double m = massOf(tip);
  const bool cap = tip && hasCap();
  const double r2 = cap ? geometry_.cap_radius_m * geometry_.cap_radius_m : geometry_.radius_m * geometry_.radius_m;
  const double l = cap ? geometry_.cap_length_m : geometry_.link_length_m;
  const double transverse = m * (0.5 * r2 + l * l / 12.0);
  return btVector3(m * r2, transverse, transverse);
}

std::unique_ptr<btRigidBody> RigidChain::makePiece(const BodyKinematics& k, bool tip, int index) {
  btRigidBody::btRigidBodyConstructionInfo ci(massOf(tip), nullptr, tip ? tip_shape_ : shape_, inertiaOf(tip));
  ci.m_startWorldTransform = poseOf(k);
  ci.m_friction = 1.0;  // the environment's coefficient is the pair coefficient (Bullet multiplies them)
  ci.m_rollingFriction = geometry_.rolling_friction_m;
  ci.m_restitution = 0.0;
  auto body = makeRigidBody(ci);
  body->setLinearVelocity(toBt(k.linear_velocity_mps));
  body->setAngularVelocity(toBt(k.angular_velocity_radps));
  body->setInterpolationLinearVelocity(body->getLinearVelocity());
  body->setInterpolationAngularVelocity(body->getAngularVelocity());
  // A capped tip keeps Bullet's isotropic friction and rolling resistance: the rigid cap slides over the ground.
  if (tip && !hasCap()) {
    // The tip body's axial motion is eversion, not sliding: new wall is laid onto the environment at rest, so the
    // tip gets no Coulomb friction along its axis (a tip squeezed in a hole would otherwise be held by mu x the
    // squeeze force, which the real everting tip does not feel); lateral friction stays. Bullet keeps one
    // anisotropy vector per object, so the tip's rolling resistance (tiny: the tip body is light) is isotropic.
    body->setAnisotropicFriction(btVector3(kTipAxialFrictionScale, 1, 1), btCollisionObject::CF_ANISOTROPIC_FRICTION);
  } else if (!tip) {
    // Rolling resistance only about the tube's own axis (a link rolling sideways); rolling about the transverse
    // axes would fight the bending joints.
    body->setAnisotropicFriction(btVector3(1, 0, 0), btCollisionObject::CF_ANISOTROPIC_ROLLING_FRICTION);
  }
  body->forceActivationState(DISABLE_DEACTIVATION);
  applyContactCompliance(*body, tip);
  body->setUserIndex(index);
  body->setUserIndex2(kVineTag);
  return body;
}

int RigidChain::pieceIndexOf(const btCollisionObject& object) {
  return object.getUserIndex2() == kVineTag ? object.getUserIndex() : -1;
}

double RigidChain::contactStiffness() const {
  if (contact_pressure_pa_ <= 0.0) return 0.0;
  return model::linkContactStiffness(contact_pressure_pa_, geometry_.radius_m, geometry_.link_length_m);
}

void RigidChain::applyContactCompliance(btRigidBody& body, bool tip) const {
  const double k = contactStiffness();
  if (k <= 0.0 || (tip && hasCap())) return;  // the rigid cap does not squeeze
  // Critical damping of the piece's mass on the contact spring: the squeezed membrane does not ring.
  body.setContactStiffnessAndDamping(k, 2.0 * std::sqrt(k * massOf(tip)));
}

void RigidChain::setBodyPressure(double pressure_pa) {
  // The pieces' own stiffness only seeds the contact points Bullet creates (btManifoldResult combines the two
  // objects' values then); it is refreshed when the pressure has moved by 0.5 % (or 5 Pa near zero), or goes to or
  // from zero. The points' values are set every step below.
  const double band = std::max(5.0, 0.005 * std::abs(contact_pressure_pa_));
  const bool crosses_zero = (pressure_pa > 0.0) != (contact_pressure_pa_ > 0.0);
  if (crosses_zero || std::abs(pressure_pa - contact_pressure_pa_) > band) {
    contact_pressure_pa_ = pressure_pa;
    for (std::size_t i = 0; i < pieces_.size(); ++i) {
      btRigidBody& b = *pieces_[i].body;
      if (contactStiffness() > 0.0) {
        applyContactCompliance(b, i + 1 == pieces_.size());
      } else {
        b.setCollisionFlags(b.getCollisionFlags() & ~btCollisionObject::CF_HAS_CONTACT_STIFFNESS_DAMPING);
      }
    }
  }
}

// Which contacts squeeze: a piece pressed from (roughly) opposite sides, in a hole or a gap, deforms as the
// constant-perimeter section of model/squeeze.h, whose linear law is the pieces' stiffness. A piece touched from one
// side only (resting on a floor, leaning on a wall) indents as a one-sided membrane contact, F = P l w(delta) with
// contact width w = 2 sqrt(2 R delta - delta^2) (notes 3.5), whose secant grows without bound at small depth: it is
// effectively rigid, and such points get Bullet's rigid contact. Keeping the linear spring there gave a 1 g link on a
// floor a 4 ms natural period, and at steps of 2-5 ms a body steered on the floor slid 1.8x as far as at 1 ms
// (its normal impulse, and so its friction, fell short), against 1.0x with rigid one-sided contacts (measured).
// Opposite sides: two contact normals of the piece, projected onto its cross-section (a squeeze presses the section
// from the sides; a tip entering a hole meets the edges with normals that point mostly backwards), more than 120
// degrees apart. A point already pressed in deeper
// than a rigid contact ever gets (its depth recovers to ~0 within a step) stays compliant until it comes out:
// switching a squeezed point to rigid when the piece loses its opposite contact would push it out in one step
// (at 1 ms, 5 mm of depth is 1 m/s), which shook the whole body in the RoboSoft aperture (measured).
void RigidChain::beforeSolve(btPersistentManifold** manifolds, int count) {
  if (contact_pressure_pa_ <= 0.0) return;
  constexpr double kOppositeCos = -0.5;
  constexpr double kSqueezedDepthM = 2e-4;
  constexpr double kMinLateral = 0.1;
  const auto vineOf = [](const btPersistentManifold* pm) -> const btCollisionObject* {
    if (pm->getBody0()->getUserIndex2() == kVineTag) return pm->getBody0();
    if (pm->getBody1()->getUserIndex2() == kVineTag) return pm->getBody1();
    return nullptr;
  };
  // Pass 1: per piece, the normals (toward the piece) of its contacts with anything that is not the vine.
  squeezed_.assign(pieces_.size(), 0);
  first_normal_.assign(pieces_.size(), btVector3(0, 0, 0));
  for (int m = 0; m < count; ++m) {
    const btPersistentManifold* pm = manifolds[m];
    const btCollisionObject* vine = vineOf(pm);
    if (vine == nullptr || pm->getBody0()->getUserIndex2() == pm->getBody1()->getUserIndex2()) continue;
    const std::size_t i = static_cast<std::size_t>(vine->getUserIndex());
    if (i >= pieces_.size()) continue;
    const double sign = vine == pm->getBody0() ? 1.0 : -1.0;  // m_normalWorldOnB points from body 1 to body 0
    const btVector3 axis = vine->getWorldTransform().getBasis().getColumn(0);
    for (int c = 0; c < pm->getNumContacts(); ++c) {
      const btVector3 normal = sign * pm->getContactPoint(c).m_normalWorldOnB;
      btVector3 n = normal - axis * normal.dot(axis);
      if (n.length() < kMinLateral) continue;  // a head-on contact does not squeeze the section
      n.normalize();
      if (first_normal_[i].isZero()) {
        first_normal_[i] = n;
      } else if (n.dot(first_normal_[i]) < kOppositeCos) {
        squeezed_[i] = 1;
      }
    }
  }
  // Pass 2: squeezed pieces' points get the squeeze law's spring, the others are rigid. A point carries the
  // per-length stiffness times the tube it stands for (model/squeeze.h), so the squeeze does not depend on the
  // link length: a piece's side stands for its l, shared among its compliant points in the manifold; the capless
  // tip's hemispherical end stands for R, shared among its points on the end. Each point gets its share of the
  // critical damping of the piece's mass on that stiffness.
  const double k_side = contactStiffness();
  const double k_end = model::tipEndContactStiffness(contact_pressure_pa_, geometry_.radius_m);
  const std::size_t tip = pieces_.size() - 1;
  for (int m = 0; m < count; ++m) {
    btPersistentManifold* pm = manifolds[m];
    const btCollisionObject* vine = vineOf(pm);
    if (vine == nullptr) continue;
    const std::size_t i = static_cast<std::size_t>(vine->getUserIndex());
    const bool squeezable = i < pieces_.size() &&
                            (vine->getCollisionFlags() & btCollisionObject::CF_HAS_CONTACT_STIFFNESS_DAMPING) != 0;
    std::array<bool, MANIFOLD_CACHE_SIZE> compliant{};
    std::array<bool, MANIFOLD_CACHE_SIZE> on_end{};
    int n_side = 0;
    int n_end = 0;
    for (int c = 0; c < pm->getNumContacts(); ++c) {
      btManifoldPoint& cp = pm->getContactPoint(c);
      compliant[c] = squeezable && (squeezed_[i] != 0 || -cp.getDistance() > kSqueezedDepthM);
      if (!compliant[c]) {
        cp.m_contactPointFlags &= ~BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
        continue;
      }
      const btVector3& local = vine == pm->getBody0() ? cp.m_localPointA : cp.m_localPointB;
      on_end[c] = i == tip && local.x() > 0.5 * geometry_.link_length_m;
      // The tube is shared among the points that touch; a cached point still apart takes a whole share.
      if (cp.getDistance() <= 0.0) ++(on_end[c] ? n_end : n_side);
    }
    for (int c = 0; c < pm->getNumContacts(); ++c) {
      if (!compliant[c]) continue;
      btManifoldPoint& cp = pm->getContactPoint(c);
      const double whole = on_end[c] ? k_end : k_side;
      const double share = 1.0 / std::max(1, on_end[c] ? n_end : n_side);
      cp.m_combinedContactStiffness1 = whole * share;
      cp.m_combinedContactDamping1 = 2.0 * std::sqrt(whole * massOf(i == tip)) * share;
      cp.m_contactPointFlags |= BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
    }
  }
}

btRigidBody& RigidChain::pieceOrBase(int piece) {
  return piece < 0 ? *base_ : *pieces_[static_cast<std::size_t>(piece)].body;
}

void RigidChain::addBody(btRigidBody& body) { world_.world().addRigidBody(&body); }

void RigidChain::makeJoint(int joint) {
  const bool sliding = joint == links();
  btTransform frame_a;
  frame_a.setIdentity();
  if (joint > 0) frame_a.setOrigin(btVector3(0.5 * geometry_.link_length_m, 0, 0));
  auto j = std::make_unique<VineJoint>(pieceOrBase(joint - 1), pieceOrBase(joint), frame_a,
                                       geometry_.link_length_m, sliding);
  world_.world().addConstraint(j.get(), true);
  const std::size_t idx = static_cast<std::size_t>(joint);
  if (joints_.size() <= idx) joints_.resize(idx + 1);
  joints_[idx] = std::move(j);
  updateJointEnabled(joint);
}

void RigidChain::updateJointEnabled(int joint) {
  const bool a_static = joint == 0 || pieces_[static_cast<std::size_t>(joint - 1)].frozen;
  const bool b_static = pieces_[static_cast<std::size_t>(joint)].frozen;
  VineJoint& j = *joints_[static_cast<std::size_t>(joint)];
  const bool enabled = !(a_static && b_static);
  // A disabled joint has no rows and carries nothing; it restarts cold when re-enabled.
  if (!enabled) j.setCarried(btVector3(0, 0, 0), btVector3(0, 0, 0));
  j.setEnabled(enabled);
}

void RigidChain::build(const BodyState& state) {
  clear();
  contact_pressure_pa_ = state.contact_pressure_pa;
  const int n = static_cast<int>(state.pieces.size());
  for (int i = 0; i < n; ++i) {
    const PieceState& ps = state.pieces[static_cast<std::size_t>(i)];
    pieces_.push_back(Piece{makePiece(ps.kinematics, i == n - 1, i), false});
  }
  for (Piece& p : pieces_) addBody(*p.body);
  for (int j = 0; j < n; ++j) makeJoint(j);
  for (int i = 0; i < n; ++i) {
    if (state.pieces[static_cast<std::size_t>(i)].frozen) setFrozen(i, true);
  }
  for (int j = 0; j < n; ++j) {
    const PieceState& ps = state.pieces[static_cast<std::size_t>(j)];
    joints_[static_cast<std::size_t>(j)]->setCarried(toBt(ps.joint_force_n), toBt(ps.joint_torque_nm));
  }
}

void RigidChain::clear() {
  for (auto it = joints_.rbegin(); it != joints_.rend(); ++it) world_.world().removeConstraint(it->get());
  joints_.clear();
  for (auto it = pieces_.rbegin(); it != pieces_.rend(); ++it) world_.world().removeRigidBody(it->body.get());
  pieces_.clear();
}

BodyKinematics RigidChain::kinematics(int piece) const {
  const btRigidBody& b = *pieces_[static_cast<std::size_t>(piece)].body;
  BodyKinematics k;
  const btTransform& t = b.getCenterOfMassTransform();
  k.position_m = fromBt(t.getOrigin());
  const btQuaternion q = t.getRotation();
  k.orientation_xyzw = {q.x(), q.y(), q.z(), q.w()};
  k.linear_velocity_mps = fromBt(b.getLinearVelocity());
  k.angular_velocity_radps = fromBt(b.getAngularVelocity());
  return k;
}

Eigen::Vector3d RigidChain::jointRotation(int joint) const {
  const btVector3 r = joints_[static_cast<std::size_t>(joint)]->rotationVector();
  return Eigen::Vector3d(r.x(), r.y(), r.z());
}

void RigidChain::commandJoint(int joint, const JointCommand& c) {
  VineJoint& j = *joints_[static_cast<std::size_t>(joint)];
  if (!j.isEnabled()) return;
  j.setDrive(JointDrive{c.bend_stiffness_impl_nm_per_rad, c.twist_stiffness_impl_nm_per_rad,
                        c.bend_damping_nms_per_rad, c.twist_damping_nms_per_rad});
  const btVector3 local(c.torque_local_nm.x(), c.torque_local_nm.y(), c.torque_local_nm.z());
  const btVector3 world_torque = j.midBasisWorld() * local;
  btRigidBody& b = pieceOrBase(joint);
  btRigidBody& a = pieceOrBase(joint - 1);
  if (!b.isStaticOrKinematicObject()) b.applyTorque(world_torque);
  if (!a.isStaticOrKinematicObject()) a.applyTorque(-world_torque);
}

JointLoad RigidChain::jointLoad(int joint) const {
  const VineJoint& j = *joints_[static_cast<std::size_t>(joint)];
  JointLoad load;
  load.force_n = Eigen::Vector3d(j.carriedForce().x(), j.carriedForce().y(), j.carriedForce().z());
  load.torque_nm = Eigen::Vector3d(j.carriedTorque().x(), j.carriedTorque().y(), j.carriedTorque().z());
  return load;
}

void RigidChain::setGrowthMotor(double speed_mps, double thrust_max_n, double hold_max_n) {
  joints_.back()->setGrowthMotor(speed_mps, thrust_max_n, hold_max_n);
}

double RigidChain::tipExtension() const { return joints_.back()->extension(); }

double RigidChain::tipThrust() const { return joints_.back()->lastThrust(); }

void RigidChain::spawnLinkAtTip() {
  const int n = links();
  btRigidBody& tip = *pieces_.back().body;
  const btVector3 pivot = joints_.back()->jointFrameWorld().getOrigin();
  const btMatrix3x3& basis = tip.getCenterOfMassTransform().getBasis();
  // The new link covers [pivot, pivot + l] along the tip axis and is born at rest: everted wall does not move.
  BodyKinematics k;
  const btVector3 centre = pivot + basis.getColumn(0) * (0.5 * geometry_.link_length_m);
  k.position_m = fromBt(centre);
  btQuaternion q;
  basis.getRotation(q);
  k.orientation_xyzw = {q.x(), q.y(), q.z(), q.w()};
  // Both new joints start from the load the old sliding joint carried: the new link sits where the tip segment
  // was and passes on the same force.
  const btVector3 force = joints_.back()->carriedForce();
  const btVector3 torque = joints_.back()->carriedTorque();
  world_.world().removeConstraint(joints_.back().get());
  joints_.pop_back();
  tip.setUserIndex(n + 1);  // before the new body enters the broadphase, so the filter sees final indices
  pieces_.insert(pieces_.end() - 1, Piece{makePiece(k, false, n), false});
  addBody(*pieces_[static_cast<std::size_t>(n)].body);
  makeJoint(n);
  makeJoint(n + 1);
  joints_[static_cast<std::size_t>(n)]->setCarried(force, torque);
  joints_[static_cast<std::size_t>(n + 1)]->setCarried(force, torque);
}

void RigidChain::removeLinkAtTip() {
  const int n = links();
  if (n < 1) throw std::logic_error("RigidChain::removeLinkAtTip: no full link left");
  btRigidBody& link = *pieces_[static_cast<std::size_t>(n - 1)].body;
  btRigidBody& tip = *pieces_.back().body;
  // The inverted link's wall runs into the tail, so the tip body takes the link's place: its pose and motion, moved
  // along the axis by the extension it had left (<= 0 when the bookkeeping removes a link). The new sliding joint at
  // the link's proximal end then measures extension l + s, as model::GrowthKinematics books it. Only the tip's
  // residual bend against the link (the tip joint's angle, ~kappa l) is discarded.
  const double s = joints_.back()->extension();
  btTransform pose = link.getCenterOfMassTransform();
  pose.setOrigin(pose.getOrigin() + pose.getBasis().getColumn(0) * s);
  tip.setCenterOfMassTransform(pose);
  tip.setInterpolationWorldTransform(pose);
  tip.setLinearVelocity(link.getLinearVelocity());
  tip.setAngularVelocity(link.getAngularVelocity());
  tip.setInterpolationLinearVelocity(link.getLinearVelocity());
  tip.setInterpolationAngularVelocity(link.getAngularVelocity());
  const btVector3 force = joints_.back()->carriedForce();
  const btVector3 torque = joints_.back()->carriedTorque();
  for (int j : {n, n - 1}) world_.world().removeConstraint(joints_[static_cast<std::size_t>(j)].get());
  joints_.resize(static_cast<std::size_t>(n - 1));
  world_.world().removeRigidBody(&link);
  pieces_.erase(pieces_.end() - 2);
  // Re-enter the broadphase with the tip's new index, so the chain filter drops its pairs with what is now its
  // neighbour (pair filtering happens only when a pair is made).
  world_.world().removeRigidBody(&tip);
  tip.setUserIndex(n - 1);
  addBody(tip);
  makeJoint(n - 1);
  joints_.back()->setCarried(force, torque);
}

void RigidChain::setFrozen(int piece, bool frozen) {
  Piece& p = pieces_[static_cast<std::size_t>(piece)];
  if (p.frozen == frozen) return;
  btRigidBody& b = *p.body;
  world_.world().removeRigidBody(&b);
  const bool tip = piece == links();
  if (frozen) {
    b.setMassProps(0.0, btVector3(0, 0, 0));
    b.setCollisionFlags(b.getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
  } else {
    b.setMassProps(massOf(tip), inertiaOf(tip));
    b.setCollisionFlags(b.getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT);
  }
  b.setLinearVelocity(btVector3(0, 0, 0));
  b.setAngularVelocity(btVector3(0, 0, 0));
  b.setInterpolationLinearVelocity(btVector3(0, 0, 0));
  b.setInterpolationAngularVelocity(btVector3(0, 0, 0));
  b.updateInertiaTensor();
  // A frozen piece is static and asleep: Bullet then skips its AABB update and its pairs with other static or
  // sleeping objects (the ground, frozen neighbours); active links still collide with it.
  b.forceActivationState(frozen ? ISLAND_SLEEPING : DISABLE_DEACTIVATION);
  p.frozen = frozen;
  addBody(b);
  updateJointEnabled(piece);
  if (piece + 1 < static_cast<int>(pieces_.size())) updateJointEnabled(piece + 1);
}

void RigidChain::contacts(std::vector<PieceContact>& out) const {
  const std::size_t n = pieces_.size();
  out.assign(n, PieceContact{});
  btDispatcher& d = *world_.world().getDispatcher();
  const double h = world_.world().getSolverInfo().m_timeStep;
  const int manifolds = d.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    if (pm->getNumContacts() == 0) continue;
    const btCollisionObject* objs[2] = {pm->getBody0(), pm->getBody1()};
    for (int s = 0; s < 2; ++s) {
      const btCollisionObject* self = objs[s];
      const btCollisionObject* other = objs[1 - s];
      if (self->getUserIndex2() != kVineTag || other->getUserIndex2() == kVineTag) continue;
      const std::size_t i = static_cast<std::size_t>(self->getUserIndex());
      if (i >= n) continue;
      PieceContact& c = out[i];
      if (!other->isStaticObject()) {
        c.dynamic_contact = true;
        continue;
      }
      c.static_contact = true;
      const double sign = s == 0 ? 1.0 : -1.0;  // m_normalWorldOnB points from body 1 to body 0
      for (int k = 0; k < pm->getNumContacts(); ++k) {
        const btManifoldPoint& cp = pm->getContactPoint(k);
        const double force = std::max(0.0, static_cast<double>(cp.getAppliedImpulse())) / h;
        c.hold_force_n += cp.m_combinedFriction * force;
        const btVector3 nv = sign * force * cp.m_normalWorldOnB;
        c.normal += Eigen::Vector3d(nv.x(), nv.y(), nv.z());
      }
    }
  }
  for (PieceContact& c : out) {
    if (c.normal.norm() > 0.0) c.normal.normalize();
  }
}

Eigen::Matrix3d RigidChain::jointBasis(int joint) const {
  const btMatrix3x3 b = joints_[static_cast<std::size_t>(joint)]->midBasisWorld();
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m(r, c) = b[r][c];
  }
  return m;
}

}  // namespace vine::sim
