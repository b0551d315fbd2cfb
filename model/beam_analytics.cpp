#include "model/beam_analytics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/bending_law.h"
#include "model/pouch_motor.h"

namespace vine::model {

namespace {

// Positive root of w L^2 / 2 + F L = M, written to avoid cancellation when F^2 >> 2 w M.
double rootLength(double moment_nm, double w_npm, double tip_force_n) {
  if (moment_nm <= 0.0) return 0.0;
  const double disc = std::sqrt(tip_force_n * tip_force_n + 2.0 * w_npm * moment_nm);
  return 2.0 * moment_nm / (tip_force_n + disc);
}

}  // namespace

double collapseLengthSelfWeight(double p_pa, double R_m, double w_npm, double tip_force_n) {
  return rootLength(std::numbers::pi * p_pa * R_m * R_m * R_m, w_npm, tip_force_n);
}

double wrinklingLengthSelfWeight(double p_pa, double R_m, double w_npm, double tip_force_n) {
  return rootLength(0.5 * std::numbers::pi * p_pa * R_m * R_m * R_m, w_npm, tip_force_n);
}

double axialBucklingLoad(double EI_nm2, double effective_length_m, double shear_stiffness_n, double p_pa,
                         double R_m) {
  const double pressure_force = p_pa * std::numbers::pi * R_m * R_m;
  const double euler = std::numbers::pi * std::numbers::pi * EI_nm2 / (effective_length_m * effective_length_m);
  const double engesser = euler / (1.0 + euler / (shear_stiffness_n + pressure_force));
  return std::min(engesser, pressure_force);
}

double axialBucklingLoad(const RobotDescription& d, double p_pa, double length_m) {
  constexpr double kShearFactor = 0.5;   // thin tube (notes 3.2)
  constexpr double kPoisson = 0.4;       // polymer film / coated fabric, assumption
  const double shear_modulus = d.wall_material.youngs_modulus_pa / (2.0 * (1.0 + kPoisson));
  const double shear_area = 2.0 * std::numbers::pi * d.body_radius_m * d.wall_thickness_m;
  const BendingLaw law(d);
  return axialBucklingLoad(law.preWrinkleStiffness(p_pa), 2.0 * length_m, kShearFactor * shear_modulus * shear_area,
                           p_pa, d.body_radius_m);
}

double eccentricKinkLoad(double p_pa, double R_m, double eccentricity_m) {
  return 0.5 * std::numbers::pi * p_pa * R_m * R_m * R_m / eccentricity_m;
}

double frictionLimitedSteeredLength(const RobotDescription& d, double p_a_pa, double p_body_pa, double tail_tension_n,
                                    double mu, double w_npm) {
  const SteeringActuators act(d);
  const double moment_nm =
      act.section(Eigen::Vector2d::Zero(), {p_a_pa, 0.0, 0.0}, p_body_pa, tail_tension_n).actuator_moment_nm.norm();
  return 2.0 * std::sqrt(moment_nm / (mu * w_npm));
}

}  // namespace vine::model
