// The growth motor's speed loop: the paper's PI law
//     u = k_p (omega_d - omega) + k_i integral(omega_d - omega)
// followed by the paper's backdrive rule and saturation to the supply.
//
// Backdrive rule (paper): "if the calculated motor voltage control signal
// would cause rotation and/or torque of the motor in the growth direction,
// the motor voltage is instead set to just cancel the Coulomb friction in
// the gearing". With positive voltage driving positive omega (retraction),
// any u < 0 would do that, so u < 0 is replaced by -friction_cancel_v: a
// small push in the growth direction that only offsets the gearing friction,
// so the string can backdrive the motor while the motor never pays material
// out by itself. u = 0 exactly is not in the growth direction and is kept.
// The motor therefore only ever brakes growth or drives retraction.
//
// Discretisation: forward Euler, u_k = k_p e_k + k_i I_k, then
// I_{k+1} = I_k + e_k dt, where I is the integral of the speed error [rad].
//
// Anti-windup (conditional integration): the integrator does not take a step
// that would drive the output further into a region where the actuator
// cannot follow it:
//  * backdrive override active (u_pi < 0) and e < 0: I is held. Otherwise I
//    would keep integrating the "pay out faster" error while the rule
//    ignores it, and the loop would not brake when the robot later outruns
//    omega_d. An e > 0 step (toward braking) is still integrated.
//  * u_pi > +supply and e > 0 (or, rule disabled, u_pi < -supply and e < 0):
//    I is held, the classic clamping anti-windup.
//
// Units: omega [rad/s] spool speed, u [V], I [rad], dt [s]. Value type; no
// allocation.
#pragma once

#include "controller/config.h"

namespace vine::controller {

struct MotorCommand {
  double u_v;             // saturated voltage, before PWM quantisation [V]
  double u_pi_v;          // the PI law's unsaturated value [V]
  bool backdrive_active;  // the backdrive rule replaced u_pi
  bool saturated;         // u_pi was limited to +/- supply
};

class MotorSpeedPi {
 public:
  explicit MotorSpeedPi(const ControllerConfig& config);

  // One control period: desired and measured spool speed [rad/s].
  MotorCommand update(double omega_d_radps, double omega_radps);
  // Clears the integrator.
  void reset();
  double integral_rad() const { return integral_rad_; }
  // Sets the integrator (capture/restore of a run) [rad].
  void restoreIntegral(double integral_rad) { integral_rad_ = integral_rad; }

 private:
  double k_p_v_per_radps_;
  double k_i_v_per_rad_;
  double friction_cancel_v_;
  double supply_v_;
  double dt_s_;
  bool backdrive_rule_enabled_;
  double integral_rad_ = 0.0;
};

}  // namespace vine::controller
