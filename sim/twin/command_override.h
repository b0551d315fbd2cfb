// CommandOverride: channels of the controller's output that the caller
// prescribes instead of the controller (a policy written in Python, measured
// inputs replayed from a log). A channel holding a value replaces the
// controller's command on that channel; an empty channel keeps the
// controller's. The controller keeps running either way (its PI integrator,
// encoder estimate and diagnostics stay its own), so handing a channel back
// does not restart the controller.
//
// Timing: the twin applies the override where it applies the controller's
// outputs, at each control period, held in between (zero-order hold).
// E-stop: the operator's switch still de-energises the solenoid and vents
// the four volumes; a prescribed motor voltage is applied as given.
//
// Units: gauge pressures [Pa], motor voltage [V] (+ = retraction). Value type.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "controller/io.h"

namespace vine::sim {

struct CommandOverride {
  std::optional<double> p_body_pa;                 // main-body regulator set-point, gauge [Pa]
  std::array<std::optional<double>, 3> p_act_pa;   // the three actuator regulators' set-points, gauge [Pa]
  std::optional<double> motor_u_v;                 // growth motor voltage [V], + = retraction

  bool empty() const;
  // The controller's output with the prescribed channels replaced.
  controller::ControllerOutput apply(controller::ControllerOutput command) const;
};

// "" when every prescribed value is one the base station can be given:
// finite, pressures >= 0 (a regulator does not pull a vacuum), |voltage| <=
// supply_v; else what is wrong.
std::string validateOverride(const CommandOverride& o, double supply_v);

}  // namespace vine::sim
