// ProfiledDynamicsWorld: Bullet's btDiscreteDynamicsWorld with its step's phases timed into a StepProfiler
// (sim/profile/step_profiler.h): broad phase, narrow phase, constraint solver, and motion prediction plus
// integration. Without a profiler (the default) every override calls the base class and nothing else, so the
// world steps exactly as btDiscreteDynamicsWorld. With one, the collision detection runs Bullet 3.24's own
// three calls (btCollisionWorld::performDiscreteCollisionDetection) with a lap mark between the broad and the
// narrow phase; the state is bit-identical either way (tested by the state hash with and without).
// Ownership: the profiler is not owned and must outlive the steps it times (or be reset to null).
#pragma once

#include <btBulletDynamicsCommon.h>

#include "sim/profile/step_profiler.h"

namespace vine::sim {

class ProfiledDynamicsWorld final : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;

  void setProfiler(StepProfiler* profiler) { profiler_ = profiler; }

  void performDiscreteCollisionDetection() override;
  void solveConstraints(btContactSolverInfo& solver_info) override;

 protected:
  void predictUnconstraintMotion(btScalar time_step) override;
  void integrateTransforms(btScalar time_step) override;

 private:
  StepProfiler* profiler_ = nullptr;
};

}  // namespace vine::sim
