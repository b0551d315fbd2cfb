// VineSim: one everting vine body in its own Bullet world, behind a Bullet-free interface (pimpl), for the plant,
// the tests and the benchmark. The caller steps it with a fixed h and supplies growth speed and pressures each
// step. Static and dynamic environment geometry can be added here (ground plane, boxes) or, for arbitrary
// btCollisionShapes, through physicsWorld() (sim/body/physics_world.h; requires Bullet headers).
// Units: SI. World frame: z up; gravity is the caller's (VineSimConfig::gravity_mps2).
// State: capture() snapshots the body and the dynamic environment AND re-synchronises the live world from that
// snapshot (it drops Bullet's contact caches), so the live run and any VineSim restored from the snapshot
// continue bit-identically. The static environment is not part of the state: build it identically first.
#pragma once

#include <cstdint>
#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/robot_description.h"
#include "sim/body/body_state.h"
#include "sim/body/surface.h"
#include "sim/body/vine_body.h"
#include "sim/profile/step_profiler.h"

namespace vine::sim {

class PhysicsWorld;

struct VineSimConfig {
  model::RobotDescription robot;               // link length: robot.link_length_m
  Eigen::Vector3d gravity_mps2{0.0, 0.0, -9.81};
  Eigen::Vector3d base_position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();  // base +x = growth direction
  double initial_length_m = 0.0;               // pre-grown straight body along the base +x
  FreezeSettings freeze;
  int solver_iterations = 30;
  // Rolling resistance of a link on a surface, as a length: torque / normal force. The three actuator tubes make
  // the cross-section a rounded triangle that rests on a flat patch; estimate: half the body radius. Without it a
  // chain of capsules would roll sideways freely instead of sliding.
  double rolling_resistance_m = -1.0;          // < 0: use 0.5 R
};


class VineSim {
 public:
  explicit VineSim(const VineSimConfig& config);
  ~VineSim();
  VineSim(const VineSim&) = delete;
  VineSim& operator=(const VineSim&) = delete;

  void addGroundPlane(double height_m, const SurfaceProperties& surface);
  // Axis-aligned-then-rotated box; mass_kg == 0 makes it static.
  void addBox(const Eigen::Vector3d& half_extents_m, const Eigen::Vector3d& centre_m, const Eigen::Quaterniond& q,
              double mass_kg, const SurfaceProperties& surface);
  PhysicsWorld& physicsWorld();

  void step(const BodyInputs& inputs, double h_s);
  // Times the body's and Bullet's phases of step() into `profiler` (null: off; not owned).
  void setProfiler(StepProfiler* profiler);

  BodyState capture();
  void restore(const BodyState& state);
  std::uint64_t stateHash();

  const VineBody& body() const;
  // Environment dynamic body i: centre position [m].
  Eigen::Vector3d dynamicBodyPosition(int i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vine::sim
