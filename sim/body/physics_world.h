// PhysicsWorld: the Bullet (double precision, 3.24) rigid-body world the vine body lives in.
// Owns every Bullet object it creates through unique_ptr: configuration, dispatcher, broadphase, solver, world,
// collision shapes, and the static / dynamic environment bodies added through it.
// Units: SI (m, kg, s, N). Stepping: the caller passes the fixed step h and the world calls
// stepSimulation(h, 0), i.e. exactly one internal step of h; no interpolation, no hidden time accumulator.
// Settings chosen for a light, slow, long chain (ecosystem.md section 2.4):
//  * deterministic overlapping pairs (pair order otherwise depends on memory addresses);
//  * btDbvtBroadphase (2.2x faster than sweep-and-prune for chains) without forced AABB updates of static objects;
//  * WarmStartSolver: Bullet's PGS with warm-started joint rows (warm_start_solver.h);
//  * split impulse for contact penetration recovery (rigid bodies only: another reason not to use btMultiBody);
//  * shapes created here get small collision margins (Bullet's default 4 cm is link-sized);
//  * environment bodies may sleep; the vine's own bodies never deactivate (the vine handles freezing itself).
// Invariant: rebuild() recreates all Bullet solver/broadphase state from the stored object list in insertion
// order, so two worlds rebuilt from the same specification step bit-identically.
#pragma once

#include <btBulletDynamicsCommon.h>

#include "sim/body/surface.h"

#include "sim/body/warm_start_solver.h"

#include <memory>
#include <vector>

namespace vine::sim {

struct WorldSettings {
  double gravity_x_mps2 = 0.0;
  double gravity_y_mps2 = 0.0;
  double gravity_z_mps2 = -9.81;
  int solver_iterations = 30;   // PGS iterations (VineSim uses 30: at 20 a gravity-loaded cantilever gained energy)
  double contact_erp = 0.2;      // Baumgarte factor for joints / contacts (Bullet default)
};


class PhysicsWorld {
 public:
  explicit PhysicsWorld(const WorldSettings& settings);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Takes ownership of a shape used by vine bodies or environment objects; returns a non-owning pointer.
  btCollisionShape* ownShape(std::unique_ptr<btCollisionShape> shape);

  // Static environment geometry (ground, walls, meshes). Returns the (owned) collision object.
  btCollisionObject* addStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& pose,
                               const SurfaceProperties& surface);
  // Convenience: the plane z = height_m (normal +z).
  btCollisionObject* addGroundPlane(double height_m, const SurfaceProperties& surface);
  // Dynamic environment body (a box to push, a door, ...). mass_kg > 0.
  btRigidBody* addDynamic(std::unique_ptr<btCollisionShape> shape, const btTransform& pose, double mass_kg,
                          const SurfaceProperties& surface);
  const std::vector<btRigidBody*>& dynamicBodies() const { return dynamic_view_; }
  bool isEnvironmentDynamic(const btCollisionObject* o) const;

  btDiscreteDynamicsWorld& world() { return *world_; }
  const btDiscreteDynamicsWorld& world() const { return *world_; }
  btDispatcher& dispatcher() { return *dispatcher_; }
  // Filter that the vine installs to drop pairs of links close along the chain (neighbours overlap by design).
  void setOverlapFilter(btOverlapFilterCallback* filter);
  // Hook that adjusts contact points before each solve (warm_start_solver.h); not owned, nullptr: none.
  void setContactModifier(ContactModifier* modifier);

  void step(double h_s);
  // Drops all broadphase pairs, contact manifolds and solver caches and re-adds every collision object in
  // insertion order (environment first, then whatever the vine re-adds). Bodies keep their poses/velocities.
  void rebuild();
  const WorldSettings& settings() const { return settings_; }

 private:
  struct EnvironmentObject {
    std::unique_ptr<btCollisionObject> object;  // btRigidBody for dynamic ones
    std::unique_ptr<btDefaultMotionState> motion;
    bool dynamic = false;
  };
  void createWorld();
  void destroyWorld();

  WorldSettings settings_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<EnvironmentObject> environment_;
  std::vector<btRigidBody*> dynamic_view_;
  btOverlapFilterCallback* filter_ = nullptr;  // not owned
  ContactModifier* modifier_ = nullptr;        // not owned
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<WarmStartSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
};

}  // namespace vine::sim
