#include "sim/body/physics_world.h"

#include <utility>

#include "sim/body/bullet_shared_state.h"

#ifndef BT_USE_DOUBLE_PRECISION
#error "vinesim needs the double-precision Bullet build (bullet-float64)"
#endif

namespace vine::sim {

PhysicsWorld::PhysicsWorld(const WorldSettings& settings) : settings_(settings) { createWorld(); }

PhysicsWorld::~PhysicsWorld() { destroyWorld(); }

void PhysicsWorld::createWorld() {
  config_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<WarmStartSolver>();
  world_ = std::make_unique<ProfiledDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                   config_.get());
  setProfiler(profiler_);
  world_->setGravity(btVector3(settings_.gravity_x_mps2, settings_.gravity_y_mps2, settings_.gravity_z_mps2));
  world_->setForceUpdateAllAabbs(false);
  world_->getDispatchInfo().m_deterministicOverlappingPairs = true;
  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_numIterations = settings_.solver_iterations;
  info.m_erp = settings_.contact_erp;
  info.m_splitImpulse = 1;
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;  // static friction in every direction (docs/design/solver.md)
  if (filter_ != nullptr) broadphase_->getOverlappingPairCache()->setOverlapFilterCallback(filter_);
  solver_->setContactModifier(modifier_);
  for (EnvironmentObject& e : environment_) {
    if (e.dynamic) {
      world_->addRigidBody(static_cast<btRigidBody*>(e.object.get()));
    } else {
      world_->addCollisionObject(e.object.get());
    }
  }
}

void PhysicsWorld::destroyWorld() {
  if (!world_) return;
  for (auto it = environment_.rbegin(); it != environment_.rend(); ++it) {
    if (it->dynamic) {
      world_->removeRigidBody(static_cast<btRigidBody*>(it->object.get()));
    } else {
      world_->removeCollisionObject(it->object.get());
    }
  }
  world_.reset();
  solver_.reset();
  broadphase_.reset();
  dispatcher_.reset();
  config_.reset();
}

void PhysicsWorld::rebuild() {
  destroyWorld();
  createWorld();
}

btCollisionShape* PhysicsWorld::ownShape(std::unique_ptr<btCollisionShape> shape) {
  shapes_.push_back(std::move(shape));
  return shapes_.back().get();
}

namespace {
void applySurface(btCollisionObject& o, const SurfaceProperties& s) {
  o.setFriction(s.friction);
  o.setRollingFriction(s.rolling_friction_m);
  o.setSpinningFriction(s.spinning_friction_m);
  o.setRestitution(s.restitution);
}
}  // namespace

btCollisionObject* PhysicsWorld::addStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& pose,
                                           const SurfaceProperties& surface) {
  btCollisionShape* s = ownShape(std::move(shape));
  auto object = std::make_unique<btCollisionObject>();
  object->setCollisionShape(s);
  object->setWorldTransform(pose);
  applySurface(*object, surface);
  world_->addCollisionObject(object.get());
  environment_.push_back(EnvironmentObject{std::move(object), nullptr, false});
  return environment_.back().object.get();
}

btCollisionObject* PhysicsWorld::addGroundPlane(double height_m, const SurfaceProperties& surface) {
  btTransform pose;
  pose.setIdentity();
  return addStatic(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), height_m), pose, surface);
}

btRigidBody* PhysicsWorld::addDynamic(std::unique_ptr<btCollisionShape> shape, const btTransform& pose,
                                      double mass_kg, const SurfaceProperties& surface) {
  btCollisionShape* s = ownShape(std::move(shape));
  // Small margin: the default 4 cm margin would round a box by a link length.
  s->setMargin(0.001);
  btVector3 inertia(0, 0, 0);
  s->calculateLocalInertia(mass_kg, inertia);
  auto motion = std::make_unique<btDefaultMotionState>(pose);
  btRigidBody::btRigidBodyConstructionInfo ci(mass_kg, motion.get(), s, inertia);
  auto body = makeRigidBody(ci);
  applySurface(*body, surface);
  btRigidBody* raw = body.get();
  world_->addRigidBody(raw);
  environment_.push_back(EnvironmentObject{std::move(body), std::move(motion), true});
  dynamic_view_.push_back(raw);
  return raw;
}

bool PhysicsWorld::isEnvironmentDynamic(const btCollisionObject* o) const {
  for (const btRigidBody* b : dynamic_view_) {
    if (b == o) return true;
  }
  return false;
}

void PhysicsWorld::setContactModifier(ContactModifier* modifier) {
  modifier_ = modifier;
  solver_->setContactModifier(modifier_);
}

void PhysicsWorld::setOverlapFilter(btOverlapFilterCallback* filter) {
  filter_ = filter;
  broadphase_->getOverlappingPairCache()->setOverlapFilterCallback(filter_);
}

void PhysicsWorld::step(double h_s) { world_->stepSimulation(h_s, 0); }

void PhysicsWorld::setProfiler(StepProfiler* profiler) {
  profiler_ = profiler;
  world_->setProfiler(profiler);
  solver_->setProfiler(profiler);
}

}  // namespace vine::sim
