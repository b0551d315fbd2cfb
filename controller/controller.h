// VineController: the paper's teleoperation controller (section "Control"),
// one update per control period. Growth and steering run independently:
//   growth:   knob -> main-body pressure; slider + switch -> omega_d;
//             encoder -> omega; PI + backdrive rule -> motor voltage;
//   steering: IMU quaternion -> (kappa, phi) -> joystick tip -> desired tip
//             -> three actuator pressures (superposition model, redundancy
//             resolved so one pressure is ~0) -> limited to p_max.
//
// Contract: construct with a config for which validate() is empty (the
// constructor does not check it again; the caller reports problems). Call
// update() once per config.dt_s with that period's readings. update() does
// not allocate, read a clock, do I/O or touch global state; the caller owns
// time. State: the PI integrator and the previous encoder count.
//
// E-stop: all four pressure commands and the motor voltage are 0. The PI
// integrator is cleared, so releasing the e-stop restarts the loop from rest
// rather than with a voltage stored before the emergency. The encoder keeps
// being read, so the speed estimate is valid on the first period after
// release. Diagnostics (omega_d, kappa, desired tip...) are still reported.
#pragma once

#include "controller/config.h"
#include "controller/controller_state.h"
#include "controller/encoder_speed.h"
#include "controller/io.h"
#include "controller/motor_pi.h"
#include "controller/steering_allocation.h"

namespace vine::controller {

class VineController {
 public:
  explicit VineController(const ControllerConfig& config);

  ControllerOutput update(const ControllerInput& input);
  // Back to the state after construction (integrator 0, no encoder reference).
  void reset();
  // The state carried between periods, and its restoration (capture/restore
  // of a run): after restore(state()) the next update() is unchanged.
  ControllerState state() const;
  void restore(const ControllerState& state);

  const ControllerConfig& config() const { return config_; }

 private:
  ControllerConfig config_;
  SuperpositionModel steering_;
  EncoderSpeedEstimator encoder_;
  MotorSpeedPi motor_pi_;
};

}  // namespace vine::controller
