#include "sim/run/measured_inputs.h"

#include <cmath>

#include "scenes/schema.h"

namespace vine::sim {

namespace bs = model::base_station;

bs::Prescription measuredPrescription(const scenes::MeasuredLog& log, double t0_s, double t1_s) {
  bs::Prescription p;
  const double h = t1_s - t0_s;
  const auto ramp = [&](std::size_t v, const scenes::MeasuredChannel& c) {
    const double p0 = scenes::valueAt(log, c, t0_s);
    const double p1 = scenes::valueAt(log, c, t1_s);
    p.pressure[v] = true;
    p.p_start_pa[v] = p0;
    p.p_rate_papps[v] = (p1 - p0) / h;
  };
  ramp(0, log.p_body_pa);
  for (std::size_t i = 0; i < 3; ++i) {
    if (log.p_act_pa[i]) ramp(i + 1, *log.p_act_pa[i]);
  }
  const double t_mid = 0.5 * (t0_s + t1_s);
  if (log.motor_u_v) {
    p.drive = bs::SpoolDrive::kVoltage;
    p.motor_u_v = scenes::valueAt(log, *log.motor_u_v, t_mid);
  } else if (log.spool_omega_radps) {
    p.drive = bs::SpoolDrive::kSpeed;
    p.spool_speed_radps = scenes::valueAt(log, *log.spool_omega_radps, t_mid);
  } else {
    p.drive = bs::SpoolDrive::kFree;
  }
  return p;
}

std::optional<MeasuredLogProblem> checkMeasuredLog(const scenes::MeasuredLog& log, double supply_v,
                                                   int actuator_count) {
  for (int i = actuator_count; i < 3; ++i) {
    if (const auto& c = log.p_act_pa[static_cast<std::size_t>(i)]) {
      return MeasuredLogProblem{log.header_line, c->col,
                                c->column + ": the robot has " + std::to_string(actuator_count) + " actuator" +
                                    (actuator_count == 1 ? "" : "s")};
    }
  }
  if (!log.motor_u_v) return std::nullopt;
  const std::vector<double>& u = log.motor_u_v->values;
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (std::abs(u[i]) > supply_v) {
      return MeasuredLogProblem{log.line[i], log.motor_u_v->col,
                                log.motor_u_v->column + ": " + scenes::num(u[i]) + " V is beyond the motor supply (+/- " +
                                    scenes::num(supply_v) + " V)"};
    }
  }
  return std::nullopt;
}

}  // namespace vine::sim
