// operator_args: the keyword arguments of Simulation.set_operator and
// Simulation.set_commands, checked and turned into the C++ values (an
// OperatorState, a CommandOverride). Arguments left None keep what `held`
// had (set_operator) or leave the channel to the controller (set_commands).
// Bad values raise ValueError (std::invalid_argument) naming the argument.
//
// Units: knob and slider as fractions of travel [0, 1]; direction "grow" /
// "retract" (or the paper's d = -1 / +1); quaternion (w, x, y, z), unit;
// bend (angle_rad in [0, pi], plane_rad) as in teleop scripts; aim a dict
// {point_m: (x, y, z) [m], gain [rad/rad] > 0, max_bend_rad in (0, pi]};
// pressures gauge [Pa]; motor voltage [V], + = retraction.
#pragma once

#include <pybind11/pybind11.h>

#include "scenes/teleop.h"
#include "sim/twin/command_override.h"

namespace vine::python {

scenes::OperatorState operatorFromArgs(scenes::OperatorState held, const pybind11::object& knob,
                                       const pybind11::object& slider, const pybind11::object& direction,
                                       const pybind11::object& quaternion, const pybind11::object& bend,
                                       const pybind11::object& aim, const pybind11::object& estop);

sim::CommandOverride commandsFromArgs(const pybind11::object& p_body_pa, const pybind11::object& p_act_pa,
                                      const pybind11::object& motor_v);

// The operator state as set_operator's keywords (for Simulation.operator).
pybind11::dict operatorAsDict(const scenes::OperatorState& state);

}  // namespace vine::python
