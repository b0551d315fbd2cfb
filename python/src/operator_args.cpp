#include "python/src/operator_args.h"

#include <pybind11/stl.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "controller/joystick.h"

namespace vine::python {
namespace py = pybind11;

namespace {

double finite(const py::object& o, const char* name) {
  double v = 0.0;
  try {
    v = o.cast<double>();
  } catch (const py::cast_error&) {
    throw std::invalid_argument(std::string(name) + " must be a number");
  }
  if (!std::isfinite(v)) throw std::invalid_argument(std::string(name) + " must be finite");
  return v;
}

double fraction(const py::object& o, const char* name) {
  const double v = finite(o, name);
  if (v < 0.0 || v > 1.0) throw std::invalid_argument(std::string(name) + " must be in [0, 1] (fraction of travel)");
  return v;
}

std::vector<double> numbers(const py::object& o, std::size_t n, const char* name) {
  std::vector<double> v;
  try {
    v = o.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    throw std::invalid_argument(std::string(name) + " must be a sequence of " + std::to_string(n) + " numbers");
  }
  if (v.size() != n) throw std::invalid_argument(std::string(name) + " must have " + std::to_string(n) + " values");
  for (double x : v) {
    if (!std::isfinite(x)) throw std::invalid_argument(std::string(name) + " must be finite");
  }
  return v;
}

scenes::Direction directionOf(const py::object& o) {
  if (py::isinstance<py::str>(o)) {
    const std::string s = o.cast<std::string>();
    if (s == "grow") return scenes::Direction::Grow;
    if (s == "retract") return scenes::Direction::Retract;
  } else if (py::isinstance<py::int_>(o) && !py::isinstance<py::bool_>(o)) {
    const long d = o.cast<long>();
    if (d == -1) return scenes::Direction::Grow;
    if (d == 1) return scenes::Direction::Retract;
  }
  throw std::invalid_argument("direction must be 'grow' or 'retract' (or the paper's d = -1 / +1)");
}

// As a teleop script's `quaternion`: rounding is tolerated and normalised away, more is a mistake.
controller::Quaternion unitQuaternion(const py::object& o) {
  constexpr double kNormTolerance = 1e-3;  // scenes/teleop_loader.cpp's
  const std::vector<double> q = numbers(o, 4, "quaternion");
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(n - 1.0) > kNormTolerance) {
    throw std::invalid_argument("quaternion (w, x, y, z) must have unit norm");
  }
  return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}

scenes::Aim aimOf(const py::object& o) {
  if (!py::isinstance<py::dict>(o)) {
    throw std::invalid_argument("aim must be a dict {point_m: (x, y, z), gain: ..., max_bend_rad: ...}");
  }
  const py::dict d = o.cast<py::dict>();
  for (const auto& item : d) {
    const std::string key = py::str(item.first);
    if (key != "point_m" && key != "gain" && key != "max_bend_rad") {
      throw std::invalid_argument("aim: unknown key '" + key + "' (point_m, gain, max_bend_rad)");
    }
  }
  if (!d.contains("point_m") || !d.contains("max_bend_rad")) {
    throw std::invalid_argument("aim needs point_m and max_bend_rad");
  }
  scenes::Aim aim;
  const std::vector<double> p = numbers(d["point_m"], 3, "aim point_m");
  aim.point_m = {p[0], p[1], p[2]};
  if (d.contains("gain")) aim.gain = finite(d["gain"], "aim gain");
  aim.max_bend_rad = finite(d["max_bend_rad"], "aim max_bend_rad");
  if (!(aim.gain > 0.0)) throw std::invalid_argument("aim gain must be > 0");
  if (!(aim.max_bend_rad > 0.0 && aim.max_bend_rad <= std::numbers::pi)) {
    throw std::invalid_argument("aim max_bend_rad must be in (0, pi]");
  }
  return aim;
}

std::optional<double> pressureArg(const py::object& o, const char* name) {
  if (o.is_none()) return std::nullopt;
  return finite(o, name);  // the sign and the supply are checked with the twin's limits
}

}  // namespace

scenes::OperatorState operatorFromArgs(scenes::OperatorState held, const py::object& knob, const py::object& slider,
                                       const py::object& direction, const py::object& quaternion,
                                       const py::object& bend, const py::object& aim, const py::object& estop) {
  const int sticks = static_cast<int>(!quaternion.is_none()) + static_cast<int>(!bend.is_none()) +
                     static_cast<int>(!aim.is_none());
  if (sticks > 1) throw std::invalid_argument("give one of quaternion, bend or aim: all three set the joystick");
  if (!knob.is_none()) held.pressure_knob = fraction(knob, "knob");
  if (!slider.is_none()) held.speed_slider = fraction(slider, "slider");
  if (!direction.is_none()) held.direction = directionOf(direction);
  if (!quaternion.is_none()) {
    held.joystick = unitQuaternion(quaternion);
    held.aim.reset();
  }
  if (!bend.is_none()) {
    const std::vector<double> b = numbers(bend, 2, "bend (angle_rad, plane_rad)");
    if (b[0] < 0.0 || b[0] > std::numbers::pi) throw std::invalid_argument("bend angle_rad must be in [0, pi]");
    held.joystick = controller::bendQuaternion(b[0], b[1]);
    held.aim.reset();
  }
  if (!aim.is_none()) held.aim = aimOf(aim);
  if (!estop.is_none()) {
    if (!py::isinstance<py::bool_>(estop)) throw std::invalid_argument("estop must be True or False");
    held.estop = estop.cast<bool>();
  }
  return held;
}

sim::CommandOverride commandsFromArgs(const py::object& p_body_pa, const py::object& p_act_pa,
                                      const py::object& motor_v) {
  sim::CommandOverride o;
  o.p_body_pa = pressureArg(p_body_pa, "p_body_pa");
  if (!p_act_pa.is_none()) {
    std::vector<py::object> items;
    try {
      items = p_act_pa.cast<std::vector<py::object>>();
    } catch (const py::cast_error&) {
      throw std::invalid_argument("p_act_pa must be a sequence of 3 pressures (None: that actuator's controller)");
    }
    if (items.size() != 3) throw std::invalid_argument("p_act_pa must have 3 values, one per actuator");
    static constexpr const char* kNames[3] = {"p_act_pa[0]", "p_act_pa[1]", "p_act_pa[2]"};
    for (std::size_t i = 0; i < 3; ++i) o.p_act_pa[i] = pressureArg(items[i], kNames[i]);
  }
  if (!motor_v.is_none()) o.motor_u_v = finite(motor_v, "motor_v");
  return o;
}

py::dict operatorAsDict(const scenes::OperatorState& s) {
  py::dict d;
  d["knob"] = s.pressure_knob;
  d["slider"] = s.speed_slider;
  d["direction"] = s.direction == scenes::Direction::Grow ? "grow" : "retract";
  d["quaternion"] = py::make_tuple(s.joystick.w, s.joystick.x, s.joystick.y, s.joystick.z);
  if (s.aim) {
    py::dict a;
    a["point_m"] = py::make_tuple(s.aim->point_m.x(), s.aim->point_m.y(), s.aim->point_m.z());
    a["gain"] = s.aim->gain;
    a["max_bend_rad"] = s.aim->max_bend_rad;
    d["aim"] = a;
  } else {
    d["aim"] = py::none();
  }
  d["estop"] = s.estop;
  return d;
}

}  // namespace vine::python
