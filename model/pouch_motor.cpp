#include "model/pouch_motor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vine::model {

namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;
constexpr int kNewtonIterations = 60;      // safeguarded; quadratic convergence ends in < 8 in practice
constexpr int kAxialIterations = 80;       // Illinois false position on the axial balance (~10 in practice)

// Safeguarded Newton for an increasing f on [lo, hi] with f(lo) <= 0 <= f(hi); f returns {value, derivative}.
template <class F>
double increasingRoot(F f, double lo, double hi, double start) {
  double t = std::clamp(start, lo, hi);
  for (int it = 0; it < kNewtonIterations; ++it) {
    const auto [v, dv] = f(t);
    if (v == 0.0) return t;
    if (v < 0.0) lo = t; else hi = t;
    const double next = dv > 0.0 ? t - v / dv : 0.5 * (lo + hi);
    const double stepped = (next <= lo || next >= hi) ? 0.5 * (lo + hi) : next;  // Newton left the bracket: bisect
    // Quadratic convergence: a step below 1e-13 rad leaves an error at round-off.
    const bool converged = std::abs(stepped - t) < 1e-13;
    t = stepped;
    if (converged || hi - lo < 1e-15) break;
  }
  return t;
}

}  // namespace

// Why the film's stretch, and not the notes' cap theta >= theta_min = 0.3 rad: the ideal pouch law is unbounded at
// zero contraction (F ~ p w L0 / theta), and the cap was an unmeasured number that alone set the blocked force
// (52 N at 14 kPa for the competition robot, a moment on a straight section of 2.9 x its collapse moment). What
// really bounds it is that an inflated face cannot be flat: each face is a circular arc of radius rho carrying the
// membrane tension n = p rho (Laplace), which stretches the film by e = n / (E t). With the arc length
// L0 (1 + e) = 2 rho theta, e = a (1 + e) / theta with a = p L0 / (2 E t), i.e. 1 + e = theta / (theta - a). The
// chord along the pull is 2 rho sin(theta) = L0 sin(theta) / (theta - a), and the two faces pull on the seal with
// 2 n w cos(theta) = p w L0 cos(theta) / (theta - a). At zero contraction sin(theta_0) = theta_0 - a, so
// theta_0 ~ (6 a)^(1/3) = (3 p L0 / (E t))^(1/3): 0.50 rad and 30 N for the competition robot at 14 kPa (LDPE,
// 0.05 mm, L0 = 3 cm), growing as p^(2/3). Both forms reduce to Niiyama's for a -> 0.
PouchMotor::PouchMotor(double width_m, double length_m, double film_thickness_m, double film_modulus_pa)
    : width_m_(width_m), length_m_(length_m), film_rigidity_npm_(film_thickness_m * film_modulus_pa) {}

double PouchMotor::idealContraction(double theta_rad) {
  const double t = std::clamp(theta_rad, 0.0, kHalfPi);
  if (t < 1e-4) return t * t / 6.0;  // series of 1 - sin(t)/t; avoids cancellation
  return 1.0 - std::sin(t) / t;
}

double PouchMotor::idealMaxContraction() { return 1.0 - 2.0 / std::numbers::pi; }

double PouchMotor::idealHalfAngle(double eps) {
  if (eps <= 0.0) return 0.0;
  if (eps >= idealMaxContraction()) return kHalfPi;
  const auto f = [&](double t) {
    const double df = t < 1e-4 ? t / 3.0 : (std::sin(t) - t * std::cos(t)) / (t * t);  // d eps / d theta
    return std::pair{idealContraction(t) - eps, df};
  };
  return increasingRoot(f, 0.0, kHalfPi, std::sqrt(6.0 * eps));  // eps ~ theta^2 / 6
}

double PouchMotor::filmCompliance(double p_a_pa) const {
  return std::max(0.0, p_a_pa) * length_m_ / (2.0 * film_rigidity_npm_);
}

double PouchMotor::maxContraction(double p_a_pa) const {
  const double a = filmCompliance(p_a_pa);
  return a < kHalfPi - 1.0 ? 1.0 - 1.0 / (kHalfPi - a) : 0.0;
}

