#include "model/bending_law.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vine::model {

namespace {

constexpr double kPi = std::numbers::pi;

// D(gamma) = sin(gamma) + (pi - gamma) cos(gamma): axial force of the taut sector per unit (E t kappa R^2 / 2),
// decreasing from pi (gamma = 0) to 0 (gamma = pi).
double taut(double g) { return std::sin(g) + (kPi - g) * std::cos(g); }

// Solve D(gamma) = pi / r for r = kappa / kappa_w >= 1 (safeguarded Newton on a monotone function).
double halfAngleFromCurvatureRatio(double r) {
  if (r <= 1.0) return 0.0;
  const double target = kPi / r;
  double lo = 0.0;
  double hi = kPi;
  // Start from the asymptotes: D ~ pi (1 - g^2/2) near 0, D ~ (pi - g)^3 / 3 near pi.
  double g = (r < 2.0) ? std::sqrt(2.0 * (1.0 - 1.0 / r)) : kPi - std::cbrt(3.0 * target);
  g = std::clamp(g, lo, hi);
  for (int it = 0; it < 60; ++it) {
    const double f = taut(g) - target;  // decreasing in g
    if (f == 0.0) break;
    if (f > 0.0) lo = g; else hi = g;
    const double df = -(kPi - g) * std::sin(g);
    const double next = (df < 0.0) ? g - f / df : 0.5 * (lo + hi);
    if (next < lo || next > hi) {
      g = 0.5 * (lo + hi);  // Newton left the bracket: bisect
      continue;
    }
    // Quadratic convergence: a step below 1e-12 rad leaves an error at round-off.
    const bool converged = std::abs(next - g) < 1e-12;
    g = next;
    if (converged) break;
  }
  return g;
}

}  // namespace

double wrinkledMomentRatio(double gamma_rad) {
  const double g = std::clamp(gamma_rad, 0.0, kPi);
  const double d = taut(g);
  // Toward gamma = pi numerator and denominator both vanish (as ~4 delta^3/3 and 4 delta^3/3): the limit is 1.
  if (d < 1e-12) return 1.0;
  return (std::sin(2.0 * g) + 2.0 * kPi - 2.0 * g) / (4.0 * d);
}

BendingLaw::BendingLaw(const RobotDescription& d)
    : radius_m_(d.body_radius_m),
      membrane_rigidity_nm2_(d.wall_material.youngs_modulus_pa * kPi * d.body_radius_m * d.body_radius_m *
                             d.body_radius_m * d.wall_thickness_m) {}

double BendingLaw::pressureTension(double p_pa) const { return p_pa > 0.0 ? kPi * p_pa * radius_m_ * radius_m_ : 0.0; }

double BendingLaw::collapseMomentAtWallTension(double wall_tension_n) const {
  return std::max(0.0, wall_tension_n) * radius_m_;
}

double BendingLaw::wrinklingMoment(double p_pa) const { return 0.5 * collapseMoment(p_pa); }

double BendingLaw::collapseMoment(double p_pa) const { return collapseMomentAtWallTension(pressureTension(p_pa)); }

double BendingLaw::preWrinkleStiffness(double p_pa) const { return stiffnessOfWall(pressureTension(p_pa)); }

// Notes 3.2 (Fichter; Le van & Wielgosz): EI_eff = E pi R^3 t + (p A) I / S; the pressure term is the wall's axial
// tension times I / S = R^2 / 2 of a thin tube, so it is N R^2 / 2 for whatever tension the wall carries, and it
// only adds stiffness while the wall is taut.
double BendingLaw::stiffnessOfWall(double wall_tension_n) const {
  return membrane_rigidity_nm2_ + std::max(0.0, wall_tension_n) * 0.5 * radius_m_ * radius_m_;
}

double BendingLaw::wrinklingCurvature(double p_pa) const { return wrinklingMoment(p_pa) / preWrinkleStiffness(p_pa); }

// Wrinkled regime. Notes 3.3 give alpha(gamma) (= M / (N R) of a tube whose wrinkled sector of half-angle gamma
// carries no axial stress and whose taut sector is linear elastic, Comer & Levy 1963) together with the kinematic
// relation cos(gamma) = 2 eps_crit / sin(theta/2) - 1 of DiffVineSimPy, i.e. in curvature form
// kappa / kappa_w = 2 / (1 + cos gamma). That relation is not the one of the membrane model that produces alpha:
// integrating the same taut-sector strain kappa R (cos(phi) + cos(gamma)) for the axial force N = p pi R^2 gives
// kappa / kappa_w = pi / (sin(gamma) + (pi - gamma) cos(gamma)). We use this consistent relation (physics wins over
// the notes): it keeps alpha(gamma) exactly as in notes 3.3, has the same limits (kappa_w at onset, kappa -> inf
// at collapse), and makes M(kappa) continuous in slope at kappa_w (the DiffVine relation doubles the slope there).
double BendingLaw::wrinkleHalfAngle(double kappa_per_m, double p_pa) const {
  if (p_pa <= 0.0) return kPi;
  return halfAngleFromCurvatureRatio(std::abs(kappa_per_m) / wrinklingCurvature(p_pa));
}

double BendingLaw::moment(double kappa_per_m, double p_pa) const {
  return momentAtWallTension(kappa_per_m, pressureTension(p_pa));
}

double BendingLaw::momentAtWallTension(double kappa_per_m, double wall_tension_n) const {
  if (wall_tension_n <= 0.0) return 0.0;  // a slack membrane: the film's own bending (E pi R^3 t) is negligible
  const double k = std::abs(kappa_per_m);
  const double ei = stiffnessOfWall(wall_tension_n);
  const double m_c = collapseMomentAtWallTension(wall_tension_n);
  const double kw = 0.5 * m_c / ei;
  if (k <= kw) return ei * k;
  return m_c * std::min(1.0, wrinkledMomentRatio(halfAngleFromCurvatureRatio(k / kw)));
}

double BendingLaw::stiffness(double kappa_per_m, double p_pa) const {
  if (p_pa <= 0.0) return 0.0;
  const double k = std::abs(kappa_per_m);
  const double kw = wrinklingCurvature(p_pa);
  if (k <= kw) return preWrinkleStiffness(p_pa);
  // dM/dkappa = M_c alpha'(gamma) / kappa'(gamma); with Nm = sin 2g + 2 pi - 2 g and D = taut(g):
  // = M_c (Nm (pi - g) - 4 sin(g) D) / (4 pi kappa_w (pi - g)), which tends to EI_eff at g = 0.
  const double g = wrinkleHalfAngle(k, p_pa);
  const double delta = kPi - g;
  if (delta < 1e-9) return 0.0;
  const double nm = std::sin(2.0 * g) + 2.0 * kPi - 2.0 * g;
  const double value = collapseMoment(p_pa) * (nm * delta - 4.0 * std::sin(g) * taut(g)) / (4.0 * kPi * kw * delta);
  return std::max(0.0, value);
}

double BendingLaw::secantStiffness(double kappa_per_m, double p_pa) const {
  const double k = std::abs(kappa_per_m);
  if (k <= wrinklingCurvature(p_pa)) return p_pa > 0.0 ? preWrinkleStiffness(p_pa) : 0.0;
  return moment(k, p_pa) / k;
}

}  // namespace vine::model
