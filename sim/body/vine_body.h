// VineBody: the everting vine body's laws applied to a ChainBackend each step (Bullet-free; the backend owns the
// engine objects). Per step the caller supplies growth speed and pressures (BodyInputs); VineBody
//  * drives the tip's growth motor at that speed with its thrust capped at the pressure force p pi R^2
//    (a blocked tip stalls; the reaction compresses the body, which is how buckling emerges);
//  * applies at every active joint the net bending moment of model::SteeringActuators::netMoment (the pouch-motor
//    torque law minus model::BendingLaw, evaluated at curvature theta / l), a torsional spring, damping, and an
//    implicit stiffness equal to the local tangent of that law (vine_joint.h);
//  * after the physics step, books the measured tip extension into model::GrowthKinematics and spawns a link,
//    born at rest, whenever the tip segment exceeds l; retracting (growth speed < 0), the body inverts at its tip,
//    and the last link is removed whenever the tip segment reaches 0;
//  * freezes settled proximal links (static, joints disabled) and wakes them when loads reach them.
// Units: SI. Frames: world z up by convention of the caller's gravity; piece frames as in chain_backend.h.
// Ownership: holds a reference to the backend, which must outlive it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/bending_law.h"
#include "model/growth_kinematics.h"
#include "model/pouch_motor.h"
#include "model/robot_description.h"
#include "model/tail_tension.h"
#include "sim/body/body_state.h"
#include "sim/body/chain_backend.h"

namespace vine::sim {

struct BodyInputs {
  double growth_speed_mps = 0.0;                    // commanded tip speed [m/s] (< 0: inversion, retraction)
  double body_pressure_pa = 0.0;                    // body gauge pressure
  std::array<double, 3> actuator_pressure_pa{};     // the three series pouch motors, gauge
  // Tension [N] of the inverted tail at the base, the spool's (>= 0; 0: the spool lets it run free). With how the
  // tail slides and what it slides against it gives the tension along the body (model/tail_tension.h), which each
  // section's wall carries beside the pressure end-load (model/pouch_motor.h). The end-load p pi R^2 on the tip is
  // shared between the tail and whatever the tip pushes (notes 2.2, 2.7), so the thrust available to push the tip
  // forward is p pi R^2 less the tension where the tail leaves the tip.
  double tail_tension_n = 0.0;
  model::TailSlide tail_slide = model::TailSlide::kHeld;  // how the tail slides inside the body [-]
  model::TailFriction tail_friction;  // its capstan coefficient [-] and drag [N/m] (model/tail_tension.h)
};

// Freezing: a link far from the tip that rests in contact with static geometry is made static and its joints to frozen
// neighbours leave the solver, so the step cost follows the active distal length. What keeps the real proximal body
// still is friction, so a frozen stretch wakes when the loads reaching it could not be held by what held it when it
// froze: at a frozen piece next to an active one, the force its active neighbour's joint puts on it (tangential to
// its contact normal) above mu N - along the body the stretch's mu N summed over its contiguous frozen pieces (the
// tube is axially stiff), across it the piece's own -, or the moment of that joint's law and load about the
// contact normal above the piece's friction couple mu N l / 4, for longer than overload_time_s. A change of the pressures changes the law at every joint
// alike, so by itself it wakes nothing. A piece also wakes when a dynamic body touches it, or when an active
// neighbour moves (a load that moves the boundary first).
// Limitation: a frozen stretch is rigid behind its boundary piece, so a load that the stretch's friction holds but
// the real body would pass on elastically (its joints bend by load / stiffness) stays at the boundary.
struct FreezeSettings {
  bool enabled = true;                    // validated by BodySim.FreezingKeepsTipTrajectory
  double min_distance_from_tip_m = 1.5;   // never freeze within this grown length of the tip (> steerable ~1 m)
  double rest_speed_mps = 1e-3;           // "at rest": centre speed below this ...
  double rest_angular_speed_radps = 2e-2;  // ... and angular speed below this ...
  double rest_time_s = 0.2;               // ... for this long, while touching static geometry
  double wake_speed_mps = 1e-3;           // an active neighbour moving faster than this wakes a frozen link
  double overload_time_s = 5e-3;          // loads above the hold for this long wake a frozen link
};

class VineBody {
 public:
  VineBody(ChainBackend& chain, const model::RobotDescription& robot, const FreezeSettings& freeze,
           double initial_length_m, const Eigen::Vector3d& base_position_m,
           const Eigen::Quaterniond& base_orientation);

