#include "model/base_station/growth_law.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "model/beam_analytics.h"
#include "model/tail_tension.h"

namespace vine::model::base_station {

double bodyArea(const BaseStationParams& p) {
  return std::numbers::pi * p.robot.body_radius_m * p.robot.body_radius_m;
}

double freeGrowthSpeed(const BaseStationParams& p, double p_body_pa, const TailLoad& load) {
  const double a = bodyArea(p);
  const double excess = p_body_pa - load.tip_contact_n / a - p.growth.yield_pa -
                        2.0 * p.growth.tail_drag_npm * load.length_m / a;
  return p.growth.fluidity_mpspa * std::max(0.0, excess);
}

double growthBaseTension(const BaseStationParams& p, double p_body_pa, const TailLoad& load, double v_mps) {
  const double a = bodyArea(p);
  const double tip = 0.5 * a * (p_body_pa - load.tip_contact_n / a - p.growth.yield_pa - v_mps / p.growth.fluidity_mpspa);
  return (tip - p.growth.tail_drag_npm * load.length_m) * std::exp(-p.growth.capstan_mu * load.turning_angle_rad);
}

double inversionBaseTension(const BaseStationParams& p, double p_body_pa, const TailLoad& load, double w_mps) {
  const double a = bodyArea(p);
  const double tip = 0.5 * a * (std::max(0.0, p_body_pa) + w_mps / p.growth.fluidity_mpspa) + p.growth.inversion_loss_n;
  return tip * std::exp(p.growth.capstan_mu * load.turning_angle_rad) + p.growth.tail_drag_npm * load.length_m;
}

double effectiveYield(const BaseStationParams& p, const TailLoad& load, double base_tension_n) {
  const double a = bodyArea(p);
  const TailFriction friction{p.growth.capstan_mu, p.growth.tail_drag_npm};
  return p.growth.yield_pa + (2.0 / a) * tailTensionAt(friction, TailSlide::kGrowing, base_tension_n,
                                                       load.turning_angle_rad, load.length_m);
}

double tipForceCap(const BaseStationParams& p, double p_body_pa, const TailLoad& load, double base_tension_n) {
  return bodyArea(p) * std::max(0.0, p_body_pa - effectiveYield(p, load, base_tension_n));
}

double arcSagitta(double curvature_per_m, double length_m) {
  const double k = std::abs(curvature_per_m);
  if (k * length_m < 1e-6) return 0.125 * k * length_m * length_m;  // small-angle limit k L^2 / 8
  // A chord cannot be longer than the arc allows: beyond half a turn the farthest point is 2/k.
  const double half = std::min(0.5 * k * length_m, std::numbers::pi);
  return (1.0 - std::cos(half)) / k;
}

bool retractionBuckles(const BaseStationParams& p, double p_body_pa, double length_m, double curvature_per_m,
                       double base_tension_n) {
  if (length_m <= 0.0 || base_tension_n <= 0.0) return false;
  const double p_eff = std::max(0.0, p_body_pa);
  const double euler = axialBucklingLoad(p.robot, p_eff, length_m);
  const double h = arcSagitta(curvature_per_m, length_m);
  const double kink = h > 0.0 ? eccentricKinkLoad(p_eff, p.robot.body_radius_m, h)
                              : std::numeric_limits<double>::infinity();
  return base_tension_n >= std::min(euler, kink);
}

}  // namespace vine::model::base_station
