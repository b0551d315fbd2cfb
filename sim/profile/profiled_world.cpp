#include "sim/profile/profiled_world.h"

namespace vine::sim {

void ProfiledDynamicsWorld::performDiscreteCollisionDetection() {
  if (profiler_ == nullptr) {
    btDiscreteDynamicsWorld::performDiscreteCollisionDetection();
    return;
  }
  // btCollisionWorld::performDiscreteCollisionDetection of Bullet 3.24, split at its phase boundary.
  profiler_->startLap();
  updateAabbs();
  computeOverlappingPairs();
  profiler_->lap(Phase::kBroadPhase);
  if (btDispatcher* dispatcher = getDispatcher(); dispatcher != nullptr) {
    dispatcher->dispatchAllCollisionPairs(m_broadphasePairCache->getOverlappingPairCache(), getDispatchInfo(),
                                          m_dispatcher1);
  }
  profiler_->lap(Phase::kNarrowPhase);
}

void ProfiledDynamicsWorld::solveConstraints(btContactSolverInfo& solver_info) {
  timePhase(profiler_, Phase::kSolver, [&] { btDiscreteDynamicsWorld::solveConstraints(solver_info); });
}

void ProfiledDynamicsWorld::predictUnconstraintMotion(btScalar time_step) {
  timePhase(profiler_, Phase::kIntegration, [&] { btDiscreteDynamicsWorld::predictUnconstraintMotion(time_step); });
}

void ProfiledDynamicsWorld::integrateTransforms(btScalar time_step) {
  timePhase(profiler_, Phase::kIntegration, [&] { btDiscreteDynamicsWorld::integrateTransforms(time_step); });
}

}  // namespace vine::sim
