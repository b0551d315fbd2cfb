// bullet_shared_state: the process-wide state that Bullet 3.24 (Debian's
// float64 build) writes on the path vinesim uses, made safe for several
// worlds stepped at once on different threads (sweep and regress --jobs N).
//
// Found by listing every write to the libraries' .data/.bss and to their
// exported variables (docs/design/reliability.md, "Threads"); two are reached:
//  * every btRigidBody constructor numbers the body with a global counter
//    (btRigidBody.cpp, `uniqueId++`, a debug id): makeRigidBody constructs
//    under one process-wide mutex;
//  * the scalar split-impulse contact row counts its calls in the global
//    gNumSplitImpulseRecoveries: splitPenetrationRowWithoutCount is that row
//    with the same arithmetic in the same order and no count, which
//    WarmStartSolver installs as its split-impulse row.
// Neither counter is read by any simulated value, so results were already
// independent of the thread count; these make the runs free of data races.
#pragma once

#include <memory>

#include <btBulletDynamicsCommon.h>

namespace vine::sim {

// new btRigidBody(info), serialised with every other construction.
std::unique_ptr<btRigidBody> makeRigidBody(const btRigidBody::btRigidBodyConstructionInfo& info);

// Bullet's btSingleConstraintRowSolver for the split-impulse (position)
// pass of one contact row: the push impulse that removes the row's
// penetration error, clamped at the row's lower limit, applied to the two
// bodies' push and turn velocities. Returns the residual (impulse change
// over the row's effective mass), as Bullet's does.
btScalar splitPenetrationRowWithoutCount(btSolverBody& body_a, btSolverBody& body_b, const btSolverConstraint& row);

}  // namespace vine::sim