PouchMotor::Inflation PouchMotor::inflation(double p_a_pa) const {
  Inflation in;
  in.pressure_pa = p_a_pa;
  in.compliance_rad = filmCompliance(p_a_pa);
  in.max_contraction = maxContraction(p_a_pa);
  const double a = in.compliance_rad;
  if (!(a < kHalfPi - 1.0)) {
    in.flat_half_angle_rad = kHalfPi;  // a film this soft balloons: the pouch cannot shorten at all
    return in;
  }
  // theta_0: theta - sin(theta) = a (increasing), ~ (6 a)^(1/3).
  const auto flat = [&](double t) { return std::pair{t - std::sin(t) - a, 1.0 - std::cos(t)}; };
  in.flat_half_angle_rad = a > 0.0 ? increasingRoot(flat, 0.0, kHalfPi, std::cbrt(6.0 * a)) : 0.0;
  return in;
}

double PouchMotor::halfAngle(const Inflation& in, double eps) const {
  const double a = in.compliance_rad;
  const double theta0 = in.flat_half_angle_rad;
  if (theta0 >= kHalfPi) return kHalfPi;
  if (eps <= 0.0) return theta0;
  if (eps >= in.max_contraction) return kHalfPi;
  // eps(theta) = 1 - sin(theta) / (theta - a), increasing on [theta_0, pi/2]; the film makes the angle for a given
  // contraction larger than the ideal one, which therefore starts Newton from below.
  const auto f = [&](double t) {
    const double d = t - a;
    return std::pair{1.0 - std::sin(t) / d - eps, (std::sin(t) - d * std::cos(t)) / (d * d)};
  };
  return increasingRoot(f, theta0, kHalfPi, std::max(theta0, idealHalfAngle(eps)));
}

double PouchMotor::halfAngle(double p_a_pa, double eps) const { return halfAngle(inflation(p_a_pa), eps); }

double PouchMotor::force(const Inflation& in, double eps) const {
  if (in.pressure_pa <= 0.0) return 0.0;
  const double t = halfAngle(in, std::max(0.0, eps));
  if (t >= kHalfPi) return 0.0;
  return in.pressure_pa * width_m_ * length_m_ * std::cos(t) / (t - in.compliance_rad);
}

double PouchMotor::force(double p_a_pa, double eps) const {
  return p_a_pa <= 0.0 ? 0.0 : force(inflation(p_a_pa), eps);
}

double PouchMotor::blockedForce(double p_a_pa) const { return force(p_a_pa, 0.0); }

SteeringActuators::SteeringActuators(const RobotDescription& d)
    : radius_m_(d.body_radius_m),
      actuator_radius_m_(d.actuator_radius_m),
      directions_{},
      pouch_(pouchWidth(d), d.pouch_length_m, d.actuator_wall_thickness_m, d.actuator_film_modulus_pa),
      bending_(d) {
  for (std::size_t i = 0; i < 3; ++i) {
    directions_[i] = Eigen::Vector2d(std::cos(d.actuator_angles_rad[i]), std::sin(d.actuator_angles_rad[i]));
  }
}

// Taut-line geometry of notes 4.3: the wall opposite the bend direction, at -R u_phi, keeps its length; an actuator
// whose centre lies a distance R + (R + r_a) cos(psi_i - phi) from that line on the concave side shortens by that
// distance times the curvature. (Lever 2R + r_a for the actuator facing the bend, not the cruder 2R.)
double SteeringActuators::bendContraction(int i, const Eigen::Vector2d& kappa_vec) const {
  return kappa_vec.norm() * radius_m_ +
         (radius_m_ + actuator_radius_m_) * kappa_vec.dot(directions_[static_cast<std::size_t>(i)]);
}

double SteeringActuators::maxCurvature() const {
  return PouchMotor::idealMaxContraction() / (2.0 * radius_m_ + actuator_radius_m_);
}

double SteeringActuators::wallPretension(double p_body_pa, double tail_tension_n) const {
  return std::max(0.0, bending_.pressureTension(p_body_pa) - std::max(0.0, tail_tension_n));
}

