#include "sim/twin/twin.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/twin/fnv_hash.h"

namespace vine::sim {

BodyInputs bodyInputsFrom(const BaseStationState& s, const model::TailFriction& friction) {
  BodyInputs inputs;
  inputs.growth_speed_mps = s.growth_speed_mps;
  inputs.body_pressure_pa = s.p_body_pa;
  inputs.actuator_pressure_pa = s.p_act_pa;
  inputs.tail_tension_n = s.tail_tension_n;
  // Taut, the spool's motion is the tail's (BaseStationState::motion: -1 paying out, the tail sliding tip-ward;
  // +1 winding in, inverting; 0 stuck). Slack, the fold grows freely and drags the tail after it (the plant's free
  // growth law charges that drag, 2 f_L L / A).
  if (s.taut) {
    inputs.tail_slide = s.motion < 0   ? model::TailSlide::kGrowing
                        : s.motion > 0 ? model::TailSlide::kInverting
                                       : model::TailSlide::kHeld;
  } else {
    inputs.tail_slide = s.growth_speed_mps > 0.0 ? model::TailSlide::kGrowing : model::TailSlide::kHeld;
  }
  inputs.tail_friction = friction;
  return inputs;
}
namespace {

BaseStationInit initialStation(const TwinConfig& c) {
  BaseStationInit init;
  init.length_m = c.body.initial_length_m;
  init.p_tank_pa = c.tank_initial_pa;
  init.t0_s = 0.0;
  return init;
}

int stepsPerControl(const TwinConfig& c) {
  if (!(c.physics_step_s > 0.0)) throw std::invalid_argument("twin: physics step must be > 0");
  const double ratio = c.controller.dt_s / c.physics_step_s;
  const long n = std::lround(ratio);
  if (n < 1 || std::abs(ratio - static_cast<double>(n)) > 1e-9 * ratio) {
    throw std::invalid_argument("twin: control period " + std::to_string(c.controller.dt_s) +
                                " s is not a whole number of physics steps of " +
                                std::to_string(c.physics_step_s) + " s");
  }
  return static_cast<int>(n);
}

}  // namespace

Twin::Twin(const TwinConfig& config)
    : controller_(config.controller),
      station_(config.station, initialStation(config)),
      body_(config.body),
      h_s_(config.physics_step_s),
      steps_per_control_(stepsPerControl(config)),
      tail_friction_{config.station.growth.capstan_mu, config.station.growth.tail_drag_npm} {}

void Twin::step(const controller::ControllerInput& readings) {
  // 1. Controller at its own period; outputs held in between.
  if (steps_ % steps_per_control_ == 0) {
    const ScopedPhase timer(profiler_, Phase::kController);
    controller::ControllerInput in = readings;
    in.encoder_count = station_.encoderCount();
    command_ = override_.apply(controller_.update(in));
    // The fail-closed solenoid is de-energised by the e-stop (the switch
    // cuts its power), venting all four volumes.
    station_.setCommands({command_.p_cmd_body_pa, command_.p_cmd_act_pa[0], command_.p_cmd_act_pa[1],
                          command_.p_cmd_act_pa[2]},
                         command_.motor_u_v, !readings.estop);
  }
  // 2. Plant ODE over the step.
  const double t_next = static_cast<double>(steps_ + 1) * h_s_;
  timePhase(profiler_, Phase::kBaseStation, [&] { station_.advance(t_next, feedback_); });
  // 3. Growth and actuator loads.
  const BodyInputs inputs = bodyInputsFrom(station_.state(), tail_friction_);
  // 4. Bullet.
  body_.step(inputs, h_s_);
  // 5. Sensors.
  timePhase(profiler_, Phase::kFeedback, [&] { feedback_ = senseBody(); });
  ++steps_;
}

void Twin::setProfiler(StepProfiler* profiler) {
  profiler_ = profiler;
  body_.setProfiler(profiler);
}

BodyFeedback Twin::senseBody() const {
  const VineBody& b = body_.body();
  BodyFeedback fb;
  // Total turning angle base -> tip: the sum of every joint's bend angle,
  // |kappa| l, which sets the capstan friction of the tail.
  double turning = 0.0;
  const int joints = b.links();  // joints 0..links-1 join the base and the links; the tip slides
  for (int j = 0; j < joints; ++j) turning += b.jointCurvature(j).norm() * b.linkLength();
  fb.turning_angle_rad = turning;
  const double length = b.grownLength();
  fb.curvature_per_m = length > 0.0 ? turning / length : 0.0;
  // The growth motor's force is what the tip pushes against; when it sits at
  // its cap the tip cannot advance (stalled against an obstacle).
  const double limit = b.thrustLimit();
  fb.tip_contact_force_n = b.tipThrust();
  fb.tip_blocked = limit > 0.0 && b.tipThrust() >= 0.98 * limit;
  return fb;
}

std::uint64_t Twin::stateHash() {
  Fnv1a h;
  h.add(body_.stateHash());
  const BaseStationState& s = station_.state();
  h.add(s.t_s);
  h.add(s.p_body_pa);
  h.add(s.p_act_pa);
  h.add(s.p_tank_pa);
  h.add(s.p_setpoint_lagged_pa);
  h.add(s.length_m);
  h.add(s.growth_speed_mps);
  h.add(s.slack_m);
  h.add(s.tail_tension_n);
  h.add(s.motor_omega_radps);
  h.add(s.spool_angle_rad);
  h.add(s.paid_out_m);
  h.add(s.taut);
  h.add(s.motion);
  h.add(s.compressor_on);
  h.add(s.buckled);
  h.add(s.stored_mass_kg);
  h.add(station_.encoderCount());
  h.add(command_.pi_integral_rad);
  h.add(command_.motor_u_v);
  return h.digest();
}

}  // namespace vine::sim
