#include "sim/body/vine_sim.h"

#include "sim/body/physics_world.h"
#include "sim/body/rigid_chain.h"

namespace vine::sim {

namespace {

WorldSettings worldSettings(const VineSimConfig& c) {
  WorldSettings w;
  w.gravity_x_mps2 = c.gravity_mps2.x();
  w.gravity_y_mps2 = c.gravity_mps2.y();
  w.gravity_z_mps2 = c.gravity_mps2.z();
  w.solver_iterations = c.solver_iterations;
  return w;
}

ChainGeometry chainGeometry(const VineSimConfig& c) {
  const model::RobotDescription& d = c.robot;
  ChainGeometry g;
  g.link_length_m = d.link_length_m;
  g.radius_m = d.body_radius_m;
  const double m_per_l = model::evertedMassPerLength(d);
  g.link_mass_kg = m_per_l * d.link_length_m;
  g.tip_mass_kg = 0.5 * m_per_l * d.link_length_m + (d.tip_cap.present ? d.tip_cap.mass_kg : 0.0);
  if (d.tip_cap.present) {
    // The capsule spans [tip - sleeve, tip + nose] (sleeve = length - nose), as the renderer draws it.
    g.cap_radius_m = model::tipCapOuterRadius(d.tip_cap);
    g.cap_length_m = d.tip_cap.length_m;
    g.cap_offset_m = d.tip_cap.nose_length_m - 0.5 * d.tip_cap.length_m;
  }
  g.rolling_friction_m = c.rolling_resistance_m >= 0.0 ? c.rolling_resistance_m : 0.5 * d.body_radius_m;
  g.base_position_m = c.base_position_m;
  g.base_orientation = c.base_orientation;
  return g;
}

BodyKinematics kinematicsOf(const btRigidBody& b) {
  BodyKinematics k;
  const btTransform& t = b.getCenterOfMassTransform();
  k.position_m = {t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z()};
  const btQuaternion q = t.getRotation();
  k.orientation_xyzw = {q.x(), q.y(), q.z(), q.w()};
  const btVector3& v = b.getLinearVelocity();
  const btVector3& w = b.getAngularVelocity();
  k.linear_velocity_mps = {v.x(), v.y(), v.z()};
  k.angular_velocity_radps = {w.x(), w.y(), w.z()};
  return k;
}

void applyKinematics(btRigidBody& b, const BodyKinematics& k) {
  const auto& q = k.orientation_xyzw;
  const btTransform t(btQuaternion(q[0], q[1], q[2], q[3]), btVector3(k.position_m[0], k.position_m[1],
                                                                        k.position_m[2]));
  b.setCenterOfMassTransform(t);
  b.setInterpolationWorldTransform(t);
  if (b.getMotionState() != nullptr) b.getMotionState()->setWorldTransform(t);
  const btVector3 v(k.linear_velocity_mps[0], k.linear_velocity_mps[1], k.linear_velocity_mps[2]);
  const btVector3 w(k.angular_velocity_radps[0], k.angular_velocity_radps[1], k.angular_velocity_radps[2]);
  b.setLinearVelocity(v);
  b.setAngularVelocity(w);
  b.setInterpolationLinearVelocity(v);
  b.setInterpolationAngularVelocity(w);
  b.clearForces();
}

}  // namespace

struct VineSim::Impl {
  explicit Impl(const VineSimConfig& c)
      : config(c),
        world(worldSettings(c)),
        chain(world, chainGeometry(c)),
        body(chain, c.robot, c.freeze, c.initial_length_m, c.base_position_m, c.base_orientation) {}
  VineSimConfig config;
  PhysicsWorld world;
  RigidChain chain;
  VineBody body;
  StepProfiler* profiler = nullptr;
};

VineSim::VineSim(const VineSimConfig& config) : impl_(std::make_unique<Impl>(config)) {}
VineSim::~VineSim() = default;

PhysicsWorld& VineSim::physicsWorld() { return impl_->world; }

void VineSim::addGroundPlane(double height_m, const SurfaceProperties& surface) {
  impl_->world.addGroundPlane(height_m, surface);
}

void VineSim::addBox(const Eigen::Vector3d& half_extents_m, const Eigen::Vector3d& centre_m,
                     const Eigen::Quaterniond& q, double mass_kg, const SurfaceProperties& surface) {
  auto shape = std::make_unique<btBoxShape>(btVector3(half_extents_m.x(), half_extents_m.y(), half_extents_m.z()));
  shape->setMargin(0.001);
  const btTransform pose(btQuaternion(q.x(), q.y(), q.z(), q.w()), btVector3(centre_m.x(), centre_m.y(), centre_m.z()));
  if (mass_kg > 0.0) {
    btRigidBody* b = impl_->world.addDynamic(std::move(shape), pose, mass_kg, surface);
    // Environment bodies never sleep either: their sleep timers would be hidden state for capture/restore.
    b->forceActivationState(DISABLE_DEACTIVATION);
  } else {
    impl_->world.addStatic(std::move(shape), pose, surface);
  }
}

void VineSim::step(const BodyInputs& inputs, double h_s) {
  timePhase(impl_->profiler, Phase::kBodyPrepare, [&] { impl_->body.prepare(inputs, h_s); });
  timePhase(impl_->profiler, Phase::kBullet, [&] { impl_->world.step(h_s); });
  timePhase(impl_->profiler, Phase::kGrowthFreezing, [&] { impl_->body.finish(h_s); });
}

void VineSim::setProfiler(StepProfiler* profiler) {
  impl_->profiler = profiler;
  impl_->world.setProfiler(profiler);
}

BodyState VineSim::capture() {
  BodyState s = impl_->body.capture();
  for (const btRigidBody* b : impl_->world.dynamicBodies()) s.environment.push_back(kinematicsOf(*b));
  restore(s);
  return s;
}

void VineSim::restore(const BodyState& state) {
  impl_->chain.clear();
  impl_->world.rebuild();
  const auto& dyn = impl_->world.dynamicBodies();
  for (std::size_t i = 0; i < dyn.size() && i < state.environment.size(); ++i) {
    applyKinematics(*dyn[i], state.environment[i]);
  }
  impl_->body.restore(state);
}

std::uint64_t VineSim::stateHash() {
  BodyState s = impl_->body.capture();
  for (const btRigidBody* b : impl_->world.dynamicBodies()) s.environment.push_back(kinematicsOf(*b));
  return vine::sim::stateHash(s);
}

const VineBody& VineSim::body() const { return impl_->body; }

Eigen::Vector3d VineSim::dynamicBodyPosition(int i) const {
  const btVector3& p = impl_->world.dynamicBodies()[static_cast<std::size_t>(i)]->getCenterOfMassPosition();
  return Eigen::Vector3d(p.x(), p.y(), p.z());
}

}  // namespace vine::sim
