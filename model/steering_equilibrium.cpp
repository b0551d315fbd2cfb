#include "model/steering_equilibrium.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "model/pouch_motor.h"

namespace vine::model {

namespace {

constexpr int kBisectionIterations = 55;  // bracket / 2^55 ~ 3e-17 of its size: the double-precision limit
constexpr int kDirectionSamples = 72;     // 5 degree scan for the bend direction; refined by bisection

Eigen::Vector2d unit(double phi) { return {std::cos(phi), std::sin(phi)}; }

// Curvature magnitude in direction phi at which the net moment's component along phi vanishes, if any.
// At kappa -> 0 the body resists nothing; at kappa_hi every actuator within 60 deg of phi is at its maximum
// contraction (force 0) and the others pull away from phi, so the component is <= 0 there.
std::optional<double> curvatureAlong(const SteeringActuators& act, double phi, const std::array<double, 3>& p,
                                     double p_body, double tail, double kappa_hi) {
  const Eigen::Vector2d u = unit(phi);
  const double tiny = 1e-9 * kappa_hi;
  if (act.netMoment(tiny * u, p, p_body, tail).dot(u) <= 0.0) return std::nullopt;
  double lo = tiny;
  double hi = kappa_hi;
  for (int it = 0; it < kBisectionIterations; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (act.netMoment(mid * u, p, p_body, tail).dot(u) > 0.0) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

// Component of the net moment normal to phi (positive turns the bend toward larger phi), at the along-balance.
std::optional<double> sideMoment(const SteeringActuators& act, double phi, const std::array<double, 3>& p,
                                 double p_body, double tail, double kappa_hi) {
  const auto k = curvatureAlong(act, phi, p, p_body, tail, kappa_hi);
  if (!k) return std::nullopt;
  const Eigen::Vector2d n(-std::sin(phi), std::cos(phi));
  return act.netMoment(*k * unit(phi), p, p_body, tail).dot(n);
}

}  // namespace

// Method: the body moment is along the curvature, so equilibrium needs (a) the net moment's component along the
// bend direction phi to vanish (1-D bisection in kappa for each phi) and (b) the normal component to vanish.
// (b) is found by scanning phi and bisecting on a sign change from + to - (a stable equilibrium: a perturbation of
// phi is pushed back). Among several stable ones (not seen for three actuators) the largest curvature is returned.
Eigen::Vector2d equilibriumCurvature(const RobotDescription& d, const std::array<double, 3>& p_act_pa,
                                     double p_body_pa, double tail_tension_n) {
  const double p_min = std::min({p_act_pa[0], p_act_pa[1], p_act_pa[2]});
  const double p_max = std::max({p_act_pa[0], p_act_pa[1], p_act_pa[2]});
  if (!(p_max > p_min)) return Eigen::Vector2d::Zero();

  const SteeringActuators act(d);
  const double kappa_hi =
      PouchMotor::idealMaxContraction() / (1.5 * d.body_radius_m + 0.5 * d.actuator_radius_m);
  const double step = 2.0 * std::numbers::pi / kDirectionSamples;

  Eigen::Vector2d best = Eigen::Vector2d::Zero();
  std::optional<double> prev = sideMoment(act, 0.0, p_act_pa, p_body_pa, tail_tension_n, kappa_hi);
  for (int s = 1; s <= kDirectionSamples; ++s) {
    const double phi1 = step * s;
    const std::optional<double> cur = sideMoment(act, phi1, p_act_pa, p_body_pa, tail_tension_n, kappa_hi);
    if (prev && cur && *prev >= 0.0 && *cur < 0.0) {
      double lo = phi1 - step;
      double hi = phi1;
      for (int it = 0; it < kBisectionIterations; ++it) {
        const double mid = 0.5 * (lo + hi);
        const auto g = sideMoment(act, mid, p_act_pa, p_body_pa, tail_tension_n, kappa_hi);
        if (g && *g >= 0.0) lo = mid; else hi = mid;
      }
      const double phi = 0.5 * (lo + hi);
      const auto k = curvatureAlong(act, phi, p_act_pa, p_body_pa, tail_tension_n, kappa_hi);
      if (k && *k > best.norm()) best = *k * unit(phi);
    }
    prev = cur;
  }
  return best;
}

}  // namespace vine::model