// The law, and why:
// * Torque law of notes 4.6, not the rest-angle law: the moment follows from the pouch forces at the strains the
//   current curvature imposes, so external loads and gravity simply add and kinking past collapse emerges.
// * The wall's axial balance. The pressure end-load p pi R^2 is carried by the wall's axial tension, by the inverted
//   tail inside (tension T) and by the actuators' pull (which compresses the body): N_w = p pi R^2 - T - sum F_i.
//   A membrane carries no compression, so N_w >= 0: where the pouches' pull at the imposed strains would exceed the
//   pre-tension N_0 = p pi R^2 - T, the section shortens axially by wrinkling (eps_ax, common to all three) until
//   sum F_i(kappa d_i + eps_ax) = N_0. This bounds the moment a held, straight section sees to N_0 (R + r_a) and
//   leaves free-space curvature alone (there the pouch forces at balance, ~10 N, are below N_0). Common mode counts:
//   equal pressures pull too, shortening the body, and stiffen a bent section (the convex-side pouches, less
//   contracted, pull harder), which is the co-contraction the paper's controller avoids by keeping one actuator
//   near zero.
// * Moments about the centreline: tension F_i at lever (R + r_a) along u_i, against the body's law at the wall
//   tension N_w (BendingLaw: M_w = N_w R / 2, M_c = N_w R, Comer & Levy). At collapse this is the taut-line balance
//   of notes 4.3, F (2R + r_a) = (p pi R^2 - T) R, so the two moment references of notes 4.6 agree.
SectionLoad SteeringActuators::section(const Eigen::Vector2d& kappa_vec, const std::array<double, 3>& p_act_pa,
                                       double p_body_pa, double tail_tension_n) const {
  const double n0 = wallPretension(p_body_pa, tail_tension_n);
  std::array<double, 3> bend{};
  std::array<PouchMotor::Inflation, 3> inflated{};
  for (int i = 0; i < 3; ++i) {
    bend[static_cast<std::size_t>(i)] = bendContraction(i, kappa_vec);
    inflated[static_cast<std::size_t>(i)] = pouch_.inflation(p_act_pa[static_cast<std::size_t>(i)]);
  }
  const auto pull = [&](double eps_ax) {
    double f = 0.0;
    for (std::size_t i = 0; i < 3; ++i) f += pouch_.force(inflated[i], bend[i] + eps_ax);
    return f;
  };
  double eps_ax = 0.0;
  if (pull(0.0) > n0) {
    // g(e) = pull(e) - N_0 decreases from > 0 to -N_0 <= 0 at e_hi, where every pouch is at its maximum contraction.
    double lo = 0.0;
    double hi = 0.0;
    for (std::size_t i = 0; i < 3; ++i) hi = std::max(hi, inflated[i].max_contraction - bend[i]);
    double g_lo = pull(lo) - n0;
    double g_hi = -n0;
    const double tolerance = 1e-10 * (n0 + 1.0);
    int side = 0;
    for (int it = 0; it < kAxialIterations && hi - lo > 1e-14; ++it) {
      const double e = (g_hi == g_lo) ? 0.5 * (lo + hi) : lo + g_lo * (hi - lo) / (g_lo - g_hi);
      const double g = pull(e) - n0;
      if (std::abs(g) <= tolerance) {
        lo = e;
        break;
      }
      // Illinois: halve the retained end's value when the same end is kept twice, so the bracket shrinks from both.
      if (g > 0.0) {
        lo = e;
        g_lo = g;
        if (side == 1) g_hi *= 0.5;
        side = 1;
      } else {
        hi = e;
        g_hi = g;
        if (side == -1) g_lo *= 0.5;
        side = -1;
      }
    }
    eps_ax = lo;  // pull(lo) >= N_0 - tolerance: the wall is (just) taut
  }
  SectionLoad s;
  s.axial_contraction = eps_ax;
  for (std::size_t i = 0; i < 3; ++i) {
    const double f = pouch_.force(inflated[i], bend[i] + eps_ax);
    s.actuator_moment_nm += (radius_m_ + actuator_radius_m_) * f * directions_[i];
    s.actuator_tension_n += f;
  }
  s.wall_tension_n = std::max(0.0, n0 - s.actuator_tension_n);
  s.net_moment_nm = s.actuator_moment_nm;
  const double kappa = kappa_vec.norm();
  if (kappa > 0.0) s.net_moment_nm -= bending_.momentAtWallTension(kappa, s.wall_tension_n) * (kappa_vec / kappa);
  return s;
}

Eigen::Vector2d SteeringActuators::netMoment(const Eigen::Vector2d& kappa_vec, const std::array<double, 3>& p_act_pa,
                                             double p_body_pa, double tail_tension_n) const {
  return section(kappa_vec, p_act_pa, p_body_pa, tail_tension_n).net_moment_nm;
}

}  // namespace vine::model
