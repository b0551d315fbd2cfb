// teleop: what an operator does, as a function of time, in the two forms of
// SPEC "Operator input": a keyframe script (YAML) or a recorded log (CSV of
// the raw readings the controller sees). Both evaluate to the controller's
// raw input, so a run cannot tell where its input came from.
//
// Units: t [s]; knob and slider fractions 0-1 in scripts, 10-bit ADC counts
// in logs and in the evaluated input; joystick as a unit quaternion (w
// scalar) in the convention of controller/joystick.h; positions [m], world
// frame; angles [rad]. Value types.
//
// A script's joystick is either a fixed bend or an aim: the operator, who
// sees the tip (the paper's competition operator had line of sight), bends
// the joystick toward a world point, in proportion to how far the tip's
// heading is off it. The aim is evaluated from the tip the twin shows at that
// control period, so the joystick readings, not the script, are what a
// --record log keeps; replaying the log gives the same run.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Geometry>

#include "controller/io.h"
#include "controller/joystick.h"

namespace vine::scenes {

enum class Direction { Grow, Retract };  // the paper's d = -1 / +1
enum class Interpolation { Hold, Linear };

// Steering toward a point. Bend angle = min(max_bend, gain x heading error),
// in the plane that turns the tip toward the point. The operator maps world
// directions to the joystick's bending plane as learned on this twin, in the
// robot base's frame: plane 0 bends toward base +y (left), 90 down, 180
// right, 270 up.
struct Aim {
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // target, world [m]
  double gain = 1.0;                                  // joystick bend per heading error [rad/rad], > 0
  double max_bend_rad = 0.0;                          // the operator's joystick limit [rad], in (0, pi]
};

// What the operator sees: the tip and the base the body grows from.
struct OperatorView {
  Eigen::Vector3d tip_position_m = Eigen::Vector3d::Zero();     // world [m]
  Eigen::Vector3d tip_direction = Eigen::Vector3d::UnitX();     // unit, world
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();  // base -> world
};

// Joystick quaternion an aiming operator holds, given what they see.
controller::Quaternion aimJoystick(const Aim& aim, const OperatorView& view);

// The operator's controls at one instant, as fractions of travel.
struct OperatorState {
  double pressure_knob = 0.0;   // main-pressure knob [0-1]
  double speed_slider = 0.0;    // motor-speed slider [0-1]
  Direction direction = Direction::Grow;
  controller::Quaternion joystick{1.0, 0.0, 0.0, 0.0};  // unit; identity = straight (unused while aiming)
  std::optional<Aim> aim;                               // set: the joystick follows aimJoystick()
  bool estop = false;
};

// One keyframe: each channel is optional ("keep what it was").
struct Keyframe {
  double t_s = 0.0;
  std::string name;  // optional, for --set addressing
  std::optional<double> pressure_knob;
  std::optional<double> speed_slider;
  std::optional<Direction> direction;
  std::optional<controller::Quaternion> joystick;  // bend/plane angles converted at load
  std::optional<Aim> aim;                          // exclusive with joystick: both set the joystick channel
  std::optional<bool> estop;
};

// Keyframes sorted by strictly increasing t_s, the first at t_s = 0 and
// setting every channel (the loader checks both).
struct TeleopScript {
  std::string name;
  Interpolation interpolation = Interpolation::Hold;
  std::vector<Keyframe> keyframes;
};

// One CSV row: the controller's raw readings (SPEC column order).
struct LogSample {
  double t_s = 0.0;
  int r_p = 0;   // [count] 0..1023
  int r_m = 0;   // [count] 0..1023
  int d = -1;    // -1 grow, +1 retract
  double q_w = 1.0, q_x = 0.0, q_y = 0.0, q_z = 0.0;
  bool estop = false;
};

// Rows sorted by strictly increasing t_s >= 0. Between rows the last
// reading holds (a log is what was sampled, not a curve); before the first
// row, the first row holds.
struct RecordedLog {
  std::vector<LogSample> samples;
};

// Operator state at time t. Hold: each channel keeps the value of the last
// keyframe at or before t that set it. Linear: continuous channels (knob,
// slider, joystick by slerp) interpolate between the keyframes that set them;
// direction and e-stop always hold. After the last keyframe, values hold.
// An aim holds until a keyframe sets a bend or another aim; the joystick
// does not slerp into or out of an aim (the operator reacts at once).
OperatorState sample(const TeleopScript& script, double t_s);

// Raw readings an ADC of `adc_max_count` full scale would give for a state:
// counts rounded to nearest, d = -1 for Grow; an aim is resolved with view.
controller::ControllerInput toControllerInput(const OperatorState& s, int adc_max_count, const OperatorView& view);

// Log reading at time t (hold of the last row at or before t).
controller::ControllerInput sample(const RecordedLog& log, double t_s);

struct Teleop {
  std::string source_path;
  std::variant<TeleopScript, RecordedLog> input;

  // The raw input for the controller at t; encoder_count is left 0 (the
  // caller fills in the sensed encoder). view: what the operator sees (read
  // only by an aiming script).
  controller::ControllerInput sample(double t_s, int adc_max_count, const OperatorView& view) const;
  // Time of the last keyframe / row [s].
  double endTime() const;
};

}  // namespace vine::scenes
