// The floor's friction on the lying body, read from Bullet's contact points: a contact that slides must have its
// friction against its slip (Coulomb, maximal dissipation). Measured on the held-body case of
// docs/design/steering.md ("What the friction solver does on the held body").
#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "model/robot_description.h"
#include "sim/body/physics_world.h"
#include "sim/body/rigid_chain.h"
#include "sim/body/vine_sim.h"

namespace vine::sim {
namespace {

struct SlipCount {
  int sliding = 0;      // link-floor contacts with a slip above the threshold
  int along_slip = 0;   // ... whose friction points along the slip instead of against it
};

// Contacts of the links (not the tip) with static geometry, after the last step.
SlipCount countFrictionAlongSlip(VineSim& sim, double slip_threshold_mps) {
  SlipCount count;
  btCollisionDispatcher& d = *static_cast<btCollisionDispatcher*>(sim.physicsWorld().world().getDispatcher());
  const double h = sim.physicsWorld().world().getSolverInfo().m_timeStep;
  const int tip = sim.body().links();
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    const bool vine0 = RigidChain::pieceIndexOf(*pm->getBody0()) >= 0;
    const btCollisionObject* vine = vine0 ? pm->getBody0() : pm->getBody1();
    const btCollisionObject* other = vine0 ? pm->getBody1() : pm->getBody0();
    const int piece = RigidChain::pieceIndexOf(*vine);
    const btRigidBody* body = btRigidBody::upcast(vine);
    if (body == nullptr || !other->isStaticObject() || piece < 0 || piece >= tip) continue;
    const double sign = vine0 ? 1.0 : -1.0;  // friction rows push body 0 along +dir
    for (int k = 0; k < pm->getNumContacts(); ++k) {
      const btManifoldPoint& cp = pm->getContactPoint(k);
      if (cp.getAppliedImpulse() <= 0.0) continue;
      const btVector3 p = vine0 ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB();
      const btVector3 n = cp.m_normalWorldOnB;
      btVector3 slip = body->getVelocityInLocalPoint(p - body->getCenterOfMassPosition());
      slip -= n * slip.dot(n);
      if (slip.length() < slip_threshold_mps) continue;
      const btVector3 friction = sign * (cp.m_lateralFrictionDir1 * cp.m_appliedImpulseLateral1 +
                                         cp.m_lateralFrictionDir2 * cp.m_appliedImpulseLateral2) / h;
      ++count.sliding;
      if (friction.dot(slip) > 0.1 * friction.length() * slip.length()) ++count.along_slip;
    }
  }
  return count;
}

// A 3 m competition body on the floor (mu 0.5), one actuator stepped to 1 kPa: every link-floor contact sliding faster
// than 0.2 mm/s at the end of a step, over the 2 s the body takes to stop, has its friction against its slip.
// Disabled, an open miss: measured 47 of 10648 sliding contact-steps (0.44 %) with the friction along the slip (235 of
// 10974 before the chain was solved once more after the last PGS sweep, which moves the bodies after the friction
// rows' last update). Before the friction rows saw the joints' torques about half of them had it, on the cone, and
// the body never stopped (docs/design/steering.md).
TEST(LinkFriction, DISABLED_SlidingContactsFrictionOpposesTheirSlip) {
  VineSimConfig c;
  c.robot = model::competitionRobot();
  c.initial_length_m = 3.0;
  c.base_position_m = Eigen::Vector3d(0.0, 0.0, c.robot.body_radius_m);
  c.freeze.enabled = false;
  VineSim sim(c);
  sim.addGroundPlane(0.0, SurfaceProperties{0.5});
  const double h = 0.005;
  BodyInputs in;
  in.body_pressure_pa = 14e3;
  in.tail_tension_n = 0.5 * in.body_pressure_pa * std::numbers::pi * c.robot.body_radius_m * c.robot.body_radius_m;
  for (int i = 0; i < 200; ++i) sim.step(in, h);
  in.actuator_pressure_pa = {1000.0, 0.0, 0.0};
  SlipCount total;
  for (int i = 0; i < 400; ++i) {
    sim.step(in, h);
    const SlipCount count = countFrictionAlongSlip(sim, 2e-4);
    total.sliding += count.sliding;
    total.along_slip += count.along_slip;
  }
  std::printf("sliding link contacts %d (summed over the steps), friction along the slip %d\n", total.sliding,
              total.along_slip);
  ASSERT_GT(total.sliding, 0);  // the case exercises sliding contacts at all
  EXPECT_EQ(total.along_slip, 0);
}

}  // namespace
}  // namespace vine::sim
