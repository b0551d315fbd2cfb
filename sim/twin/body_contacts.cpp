#include "sim/twin/body_contacts.h"

#include <algorithm>

#include "sim/body/physics_world.h"
#include "sim/body/rigid_chain.h"
#include "sim/body/vine_sim.h"

namespace vine::sim {
namespace {

Eigen::Vector3d eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

std::vector<BodyContact> bodyContacts(VineSim& body, double h_s) {
  PhysicsWorld& world = body.physicsWorld();
  const std::vector<btRigidBody*>& dynamic = world.dynamicBodies();
  const auto dynamicIndex = [&](const btCollisionObject* o) {
    const auto it = std::find(dynamic.begin(), dynamic.end(), o);
    return it == dynamic.end() ? -1 : static_cast<int>(it - dynamic.begin());
  };
  std::vector<BodyContact> out;
  btDispatcher& d = world.dispatcher();
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    const int piece0 = RigidChain::pieceIndexOf(*pm->getBody0());
    const int piece1 = RigidChain::pieceIndexOf(*pm->getBody1());
    if (piece0 < 0 && piece1 < 0) continue;
    // The vine piece is "A" of the report: body 0 unless only body 1 is a piece, or both are and 1 is lower.
    const bool vine_is_0 = piece0 >= 0 && (piece1 < 0 || piece0 <= piece1);
    const double sign = vine_is_0 ? 1.0 : -1.0;  // Bullet's normal on B points toward A
    const btCollisionObject* other = vine_is_0 ? pm->getBody1() : pm->getBody0();
    for (int c = 0; c < pm->getNumContacts(); ++c) {
      const btManifoldPoint& p = pm->getContactPoint(c);
      BodyContact k;
      k.piece = vine_is_0 ? piece0 : piece1;
      k.other_piece = vine_is_0 ? piece1 : piece0;
      k.other_dynamic = k.other_piece < 0 ? dynamicIndex(other) : -1;
      k.point_m = eigen(vine_is_0 ? p.getPositionWorldOnA() : p.getPositionWorldOnB());
      k.normal = sign * eigen(p.m_normalWorldOnB);
      k.normal_force_n = p.getAppliedImpulse() / h_s;
      // The solver applies the friction impulses along the lateral directions to body 0.
      const Eigen::Vector3d friction = (p.m_appliedImpulseLateral1 * eigen(p.m_lateralFrictionDir1) +
                                        p.m_appliedImpulseLateral2 * eigen(p.m_lateralFrictionDir2)) / h_s;
      k.force_n = k.normal_force_n * k.normal + sign * friction;
      k.depth_m = std::max(0.0, -p.getDistance());
      out.push_back(k);
    }
  }
  return out;
}

}  // namespace vine::sim
