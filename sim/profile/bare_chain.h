// BareChain: the baseline that the body's step cost is read against, measured in the same run: `links`
// capsules of the robot's link length, radius and everted mass per link, lying along +x on the plane z = 0,
// joined end to end by btPoint2PointConstraint (ball joints), in a PhysicsWorld with the given settings.
// No laws, no growth, no freezing, nothing frozen: what Bullet alone costs for a chain of that size.
// Used by bench/body_bench.cpp (BM_BareRigidChain) and by `vinesim bench` ("body / bare chain").
// Ownership: owns its world, bodies and joints; removes them from the world before destruction.
#pragma once

#include <memory>
#include <vector>

#include "model/robot_description.h"
#include "sim/body/physics_world.h"

namespace vine::sim {

class BareChain {
 public:
  BareChain(const model::RobotDescription& robot, int links, const WorldSettings& settings);
  ~BareChain();
  BareChain(const BareChain&) = delete;
  BareChain& operator=(const BareChain&) = delete;

  void step(double h_s) { world_.step(h_s); }
  int links() const { return static_cast<int>(bodies_.size()); }

 private:
  PhysicsWorld world_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<std::unique_ptr<btPoint2PointConstraint>> joints_;
};

}  // namespace vine::sim
