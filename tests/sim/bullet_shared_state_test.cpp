// Bullet's process-wide state on vinesim's path (sim/body/bullet_shared_state.h):
// the split-impulse row that replaces Bullet's does the same arithmetic, bit
// for bit, without touching Bullet's global counter, and a world stepped by
// vinesim leaves that counter alone while Bullet's own solver increments it.
#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <cstring>
#include <memory>
#include <random>

#include "sim/body/bullet_shared_state.h"
#include "sim/body/physics_world.h"

// Bullet's statistics counter (btSequentialImpulseConstraintSolver.cpp), exported by the library.
extern int gNumSplitImpulseRecoveries;

namespace vine::sim {
namespace {

// Reads the row function a fresh Bullet solver installs: its scalar reference.
struct BulletSolverProbe : btSequentialImpulseConstraintSolver {
  btSingleConstraintRowSolver splitRow() const { return m_resolveSplitPenetrationImpulse; }
};

bool sameBits(const btVector3& a, const btVector3& b) { return std::memcmp(a.m_floats, b.m_floats, 3 * sizeof(btScalar)) == 0; }
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(BulletSharedState, SplitImpulseRowIsBulletsWithoutTheCount) {
  const btSingleConstraintRowSolver bullet_row = BulletSolverProbe().splitRow();
  std::mt19937_64 gen(2024);
  const auto u = [&gen](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(gen() >> 11) * 0x1.0p-53; };
  const auto v = [&u](double s) { return btVector3(u(-s, s), u(-s, s), u(-s, s)); };
  int counted = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    btSolverBody a;
    btSolverBody b;
    for (btSolverBody* body : {&a, &b}) {
      std::memset(static_cast<void*>(body), 0, sizeof *body);  // btVector3 members start unset
      body->internalSetInvMass(btVector3(1, 1, 1) * u(0.0, 900.0));
      body->internalGetPushVelocity() = v(0.1);
      body->internalGetTurnVelocity() = v(1.0);
    }
    btSolverConstraint c;
    std::memset(static_cast<void*>(&c), 0, sizeof c);
    c.m_contactNormal1 = v(1.0).normalized();
    c.m_contactNormal2 = -c.m_contactNormal1;
    c.m_relpos1CrossNormal = v(0.05);
    c.m_relpos2CrossNormal = v(0.05);
    c.m_angularComponentA = v(10.0);
    c.m_angularComponentB = v(10.0);
    c.m_rhsPenetration = trial % 5 == 0 ? 0.0 : u(-0.01, 0.05);  // some rows have nothing to recover
    c.m_appliedPushImpulse = u(0.0, 0.02);
    c.m_cfm = u(0.0, 1e-3);
    c.m_jacDiagABInv = u(1e-4, 1e-2);
    c.m_lowerLimit = 0.0;
    btSolverBody a2 = a;
    btSolverBody b2 = b;
    btSolverConstraint c2 = c;
    const int before = gNumSplitImpulseRecoveries;
    const btScalar r_bullet = bullet_row(a, b, c);
    counted += gNumSplitImpulseRecoveries - before;
    const int before_ours = gNumSplitImpulseRecoveries;
    const btScalar r_ours = splitPenetrationRowWithoutCount(a2, b2, c2);
    ASSERT_EQ(gNumSplitImpulseRecoveries, before_ours) << "trial " << trial;
    ASSERT_TRUE(sameBits(r_bullet, r_ours)) << "trial " << trial;
    ASSERT_TRUE(sameBits(c.m_appliedPushImpulse, c2.m_appliedPushImpulse)) << "trial " << trial;
    ASSERT_TRUE(sameBits(a.internalGetPushVelocity(), a2.internalGetPushVelocity())) << "trial " << trial;
    ASSERT_TRUE(sameBits(a.internalGetTurnVelocity(), a2.internalGetTurnVelocity())) << "trial " << trial;
    ASSERT_TRUE(sameBits(b.internalGetPushVelocity(), b2.internalGetPushVelocity())) << "trial " << trial;
    ASSERT_TRUE(sameBits(b.internalGetTurnVelocity(), b2.internalGetTurnVelocity())) << "trial " << trial;
  }
  EXPECT_EQ(counted, 1600);  // Bullet's row counted every row with a penetration to recover
}

// A 1 kg box 5 cm into the floor, past Bullet's 4 cm threshold beyond which
// contacts recover penetration by split impulses: that pass lifts it out.
struct SunkBox {
  double start_z_m = 0.05;  // box half height 0.1 m
  std::unique_ptr<btBoxShape> shape() const { return std::make_unique<btBoxShape>(btVector3(0.1, 0.1, 0.1)); }
  btTransform pose() const { return btTransform(btQuaternion::getIdentity(), btVector3(0, 0, start_z_m)); }
};

TEST(BulletSharedState, VinesimWorldLeavesBulletsCounterAlone) {
  const SunkBox box;
  PhysicsWorld world{WorldSettings{}};
  world.addGroundPlane(0.0, SurfaceProperties{});
  btRigidBody* body = world.addDynamic(box.shape(), box.pose(), 1.0, SurfaceProperties{});
  const int before = gNumSplitImpulseRecoveries;
  for (int i = 0; i < 50; ++i) world.step(0.001);
  EXPECT_EQ(gNumSplitImpulseRecoveries, before);
  EXPECT_GT(body->getWorldTransform().getOrigin().z(), box.start_z_m + 0.01);  // pushed out of the floor

  // The same box in a world of Bullet's own solver: its row counts.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld plain(&dispatcher, &broadphase, &solver, &config);
  plain.getSolverInfo().m_splitImpulse = 1;
  btStaticPlaneShape floor_shape(btVector3(0, 0, 1), 0.0);
  btCollisionObject floor;
  floor.setCollisionShape(&floor_shape);
  plain.addCollisionObject(&floor);
  const std::unique_ptr<btBoxShape> shape = box.shape();
  btVector3 inertia;
  shape->calculateLocalInertia(1.0, inertia);
  btRigidBody plain_box(btRigidBody::btRigidBodyConstructionInfo(1.0, nullptr, shape.get(), inertia));
  plain_box.setWorldTransform(box.pose());
  plain.addRigidBody(&plain_box);
  const int plain_before = gNumSplitImpulseRecoveries;
  for (int i = 0; i < 50; ++i) plain.stepSimulation(0.001, 0);
  EXPECT_GT(gNumSplitImpulseRecoveries, plain_before);
  plain.removeRigidBody(&plain_box);
  plain.removeCollisionObject(&floor);
}

}  // namespace
}  // namespace vine::sim
