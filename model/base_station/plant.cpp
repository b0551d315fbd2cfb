#include "model/base_station/plant.h"

#include <algorithm>
#include <cmath>

#include "model/base_station/motor_spool.h"
#include "model/base_station/pneumatics.h"

namespace vine::model::base_station {

namespace {
constexpr int kVolumes = 4;
// updateMode() re-applies the transition rules until nothing changes; a real chain is at most
// compressor + start/stop + taut/slack + stop again (4 passes), so 8 bounds it with margin.
constexpr int kMaxModePasses = 8;
}  // namespace

BaseStationPlant::BaseStationPlant(const BaseStationParams& params)
    : params_(params),
      area_m2_(bodyArea(params)),
      tank_volume_m3_(params.compressor.tank_volume_m3),
      node_volume_m3_{tubeVolume(params.body_tube), tubeVolume(params.actuator_tube),
                      tubeVolume(params.actuator_tube), tubeVolume(params.actuator_tube)} {}

StateVector BaseStationPlant::initialState(double length_m, double p_tank_pa,
                                           const std::array<double, 4>& p_volumes_pa) const {
  StateVector x{};
  x[kTank] = p_tank_pa;
  for (int k = 0; k < kVolumes; ++k) {
    x[kNode0 + k] = p_volumes_pa[k];
    x[kVolume0 + k] = p_volumes_pa[k];
    x[kSetpoint0 + k] = p_volumes_pa[k];
  }
  x[kLength] = length_m;
  x[kPaidOut] = 2.0 * length_m;
  return x;
}

TailLoad BaseStationPlant::tailLoad(const StateVector& x, const PlantInputs& in) const {
  return {std::max(0.0, x[kLength]), std::abs(in.turning_angle_rad), std::max(0.0, in.tip_contact_n)};
}

double BaseStationPlant::driveTorque(const PlantInputs& in, double omega_radps) const {
  switch (in.prescribed.drive) {
    case SpoolDrive::kCommand:
      return params_.motor.present ? motorTorque(params_.motor, in.motor_u_v, omega_radps) : 0.0;
    case SpoolDrive::kVoltage:
      return params_.motor.present ? motorTorque(params_.motor, in.prescribed.motor_u_v, omega_radps) : 0.0;
    case SpoolDrive::kSpeed:
      return params_.motor.inertia_kgm2 / kSpoolServoTimeConstantS * (in.prescribed.spool_speed_radps - omega_radps);
    case SpoolDrive::kFree: return 0.0;
  }
  return 0.0;
}

double BaseStationPlant::setpointCommand(const PlantInputs& in, int v) const {
  return v == 0 || v <= params_.robot.actuator_count ? in.p_cmd_pa[static_cast<std::size_t>(v)] : 0.0;
}

double BaseStationPlant::stuckTension(const StateVector& x, const PlantInputs& in) const {
  // Taut and stuck: the fold holds any base tension between the growth and inversion thresholds;
  // the spool's static friction takes up the rest of the motor torque.
  const TailLoad load = tailLoad(x, in);
  const double p = x[kVolume0];
  const double r_s = spoolRadius(params_.spool, x[kPaidOut]);
  const double lo = in.tip_blocked ? 0.0 : std::max(0.0, growthBaseTension(params_, p, load, 0.0));
  const double hi = inversionBaseTension(params_, p, load, 0.0);
  return std::clamp(driveTorque(in, 0.0) / r_s, lo, hi);
}

BaseStationPlant::Kinematics BaseStationPlant::kinematics(const StateVector& x, const PlantInputs& in,
                                                          const PlantMode& mode) const {
  Kinematics k{};
  const TailLoad load = tailLoad(x, in);
  const double p = x[kVolume0];
  const double omega = x[kSpoolSpeed];
  k.r_s = spoolRadius(params_.spool, x[kPaidOut]);
  k.motor_torque = driveTorque(in, omega);
  if (mode.taut) {
    if (mode.motion == 0) {
      k.tension = stuckTension(x, in);
    } else if (mode.motion < 0) {
      k.growth_speed = -0.5 * k.r_s * omega;
      k.tension = growthBaseTension(params_, p, load, k.growth_speed);
    } else {
      k.growth_speed = -0.5 * k.r_s * omega;
      k.tension = inversionBaseTension(params_, p, load, -k.growth_speed);
    }
  } else {
    k.growth_speed = in.tip_blocked ? 0.0 : freeGrowthSpeed(params_, p, load);
  }
  if (mode.motion != 0) {
    const auto& m = params_.motor;
    k.spool_accel = (k.motor_torque - mode.motion * m.coulomb_nm - m.viscous_nmspr * omega - k.tension * k.r_s) /
                    m.inertia_kgm2;
  }
  return k;
}

BaseStationPlant::Flows BaseStationPlant::flows(const StateVector& x, const PlantInputs& in,
                                                const PlantMode& mode) const {
  Flows f{};
  const auto& gas = params_.gas;
  const double patm = gas.p_atm_pa;
  const double p_tank_abs = x[kTank] + patm;
  f.compressor = mode.compressor_on ? compressorMassFlow(params_.compressor, gas, x[kTank]) : 0.0;
  for (int k = 0; k < kVolumes; ++k) {
    const double p_node_abs = x[kNode0 + k] + patm;
    const double p_vol_abs = x[kVolume0 + k] + patm;
    double fill = 0.0;
    double exhaust = 0.0;
    if (in.solenoid_energised) {
      // Valve opening saturates smoothly with the pressure error (proportional band); the fill
      // valve does not pass air back into the supply (poppet seats under reverse pressure).
      const double opening = std::tanh((x[kSetpoint0 + k] - x[kNode0 + k]) / params_.regulator.proportional_band_pa);
      if (opening > 0.0) {
        fill = opening * std::max(0.0, orificeMassFlow(params_.regulator.fill, gas, p_tank_abs, p_node_abs));
      } else {
        exhaust = -opening * std::max(0.0, orificeMassFlow(params_.regulator.exhaust, gas, p_node_abs, patm));
      }
    } else {
      exhaust = orificeMassFlow(params_.vent, gas, p_node_abs, patm);
    }
    const TubeParams& tube = k == 0 ? params_.body_tube : params_.actuator_tube;
    if (in.prescribed.pressure[static_cast<std::size_t>(k)]) continue;  // the measured pressure stands in for them
    f.fill[k] = fill;
    f.tube[k] = tubeMassFlow(tube, gas, p_node_abs, p_vol_abs);
    f.node_net[k] = fill - exhaust - f.tube[k];
    f.out += exhaust;
  }
  f.leak = orificeMassFlow(params_.leak, gas, x[kVolume0] + patm, patm);
  f.out += f.leak;
  return f;
}

void BaseStationPlant::derivatives(const StateVector& x, const PlantInputs& in, const PlantMode& mode,
                                   StateVector& dx) const {
  const auto& gas = params_.gas;
  const double rt = gas.r_specific_jpkgk * gas.temperature_k;
  const double patm = gas.p_atm_pa;
  const Flows f = flows(x, in, mode);
  const Kinematics k = kinematics(x, in, mode);
  const double length = std::max(0.0, x[kLength]);

  double fill_total = 0.0;
  for (int v = 0; v < kVolumes; ++v) fill_total += f.fill[v];
  dx[kTank] = rt * (f.compressor - fill_total) / tank_volume_m3_;
  for (int v = 0; v < kVolumes; ++v) {
    dx[kNode0 + v] = rt * f.node_net[v] / node_volume_m3_[v];
    dx[kSetpoint0 + v] = (setpointCommand(in, v) - x[kSetpoint0 + v]) / params_.regulator.time_constant_s;
  }
  // Isothermal volumes: d(p V)/dt = R T m'  =>  p' = (R T m' - p_abs dV/dL L') / (V + p_abs dV/dp).
  const double p_body_abs = x[kVolume0] + patm;
  const double v_body = params_.base_volume_m3 + area_m2_ * length;
  dx[kVolume0] = (rt * (f.tube[0] - f.leak) - p_body_abs * area_m2_ * k.growth_speed) / v_body;
  for (int v = 1; v < kVolumes; ++v) {
    const double p_abs = x[kVolume0 + v] + patm;
    const ActuatorVolume av = actuatorVolume(params_, length, x[kVolume0 + v]);
    dx[kVolume0 + v] = (rt * f.tube[v] - p_abs * av.dv_dl_m2 * k.growth_speed) / (av.volume_m3 + p_abs * av.dv_dp_m3ppa);
  }
  for (int v = 0; v < kVolumes; ++v) {
    if (!in.prescribed.pressure[static_cast<std::size_t>(v)]) continue;
    dx[kVolume0 + v] = in.prescribed.p_rate_papps[static_cast<std::size_t>(v)];
    dx[kNode0 + v] = dx[kVolume0 + v];
  }
  dx[kLength] = k.growth_speed;
  const bool spool_moving = mode.motion != 0;
  dx[kSpoolSpeed] = k.spool_accel;
  dx[kSpoolAngle] = spool_moving ? x[kSpoolSpeed] : 0.0;
  dx[kPaidOut] = spool_moving ? -k.r_s * x[kSpoolSpeed] : 0.0;
  dx[kMassIn] = f.compressor;
  dx[kMassOut] = f.out;
}

void BaseStationPlant::rootFunctions(const StateVector& x, const PlantInputs& in, const PlantMode& mode,
                                     std::array<double, kRootCount>& g) const {
  const auto& c = params_.compressor;
  g[0] = mode.compressor_on ? x[kTank] - c.cut_out_pa : x[kTank] - c.cut_in_pa;
  g[1] = 1.0;
  g[2] = 1.0;
  g[3] = 1.0;
  const auto& m = params_.motor;
  const double r_s = spoolRadius(params_.spool, x[kPaidOut]);
  if (mode.motion != 0) {
    g[1] = mode.motion * x[kSpoolSpeed];  // > 0 while moving; 0 when the spool stops
    if (mode.taut && mode.motion < 0) {
      g[2] = growthBaseTension(params_, x[kVolume0], tailLoad(x, in), -0.5 * r_s * x[kSpoolSpeed]);
    }
  } else {
    const double tau0 = driveTorque(in, 0.0);
    double lo = 0.0;
    double hi = 0.0;
    if (mode.taut) {
      const TailLoad load = tailLoad(x, in);
      lo = growthBaseTension(params_, x[kVolume0], load, 0.0);
      hi = inversionBaseTension(params_, x[kVolume0], load, 0.0);
    }
    if (!(mode.taut && in.tip_blocked)) g[1] = tau0 + m.coulomb_nm - lo * r_s;  // < 0: starts paying out
    if (!mode.buckled) g[2] = hi * r_s + m.coulomb_nm - tau0;                  // < 0: starts winding in
  }
  // Slack starts at exactly zero when the tail goes slack and, with the motor only just backdriven, grows
  // as t^2 from there: its round-off noise would cross zero again at once and CVODE would stop on a root it
  // cannot leave. The tail counts as taut again only once the slack is 1 um below zero (a negligible overshoot).
  constexpr double kSlackRootOffsetM = 1e-6;
  if (!mode.taut) g[3] = slack(x) + kSlackRootOffsetM;
}

bool BaseStationPlant::updateMode(StateVector& x, const PlantInputs& in, PlantMode& mode) const {
  const auto& m = params_.motor;
  const auto& c = params_.compressor;
  bool any = false;
  for (int pass = 0; pass < kMaxModePasses; ++pass) {
    bool changed = false;
    if (mode.compressor_on && x[kTank] >= c.cut_out_pa) {
      mode.compressor_on = false;
      changed = true;
    } else if (!mode.compressor_on && x[kTank] <= c.cut_in_pa) {
      mode.compressor_on = true;
      changed = true;
    }
    const TailLoad load = tailLoad(x, in);
    const double p = x[kVolume0];
    const double r_s = spoolRadius(params_.spool, x[kPaidOut]);
    const double omega = x[kSpoolSpeed];
    const double tau0 = driveTorque(in, 0.0);
    auto stop = [&]() {
      mode.motion = 0;
      x[kSpoolSpeed] = 0.0;
      changed = true;
    };
    if (mode.taut) {
      if (mode.motion == 0) {
        const double lo = growthBaseTension(params_, p, load, 0.0);
        const double hi = inversionBaseTension(params_, p, load, 0.0);
        const bool grow = !in.tip_blocked && tau0 + m.coulomb_nm < lo * r_s;
        const bool invert = tau0 - m.coulomb_nm > hi * r_s;
        // The tail compresses the body with the tension the motor pulls beyond
        // the holding tension lo (at lo the tip is in equilibrium with the
        // pressure, the state a held robot rests in), up to the inversion
        // tension: a body that buckles below that load kinks before it can
        // invert (Coad et al. 2020), even when the motor stalls short of
        // inverting it. Counting the whole tension would flag every held,
        // long body as buckled: its Euler load is ~1 N, far below lo.
        const double pulled = std::clamp((tau0 - m.coulomb_nm) / r_s, 0.0, hi);
        const double excess = pulled - std::max(0.0, lo);
        const bool buckles = excess > 0.0 && retractionBuckles(params_, p, load.length_m, in.curvature_per_m, excess);
        if (grow) {
          mode.motion = -1;
          changed = true;
        } else if (invert && !buckles) {
          mode.motion = 1;
          changed = true;
        }
        if (mode.buckled != (buckles && !grow)) {
          mode.buckled = buckles && !grow;
          changed = true;
        }
      } else if (mode.motion < 0) {
        // At omega = 0 (a root, or just started) the spool keeps going only if it would break away.
        const bool breaks_away = !in.tip_blocked && tau0 + m.coulomb_nm < growthBaseTension(params_, p, load, 0.0) * r_s;
        if (omega > 0.0 || (omega == 0.0 && !breaks_away)) {
          stop();
        } else if (omega < 0.0 && (in.tip_blocked || growthBaseTension(params_, p, load, -0.5 * r_s * omega) < 0.0)) {
          mode.taut = false;  // the spool overruns the tip: slack builds, the spool keeps turning
          changed = true;
        }
      } else {
        const double tension = inversionBaseTension(params_, p, load, 0.5 * r_s * std::max(0.0, omega));
        const bool breaks_away = tau0 - m.coulomb_nm > inversionBaseTension(params_, p, load, 0.0) * r_s;
        if (omega < 0.0 || (omega == 0.0 && !breaks_away)) {
          stop();
        } else if (retractionBuckles(params_, p, load.length_m, in.curvature_per_m,
                                     tension - std::max(0.0, growthBaseTension(params_, p, load, 0.0)))) {
          stop();
          mode.buckled = true;
        }
      }
    } else {
      // Taut again once the slack is used up and still shrinking (at the instant of going slack
      // it is zero and growing).
      const double paying_rate = mode.motion != 0 ? -r_s * omega : 0.0;
      const double growing_rate = in.tip_blocked ? 0.0 : freeGrowthSpeed(params_, p, load);
      if (slack(x) <= 0.0 && paying_rate <= 2.0 * growing_rate) {
        mode.taut = true;
        x[kPaidOut] = 2.0 * x[kLength];
        changed = true;
        // Growing into the slack at spool speed: the fold slows to the spool (massless fold).
        // Winding in when the tail snaps taut: the spool stops (inelastic), then may invert.
        const bool keeps_growing = omega < 0.0 && !in.tip_blocked &&
                                   growthBaseTension(params_, p, load, -0.5 * r_s * omega) >= 0.0;
        if (keeps_growing) {
          mode.motion = -1;
        } else {
          mode.motion = 0;
          x[kSpoolSpeed] = 0.0;
        }
      } else if (mode.motion == 0) {
        if (tau0 + m.coulomb_nm < 0.0) {
          mode.motion = -1;
          changed = true;
        } else if (tau0 - m.coulomb_nm > 0.0) {
          mode.motion = 1;
          changed = true;
        }
      } else if (mode.motion * omega < 0.0 ||
                 (omega == 0.0 && !(mode.motion < 0 ? tau0 + m.coulomb_nm < 0.0 : tau0 - m.coulomb_nm > 0.0))) {
        stop();
      }
      if (mode.buckled && !mode.taut) {
        mode.buckled = false;
        changed = true;
      }
    }
    if (!changed) break;
    any = true;
  }
  return any;
}

PlantOutputs BaseStationPlant::outputs(const StateVector& x, const PlantInputs& in, const PlantMode& mode) const {
  PlantOutputs o{};
  const auto& gas = params_.gas;
  const double rt = gas.r_specific_jpkgk * gas.temperature_k;
  const double patm = gas.p_atm_pa;
  const Flows f = flows(x, in, mode);
  const Kinematics k = kinematics(x, in, mode);
  const double length = std::max(0.0, x[kLength]);
  o.p_tank_pa = x[kTank];
  double stored = (x[kTank] + patm) * tank_volume_m3_;
  for (int v = 0; v < kVolumes; ++v) {
    o.p_volume_pa[v] = x[kVolume0 + v];
    o.p_node_pa[v] = x[kNode0 + v];
    o.volume_m3[v] = v == 0 ? params_.base_volume_m3 + area_m2_ * length
                            : actuatorVolume(params_, length, x[kVolume0 + v]).volume_m3;
    o.supply_flow_kgps[v] = f.tube[v];
    stored += (x[kVolume0 + v] + patm) * o.volume_m3[v] + (x[kNode0 + v] + patm) * node_volume_m3_[v];
  }
  o.stored_mass_kg = stored / rt;
  o.growth_speed_mps = k.growth_speed;
  o.slack_m = std::max(0.0, slack(x));
  o.tail_tension_n = std::max(0.0, k.tension);
  o.motor_torque_nm = k.motor_torque;
  o.spool_radius_m = k.r_s;
  o.compressor_flow_kgps = f.compressor;
  o.leak_flow_kgps = f.leak;
  o.outflow_kgps = f.out;
  const TailLoad load = tailLoad(x, in);
  o.effective_yield_pa = effectiveYield(params_, load, o.tail_tension_n);
  o.tip_force_cap_n = tipForceCap(params_, x[kVolume0], load, o.tail_tension_n);
  return o;
}

}  // namespace vine::model::base_station
