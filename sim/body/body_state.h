// Plain, Bullet-free snapshot of the vine body (and the dynamic environment bodies), enough to rebuild the
// Bullet world exactly. Units: SI; quaternions are unit (x, y, z, w); velocities in the world frame.
// Ownership: value type. Invariant: pieces.size() == links + 1 (the last piece is the growing tip body).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace vine::sim {

struct BodyKinematics {
  std::array<double, 3> position_m{};          // centre of mass, world
  std::array<double, 4> orientation_xyzw{0, 0, 0, 1};
  std::array<double, 3> linear_velocity_mps{};
  std::array<double, 3> angular_velocity_radps{};
};

// Where an active piece was when its rest window began (FreezeSettings, sim/body/vine_body.h).
struct RestAnchor {
  std::array<double, 3> position_m{};          // centre of mass, world
  std::array<double, 4> orientation_xyzw{0, 0, 0, 1};
};

struct PieceState {
  BodyKinematics kinematics;
  bool frozen = false;
  double rest_time_s = 0.0;                    // active: time at rest in contact (freezing criterion); frozen:
                                               // time its loads have exceeded its hold (waking criterion)
  RestAnchor rest_anchor;                      // active, rest_time_s > 0: its pose when that time began
  // What held it when it froze (frozen pieces have no contacts with static geometry): sum of mu x normal force
  // over its static contacts [N], and their mean normal (unit, world, pointing at the piece).
  double hold_force_n = 0.0;
  std::array<double, 3> hold_normal{};
  // Load its proximal joint carried in the last step (world, on the proximal body): the joint rows' warm start.
  std::array<double, 3> joint_force_n{};
  std::array<double, 3> joint_torque_nm{};
};

struct BodyState {
  std::int64_t steps = 0;
  int links = 0;                               // full links (growth bookkeeping)
  double tip_segment_m = 0.0;                  // growth bookkeeping's tip segment length
  double contact_pressure_pa = 0.0;            // body pressure the contact law was last applied for (ChainBackend)
  std::vector<PieceState> pieces;              // links, then the tip body
  std::vector<BodyKinematics> environment;     // dynamic environment bodies, in insertion order
};

// FNV-1a (64 bit) over the bytes of every double / integer of the state that defines the future trajectory.
std::uint64_t stateHash(const BodyState& state);

}  // namespace vine::sim
