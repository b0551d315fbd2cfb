// Twin: the closed loop of the whole robot system, the controller library,
// the base station (CVODE) and the body (Bullet), advanced in fixed physics
// steps of h. The step order is fixed here and nowhere else:
//   1. controller, when its period is due: it reads the operator's raw
//      readings and the encoder, and its outputs are held (zero-order hold)
//      until its next period;
//   2. base-station ODE from t to t + h, with the body feedback sensed at
//      the end of the previous step;
//   3. growth speed and pressures handed to the body (growth and actuator
//      loads);
//   4. Bullet step;
//   5. sensors: encoder count (read by the next controller update) and body
//      feedback (turning angle, tip load) for the next plant step.
// Time is t0 + k h from the step counter k (no accumulated sum).
//
// Ownership: the twin owns its controller, base station and body. Units SI.
// Invariants: controller period = an integer number of physics steps
// (checked at construction); the body is fed the plant's signed growth speed
// (negative: it inverts at its tip), and the plant's buckling check decides
// whether retraction inverts or kinks.
#pragma once

#include <cstdint>

#include "controller/config.h"
#include "controller/controller.h"
#include "model/base_station/station_params.h"
#include "sim/base_station/base_station.h"
#include "sim/body/vine_sim.h"
#include "sim/twin/command_override.h"
#include "sim/profile/step_profiler.h"

namespace vine::sim {

struct TwinState;  // twin_state.h

struct TwinConfig {
  VineSimConfig body;                                // robot, gravity, base pose, initial length
  controller::ControllerConfig controller;           // dt_s must be a multiple of physics_step_s
  model::base_station::BaseStationParams station;
  double physics_step_s = 1e-3;                      // h [s]
  double tank_initial_pa = 4.1e5;                    // tank gauge pressure at t = 0 [Pa]
};

// What the body is handed from the plant's state (step 3): growth speed, pressures, the spool's tail tension, how
// the tail slides, and the station's tail friction.
BodyInputs bodyInputsFrom(const BaseStationState& s, const model::TailFriction& friction);

class Twin {
 public:
  // Throws std::invalid_argument when the configuration is inconsistent.
  explicit Twin(const TwinConfig& config);

  // The body, to add environment geometry before the first step.
  VineSim& body() { return body_; }
  const VineSim& body() const { return body_; }

  // One physics step. `readings` are the operator's raw inputs at the start
  // of the step (knob, slider, switch, joystick, e-stop); its encoder_count
  // is ignored: the twin supplies the sensed count.
  void step(const controller::ControllerInput& readings);
  // Times the phases of step() into `profiler`, down to Bullet's (null: off; not owned).
  void setProfiler(StepProfiler* profiler);

  double time() const { return static_cast<double>(steps_) * h_s_; }
  std::int64_t steps() const { return steps_; }
  double physicsStep() const { return h_s_; }

  const BaseStationState& station() const { return station_.state(); }
  const BaseStation& baseStation() const { return station_; }
  const controller::ControllerOutput& command() const { return command_; }
  const controller::ControllerConfig& controllerConfig() const { return controller_.config(); }
  const BodyFeedback& feedback() const { return feedback_; }

  // Digest of the body's and the base station's state (bit-exact).
  std::uint64_t stateHash();

  // --- Capture, restore and the command override (twin_state.cpp) ---
  // capture() re-synchronises the live twin from the snapshot (VineSim and
  // BaseStation::capture), so it and any twin restored from the snapshot
  // continue bit-identically. restore() takes the state of a twin with the
  // same configuration and environment; throws std::invalid_argument when it
  // visibly does not fit (physics step, dynamic body count).
  TwinState capture();
  void restore(const TwinState& state);
  // Channels that bypass the controller from the next control period on
  // (command_override.h); an empty override hands every channel back.
  void setCommandOverride(const CommandOverride& command_override) { override_ = command_override; }
  const CommandOverride& commandOverride() const { return override_; }
  // Measured inputs replayed on the plant from the next step on, bypassing the regulators and the
  // motor for the channels given (BaseStation::prescribe; vinesim run --inputs).
  void prescribe(const model::base_station::Prescription& prescription) { station_.prescribe(prescription); }

 private:
  BodyFeedback senseBody() const;

  controller::VineController controller_;
  BaseStation station_;
  VineSim body_;
  controller::ControllerOutput command_{};
  BodyFeedback feedback_{};
  double h_s_;
  int steps_per_control_;
  model::TailFriction tail_friction_;  // the station's capstan and drag, for the tail's tension along the body
  std::int64_t steps_ = 0;
  CommandOverride override_;
  StepProfiler* profiler_ = nullptr;
};

}  // namespace vine::sim
