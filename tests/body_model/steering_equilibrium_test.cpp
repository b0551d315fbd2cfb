#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "model/bending_law.h"
#include "model/pouch_motor.h"
#include "model/steering_equilibrium.h"

namespace vine::model {
namespace {

constexpr double kPi = std::numbers::pi;

struct TableRow {
  const char* name;
  RobotDescription desc;
  double kappa_at_ratio_1;  // notes 4.4 table [1/m]
};

RobotDescription withPouch(RobotDescription d, double l0) {
  d.pouch_length_m = l0;
  return d;
}

// Curvature at which one actuator's pull at the taut line balances the fully wrinkled body,
// F(p, kappa (2R + r_a)) (2R + r_a) = p pi R^3 (notes 4.3, tail slack). The body resists less than fully wrinkled
// (alpha < 1), so every equilibrium bends at least this far: a lower bound independent of the pre-wrinkle law.
// Bisection (F falls with contraction).
double tautLineBound(const RobotDescription& d, double p) {
  const SteeringActuators act(d);
  const double lever = 2.0 * d.body_radius_m + d.actuator_radius_m;
  double lo = 0.0;
  double hi = act.maxCurvature();
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (act.pouch().force(p, mid * lever) * lever > kPi * p * std::pow(d.body_radius_m, 3) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Notes 4.4 table at P_a / P = 1, single actuator, no gravity, tail slack: 2.9, 3.6, 2.2 1/m. Tolerance 30 %
// (issue 3). The table was computed with ActVine's eps_crit = 0.01 per cm, i.e. a wall that starts to wrinkle at
// kappa_w = 2 1/m for every robot, while our body law derives kappa_w = M_w / EI from the wall. Where the two walls
// are alike (kappa_w within a factor 4: the competition LDPE, 0.69 1/m) the table is a fair comparison; the
// archaeology fabric (0.5 GPa, 0.15 mm: kappa_w = 0.14 1/m) is already fully wrinkled at these curvatures in our
// law, so its equilibrium sits on the taut-line bound (checked: within 5 % above it) and the table's 2.2 1/m,
// which needs a barely wrinkled body, is printed only. The laws are not fitted to the table.
TEST(SteeringEquilibrium, SingleActuatorRatioOneMatchesNotesTable) {
  const TableRow rows[] = {
      {"competition L0=3cm", withPouch(competitionRobot(), 0.03), 2.9},
      {"competition L0=5cm", withPouch(competitionRobot(), 0.05), 3.6},
      {"archaeology L0=5cm", withPouch(archaeologyRobot(), 0.05), 2.2},
  };
  constexpr double kTableWrinklingCurvature = 2.0;  // 1/m: eps_crit = 0.01 per 1 cm (notes 3.3)
  int compared = 0;
  for (const auto& row : rows) {
    const double p = row.desc.pressure_max_pa;
    const Eigen::Vector2d k = equilibriumCurvature(row.desc, {p, 0.0, 0.0}, p, 0.0);
    const double bound = tautLineBound(row.desc, p);
    EXPECT_GT(k.norm(), bound) << row.name;
    const double kappa_w = BendingLaw(row.desc).wrinklingCurvature(p);
    if (kappa_w > kTableWrinklingCurvature / 4.0) {
      EXPECT_NEAR(k.norm(), row.kappa_at_ratio_1, 0.30 * row.kappa_at_ratio_1) << row.name;
      ++compared;
    } else {
      EXPECT_LT(k.norm(), 1.05 * bound) << row.name;
    }
    // Bends toward the pressurised actuator (psi_0 = 0): direction to 1e-6 rad of bisection accuracy.
    EXPECT_NEAR(std::atan2(k.y(), k.x()), 0.0, 1e-6) << row.name;
    // Cross-check: the net moment vanishes there (to 1e-6 M_c; bisection converges to round-off).
    const SteeringActuators act(row.desc);
    EXPECT_NEAR(act.netMoment(k, {p, 0.0, 0.0}, p, 0.0).norm(), 0.0, 1e-6 * kPi * p * std::pow(row.desc.body_radius_m, 3))
        << row.name;
    std::printf("%s: kappa(P_a/P = 1) = %.3f 1/m (notes 4.4: %.1f; taut-line bound %.3f; kappa_w %.2f)\n",
                row.name, k.norm(), row.kappa_at_ratio_1, bound, kappa_w);
  }
  EXPECT_EQ(compared, 2);
}

TEST(SteeringEquilibrium, MonotoneInPressureRatioAndBounded) {
  for (const RobotDescription& d : {competitionRobot(), archaeologyRobot()}) {
    const double p = d.pressure_max_pa;
    const SteeringActuators act(d);
    double prev = 0.0;
    for (double ratio : {0.05, 0.25, 0.5, 1.0, 1.5, 2.0, 3.0}) {
      const double k = equilibriumCurvature(d, {ratio * p, 0.0, 0.0}, p, 0.0).norm();
      EXPECT_GT(k, prev) << d.name << " " << ratio;
      EXPECT_LT(k, act.maxCurvature()) << d.name << " " << ratio;  // geometric bound eps_max / (2R + r_a)
      prev = k;
    }
  }
}

TEST(SteeringEquilibrium, EqualPressuresStayStraight) {
  const RobotDescription d = competitionRobot();
  for (double pa : {0.0, 3e3, 14e3}) {
    EXPECT_EQ(equilibriumCurvature(d, {pa, pa, pa}, 14e3, 0.0).norm(), 0.0) << pa;
  }
  // A common mode added to the same difference bends in the same direction, by symmetry.
  const Eigen::Vector2d k1 = equilibriumCurvature(d, {7e3, 0.0, 0.0}, 14e3, 0.0);
  const Eigen::Vector2d k2 = equilibriumCurvature(d, {10e3, 3e3, 3e3}, 14e3, 0.0);
  EXPECT_NEAR(std::atan2(k2.y(), k2.x()), std::atan2(k1.y(), k1.x()), 1e-6);
  EXPECT_GT(k2.norm(), 0.0);
}

TEST(SteeringEquilibrium, TwoActuatorsBendBetweenThemAndSymmetryHolds) {
  const RobotDescription d = competitionRobot();
  // Actuators 0 and 1 (0 and 120 deg) equally pressurised: by mirror symmetry the bend is at 60 deg.
  const Eigen::Vector2d k = equilibriumCurvature(d, {7e3, 7e3, 0.0}, 14e3, 0.0);
  EXPECT_NEAR(std::atan2(k.y(), k.x()), kPi / 3.0, 1e-6);
  // Rotating the pressure pattern by 120 deg rotates the equilibrium by 120 deg.
  const Eigen::Vector2d a = equilibriumCurvature(d, {9e3, 2e3, 0.0}, 14e3, 0.0);
  const Eigen::Vector2d b = equilibriumCurvature(d, {0.0, 9e3, 2e3}, 14e3, 0.0);
  const double c = std::cos(2.0 * kPi / 3.0);
  const double s = std::sin(2.0 * kPi / 3.0);
  EXPECT_NEAR(b.x(), c * a.x() - s * a.y(), 1e-6);  // bisection accuracy
  EXPECT_NEAR(b.y(), s * a.x() + c * a.y(), 1e-6);
  // The bend leans toward the more pressurised actuator 0 (between 0 and 60 deg).
  const double phi = std::atan2(a.y(), a.x());
  EXPECT_GT(phi, 0.0);
  EXPECT_LT(phi, kPi / 3.0);
}

}  // namespace
}  // namespace vine::model
