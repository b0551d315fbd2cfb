#include "sim/twin/command_override.h"

#include <cmath>

namespace vine::sim {

bool CommandOverride::empty() const {
  return !p_body_pa && !p_act_pa[0] && !p_act_pa[1] && !p_act_pa[2] && !motor_u_v;
}

controller::ControllerOutput CommandOverride::apply(controller::ControllerOutput command) const {
  if (p_body_pa) command.p_cmd_body_pa = *p_body_pa;
  for (std::size_t i = 0; i < 3; ++i) {
    if (p_act_pa[i]) command.p_cmd_act_pa[i] = *p_act_pa[i];
  }
  if (motor_u_v) command.motor_u_v = *motor_u_v;
  return command;
}

std::string validateOverride(const CommandOverride& o, double supply_v) {
  const auto pressure = [](const std::optional<double>& p, const char* name) -> std::string {
    if (!p) return {};
    if (!std::isfinite(*p)) return std::string(name) + " must be finite";
    if (*p < 0.0) return std::string(name) + " must be >= 0 Pa (gauge)";
    return {};
  };
  if (auto e = pressure(o.p_body_pa, "p_body_pa"); !e.empty()) return e;
  static constexpr const char* kActNames[3] = {"p_act_pa[0]", "p_act_pa[1]", "p_act_pa[2]"};
  for (std::size_t i = 0; i < 3; ++i) {
    if (auto e = pressure(o.p_act_pa[i], kActNames[i]); !e.empty()) return e;
  }
  if (o.motor_u_v && !(std::abs(*o.motor_u_v) <= supply_v)) {
    return "motor_v must be finite and within the supply (+/- " + std::to_string(supply_v) + " V)";
  }
  return {};
}

}  // namespace vine::sim
