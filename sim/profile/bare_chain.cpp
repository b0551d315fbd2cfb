#include "sim/profile/bare_chain.h"

namespace vine::sim {

BareChain::BareChain(const model::RobotDescription& robot, int links, const WorldSettings& settings)
    : world_(settings) {
  world_.addGroundPlane(0.0, SurfaceProperties{});
  const double l = robot.link_length_m;
  const double r = robot.body_radius_m;
  btCollisionShape* shape = world_.ownShape(std::make_unique<btCapsuleShapeX>(r, l));
  const double m = model::evertedMassPerLength(robot) * l;
  btVector3 inertia;
  shape->calculateLocalInertia(m, inertia);
  for (int i = 0; i < links; ++i) {
    btRigidBody::btRigidBodyConstructionInfo ci(m, nullptr, shape, inertia);
    ci.m_startWorldTransform = btTransform(btQuaternion::getIdentity(), btVector3((i + 0.5) * l, 0, r));
    bodies_.push_back(std::make_unique<btRigidBody>(ci));
    bodies_.back()->forceActivationState(DISABLE_DEACTIVATION);
    world_.world().addRigidBody(bodies_.back().get());
    if (i > 0) {
      joints_.push_back(std::make_unique<btPoint2PointConstraint>(*bodies_[bodies_.size() - 2], *bodies_.back(),
                                                                  btVector3(0.5 * l, 0, 0), btVector3(-0.5 * l, 0, 0)));
      world_.world().addConstraint(joints_.back().get(), true);
    }
  }
}

BareChain::~BareChain() {
  for (auto it = joints_.rbegin(); it != joints_.rend(); ++it) world_.world().removeConstraint(it->get());
  for (auto it = bodies_.rbegin(); it != bodies_.rend(); ++it) world_.world().removeRigidBody(it->get());
}

}  // namespace vine::sim