  // Before the physics step: joint moments, implicit stiffness, growth motor.
  void prepare(const BodyInputs& inputs, double h_s);
  // After the physics step: growth bookkeeping, link spawning, freezing.
  void finish(double h_s);

  BodyState capture() const;             // without environment bodies (the owner adds those)
  void restore(const BodyState& state);  // rebuilds the chain

  double grownLength() const { return growth_.grownLength(); }
  int links() const { return chain_.links(); }
  int frozenLinks() const;
  double linkLength() const { return link_length_m_; }
  Eigen::Vector3d tipPosition() const;       // distal end of the tip body
  Eigen::Vector3d tipDirection() const;      // tip body axis
  Eigen::Vector3d piecePosition(int piece) const;  // centre of piece (links, then the tip body)
  // Curvature toward-vector of joint j [1/m] in its frame's (y, z), and twist [rad].
  Eigen::Vector2d jointCurvature(int joint) const;
  double tipThrust() const { return chain_.tipThrust(); }
  double thrustLimit() const;                // max(0, p pi R^2 - tail tension at the tip) at the last inputs [N]
  // The tail's tension at joint j [N] (j l from the base), as the last prepare() found it; a joint born since, at the
  // tip, has the tip's.
  double tailTension(int joint) const {
    const auto j = static_cast<std::size_t>(joint);
    return j < tail_tension_n_.size() ? tail_tension_n_[j] : tip_tail_tension_n_;
  }
  const model::RobotDescription& robot() const { return robot_; }

 private:
  Eigen::Vector3d netJointMoment(int joint, const Eigen::Vector3d& rotation, const BodyInputs& in) const;
  // The tail's tension at every joint and at the tip, from the inputs and the joints' bend angles.
  void updateTailTension(const BodyInputs& in);
  double holdingTension() const;  // p pi R^2 / 2 at the last inputs [N]
  void updateFreezing(double h_s);
  // Whether the loads on frozen piece i, from its active neighbours and the law at its joints, exceed what held it.
  struct Hold {
    double axial_n = 0.0;    // friction that holds a load along the body [N]
    double lateral_n = 0.0;  // friction that holds a load across it [N]; its couple is this x l / 4
  };
  bool loadsExceedHold(int piece, const Hold& hold, const Eigen::Vector3d& normal) const;

  ChainBackend& chain_;
  model::RobotDescription robot_;
  FreezeSettings freeze_;
  model::SteeringActuators actuators_;
  model::BendingLaw bending_;
  model::GrowthKinematics growth_;
  double link_length_m_;
  double bend_damping_nms_;
  double twist_stiffness_nm_;
  std::int64_t steps_ = 0;
  BodyInputs inputs_;
  std::vector<double> tail_tension_n_;  // per joint: the tail's tension there [N]
  std::vector<Eigen::Vector3d> rotation_;  // scratch of prepare(): per joint, its rotation vector [rad]
  double tip_tail_tension_n_ = 0.0;       // where the tail leaves the tip [N]
  std::vector<double> tangent_;  // per joint: implicit bending stiffness estimate [N m^2] (times l: per joint)
  std::vector<double> rest_time_s_;
  std::vector<double> hold_force_n_;          // per piece: mu N when it froze [N]
  std::vector<Eigen::Vector3d> hold_normal_;  // per piece: contact normal when it froze (unit, world)
  std::vector<PieceContact> contacts_;        // scratch: this step's contacts
  std::vector<double> stretch_hold_n_;        // scratch: per piece, mu N of its contiguous frozen stretch [N]
};

}  // namespace vine::sim
