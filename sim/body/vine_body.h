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
// tube is axially stiff), across it that of the stretch's pieces within hold_window_m of it -, or the moment of the
// laws and loads on it about the contact normal above their couple mu N L / 4 (L the length they span), for longer
// than overload_time_s. A piece's mu N is the mean over hold_window_m of body around it. Nothing freezes within the
// closed form's steered length of the tip at the pressures of the moment (steeredReach). A change of the pressures
// changes the law at every joint alike, so by itself it wakes nothing (beyond that length). A piece also wakes when
// a dynamic body touches it, or when an active neighbour moves (a load that moves the boundary first).
// Limitation: a frozen stretch is rigid behind its boundary piece, so a load that the stretch's friction holds but
// the real body would pass on elastically (its joints bend by load / stiffness) stays at the boundary.
struct FreezeSettings {
  bool enabled = true;                    // validated by BodySim.FreezingKeepsTipTrajectory
  double min_distance_from_tip_m = 1.5;   // never freeze within this grown length of the tip (> steerable ~1 m), nor
                                          // within the closed form's steered length at the pressures of the moment
  // "At rest": for rest_time_s, while touching static geometry, the centre stays within rest_speed_mps x
  // rest_time_s of where it was when the window began and the piece turns by less than rest_angular_speed_radps x
  // rest_time_s (mean speeds), and its speeds never exceed the peak bounds. Mean, not instantaneous: a piece held by
  // friction jitters at the solver's residual (measured in the course at 85-90 s: pieces 0-2 m from the base still
  // 99-100 % of the time, peaks of 0.4-1.6 mm/s, so a 1 mm/s bound at every step reset their 0.2 s windows).
  double rest_speed_mps = 1e-3;                  // mean centre speed bound over the window [m/s]
  double rest_angular_speed_radps = 2e-2;        // mean angular speed bound over the window [rad/s]
  double rest_peak_speed_mps = 1e-2;             // centre speed bound at every step of it [m/s]
  double rest_peak_angular_speed_radps = 2e-1;   // angular speed bound at every step of it [rad/s]
  double rest_time_s = 0.2;                      // the window [s]
  // A piece's hold (mu N) is the mean over the pieces within this length of body centred on it: the split of a lying
  // chain's weight among its contacts is statically indeterminate, and the solver gives one piece nearly all of it
  // and its neighbour none (measured in the course at 85 s: of the pieces 0.9-2.5 m from the base, all touching the
  // floor, most had mu N = 0 and could never freeze; a lone frozen piece with one piece's share woke at once). A
  // frozen stretch's pieces within this length of its boundary hold a load across the body and a moment there.
  double hold_window_m = 0.2;                    // [m]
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
    double lateral_n = 0.0;  // friction that holds a load across it [N] ...
    double length_m = 0.0;   // ... spread over this length [m]: its couple is lateral_n x length_m / 4
  };
  bool loadsExceedHold(int piece, const Hold& hold, const Eigen::Vector3d& normal) const;
  // How far from the tip the actuators bend the body against the friction that holds piece `piece` (hold_n, mu N
  // over its length): the closed form s_b = 2 sqrt(M / (mu w)) of model/beam_analytics.h with M the law's moment at
  // its proximal joint, never less than FreezeSettings::min_distance_from_tip_m [m]. Nothing freezes within it.
  double steeredReach(int piece, double hold_n) const;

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
  std::vector<RestAnchor> rest_anchor_;       // per active piece: its pose when its rest window began
  std::vector<double> hold_force_n_;          // per piece: mu N when it froze [N]
  std::vector<Eigen::Vector3d> hold_normal_;  // per piece: contact normal when it froze (unit, world)
  std::vector<PieceContact> contacts_;        // scratch: this step's contacts
  std::vector<Hold> holds_;                   // scratch: per frozen piece, what its stretch holds at it
  std::vector<double> local_hold_n_;          // scratch: per piece, mean mu N over hold_window_m around it [N]
  std::vector<Eigen::Vector3d> local_normal_;  // scratch: per piece, that window's mean contact normal (unit, or 0)
};

}  // namespace vine::sim
