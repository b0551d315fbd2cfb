#include "controller/controller.h"

#include "controller/growth.h"
#include "controller/joystick.h"
#include "controller/pwm.h"

namespace vine::controller {

VineController::VineController(const ControllerConfig& config)
    : config_(config),
      steering_(config.psi_rad, config.c_m_per_pa),
      encoder_(config.encoder_counts_per_rev, config.dt_s),
      motor_pi_(config) {}

ControllerOutput VineController::update(const ControllerInput& in) {
  ControllerOutput out{};

  // Growth set-points and the speed measurement.
  const double p_body_pa = knobPressure(config_, in.r_p);
  out.omega_d_radps = desiredMotorSpeed(config_, in.r_m, in.direction);
  out.omega_est_radps = encoder_.update(in.encoder_count);

  // Steering: joystick shape -> desired tip -> actuator pressures.
  const JoystickBend bend =
      joystickBend({in.q_w, in.q_x, in.q_y, in.q_z}, config_.joystick_length_m);
  const PlanarPoint joystick_tip = joystickTip(bend, config_.joystick_length_m);
  out.kappa_per_m = bend.kappa_per_m;
  out.phi_rad = bend.phi_rad;
  out.x_des_m = config_.tip_gain * joystick_tip.x_m;
  out.y_des_m = config_.tip_gain * joystick_tip.y_m;
  const SteeringSolution solution =
      config_.redundancy_method == RedundancyMethod::kIterative
          ? steering_.resolveIterative(out.x_des_m, out.y_des_m, config_.redundancy_tol_pa,
                                       config_.redundancy_max_iter)
          : steering_.resolveClosedForm(out.x_des_m, out.y_des_m, config_.redundancy_tol_pa);
  const std::array<double, 3> p_act_pa =
      limitSteeringPressures(solution.p_pa, config_.p_max_steer_pa);
  out.steering_feasible = solution.feasible;
  out.redundancy_iterations = solution.iterations;
  out.steering_limited = p_act_pa != solution.p_pa;

  if (in.estop) {
    // All set-points and the motor at zero; the integrator restarts from 0.
    motor_pi_.reset();
    out.estop_active = true;
    out.pi_integral_rad = motor_pi_.integral_rad();
    return out;
  }

  out.p_cmd_body_pa = p_body_pa;
  out.p_cmd_act_pa = p_act_pa;
  const MotorCommand motor = motor_pi_.update(out.omega_d_radps, out.omega_est_radps);
  out.motor_u_v = config_.pwm_quantize
                      ? quantizePwm(motor.u_v, config_.supply_v, config_.pwm_bits)
                      : motor.u_v;
  out.backdrive_active = motor.backdrive_active;
  out.pi_integral_rad = motor_pi_.integral_rad();
  return out;
}

ControllerState VineController::state() const {
  return ControllerState{encoder_.previousCount(), encoder_.hasPrevious(), motor_pi_.integral_rad()};
}

void VineController::restore(const ControllerState& state) {
  encoder_.restore(state.encoder_previous_count, state.encoder_has_previous);
  motor_pi_.restoreIntegral(state.pi_integral_rad);
}

void VineController::reset() {
  encoder_.reset();
  motor_pi_.reset();
}

}  // namespace vine::controller
