#include "scenes/teleop.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace vine::scenes {

namespace {

Eigen::Quaterniond toEigen(const controller::Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
controller::Quaternion fromEigen(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

// Index of the last keyframe at or before t that sets the channel; the first
// keyframe sets every channel (loader invariant), so this always exists.
template <class Get>
std::size_t lastSet(const std::vector<Keyframe>& kf, double t_s, Get get) {
  std::size_t found = 0;
  for (std::size_t i = 0; i < kf.size() && kf[i].t_s <= t_s; ++i) {
    if (get(kf[i]).has_value()) found = i;
  }
  return found;
}

// Next keyframe after `from` that sets the channel, or `from` if none.
template <class Get>
std::size_t nextSet(const std::vector<Keyframe>& kf, std::size_t from, Get get) {
  for (std::size_t i = from + 1; i < kf.size(); ++i) {
    if (get(kf[i]).has_value()) return i;
  }
  return from;
}

template <class Get>
double scalarChannel(const TeleopScript& s, double t_s, Get get) {
  const std::size_t a = lastSet(s.keyframes, t_s, get);
  const double va = *get(s.keyframes[a]);
  if (s.interpolation == Interpolation::Hold) return va;
  const std::size_t b = nextSet(s.keyframes, a, get);
  if (b == a) return va;
  const double ta = s.keyframes[a].t_s;
  const double tb = s.keyframes[b].t_s;
  const double u = (t_s - ta) / (tb - ta);
  return va + (*get(s.keyframes[b]) - va) * u;
}

int toCount(double fraction, int adc_max_count) {
  return static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * adc_max_count));
}

}  // namespace

OperatorState sample(const TeleopScript& script, double t_s) {
  OperatorState s;
  s.pressure_knob = scalarChannel(script, t_s, [](const Keyframe& k) { return k.pressure_knob; });
  s.speed_slider = scalarChannel(script, t_s, [](const Keyframe& k) { return k.speed_slider; });
  const auto& kf = script.keyframes;
  s.direction = *kf[lastSet(kf, t_s, [](const Keyframe& k) { return k.direction; })].direction;
  s.estop = *kf[lastSet(kf, t_s, [](const Keyframe& k) { return k.estop; })].estop;

  // The joystick channel is set by a bend (quaternion) or by an aim.
  const auto getStick = [](const Keyframe& k) {
    return (k.joystick || k.aim) ? std::optional<int>(0) : std::nullopt;
  };
  const std::size_t a = lastSet(kf, t_s, getStick);
  if (kf[a].aim) {
    s.aim = kf[a].aim;
    return s;
  }
  s.joystick = *kf[a].joystick;
  if (script.interpolation == Interpolation::Linear) {
    const std::size_t b = nextSet(kf, a, getStick);
    if (b != a && kf[b].joystick) {
      const double u = (t_s - kf[a].t_s) / (kf[b].t_s - kf[a].t_s);
      s.joystick = fromEigen(toEigen(*kf[a].joystick).slerp(u, toEigen(*kf[b].joystick)).normalized());
    }
  }
  return s;
}

controller::Quaternion aimJoystick(const Aim& aim, const OperatorView& view) {
  const Eigen::Vector3d h = view.tip_direction.normalized();
  const Eigen::Vector3d d = aim.point_m - view.tip_position_m;
  const Eigen::Vector3d d_perp = d - d.dot(h) * h;
  // Heading error: angle between the tip's heading and the line to the point (pi when it lies behind).
  const double error_rad = std::atan2(d_perp.norm(), d.dot(h));
  const double bend_rad = std::min(aim.max_bend_rad, aim.gain * error_rad);
  const Eigen::Vector3d left = view.base_orientation * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d up = view.base_orientation * Eigen::Vector3d::UnitZ();
  // Plane 0 = left, 90 = down, 180 = right, 270 = up (Aim): direction = cos(phi) left - sin(phi) up.
  const double phi_rad = std::atan2(-d_perp.dot(up), d_perp.dot(left));
  return controller::bendQuaternion(bend_rad, phi_rad);
}

controller::ControllerInput toControllerInput(const OperatorState& state, int adc_max_count,
                                              const OperatorView& view) {
  OperatorState s = state;
  if (s.aim) s.joystick = aimJoystick(*s.aim, view);
  controller::ControllerInput in{};
  in.r_p = toCount(s.pressure_knob, adc_max_count);
  in.r_m = toCount(s.speed_slider, adc_max_count);
  in.direction = s.direction == Direction::Grow ? -1 : +1;
  in.q_w = s.joystick.w;
  in.q_x = s.joystick.x;
  in.q_y = s.joystick.y;
  in.q_z = s.joystick.z;
  in.estop = s.estop;
  in.encoder_count = 0;
  return in;
}

controller::ControllerInput sample(const RecordedLog& log, double t_s) {
  // Rows are sorted; upper_bound finds the first row after t.
  const auto it = std::upper_bound(log.samples.begin(), log.samples.end(), t_s,
                                   [](double t, const LogSample& r) { return t < r.t_s; });
  const LogSample& r = it == log.samples.begin() ? log.samples.front() : *(it - 1);
  controller::ControllerInput in{};
  in.r_p = r.r_p;
  in.r_m = r.r_m;
  in.direction = r.d;
  in.q_w = r.q_w;
  in.q_x = r.q_x;
  in.q_y = r.q_y;
  in.q_z = r.q_z;
  in.estop = r.estop;
  in.encoder_count = 0;
  return in;
}

controller::ControllerInput Teleop::sample(double t_s, int adc_max_count, const OperatorView& view) const {
  if (const auto* script = std::get_if<TeleopScript>(&input)) {
    return toControllerInput(scenes::sample(*script, t_s), adc_max_count, view);
  }
  return scenes::sample(std::get<RecordedLog>(input), t_s);
}

double Teleop::endTime() const {
  if (const auto* script = std::get_if<TeleopScript>(&input)) return script->keyframes.back().t_s;
  return std::get<RecordedLog>(input).samples.back().t_s;
}

}  // namespace vine::scenes
