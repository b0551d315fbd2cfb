#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "model/pouch_motor.h"

namespace vine::model {
namespace {

constexpr double kPi = std::numbers::pi;

// w = 4 cm, L0 = 3 cm, P = 10 kPa: P w L0 = 12 N; film E t = 0.2 GPa x 0.05 mm = 1e4 N/m, so a = P L0 / (2 E t) = 0.015.
// Reference values from the closed forms eps = 1 - sin(theta) / (theta - a), F = 12 cos(theta) / (theta - a), with
// theta_0 solving theta - sin(theta) = a by bisection to 1e-12 (outside this code).
TEST(PouchMotor, FilmStretchHandWorkedValues) {
  const PouchMotor pm(0.04, 0.03, 0.05e-3, 0.2e9);
  EXPECT_NEAR(pm.filmCompliance(10e3), 0.015, 1e-15);
  EXPECT_NEAR(pm.halfAngle(10e3, 0.0), 0.449653531036, 1e-10);
  EXPECT_NEAR(pm.blockedForce(10e3), 24.8638794642, 1e-8);
  EXPECT_NEAR(pm.force(10e3, -0.1), pm.blockedForce(10e3), 1e-12);  // held longer than flat: still the flat value
  // theta = 1 rad: eps = 0.145714736236, F = 6.5823631172 N.
  EXPECT_NEAR(pm.halfAngle(10e3, 0.145714736236), 1.0, 1e-9);
  EXPECT_NEAR(pm.force(10e3, 0.145714736236), 6.5823631172, 1e-8);
  // Fully inflated faces (theta = pi/2): eps_max = 1 - 1 / (pi/2 - a) = 0.357242344144, no force there or beyond.
  EXPECT_NEAR(pm.maxContraction(10e3), 0.357242344144, 1e-12);
  EXPECT_EQ(pm.force(10e3, 0.36), 0.0);
  EXPECT_NEAR(pm.force(10e3, 0.357242344144 - 1e-9), 0.0, 1e-3);  // continuous into the end
  EXPECT_EQ(pm.force(0.0, 0.1), 0.0);
}

// The inextensible limit is Niiyama's law (notes 4.1): with a film 1e9 x stiffer, F(theta = 1) = 12 cos(1).
TEST(PouchMotor, StiffFilmGivesNiiyamaLaw) {
  const PouchMotor stiff(0.04, 0.03, 0.05e-3, 0.2e18);
  EXPECT_NEAR(stiff.force(10e3, 1.0 - std::sin(1.0)), 12.0 * std::cos(1.0), 1e-7);
  EXPECT_NEAR(PouchMotor::idealContraction(kPi / 2.0), 1.0 - 2.0 / kPi, 1e-15);
  for (double t : {1e-3, 0.05, 0.3, 0.8, 1.2, 1.5, kPi / 2.0}) {
    EXPECT_NEAR(PouchMotor::idealHalfAngle(PouchMotor::idealContraction(t)), t, 1e-7 + 1e-9 * t) << t;
  }
}

// Small-compliance asymptote of the blocked state (pouch_motor.cpp): theta_0 -> (6 a)^(1/3) = (3 P L0 / (E t))^(1/3),
// so the blocked force grows as P^(2/3), not linearly; the force falls monotonically with contraction.
TEST(PouchMotor, BlockedAngleAsymptoteAndMonotoneForce) {
  const PouchMotor pm(0.04, 0.03, 0.05e-3, 0.2e9);
  for (double p : {1.0, 10.0, 100.0}) {
    const double a = pm.filmCompliance(p);
    EXPECT_NEAR(pm.halfAngle(p, 0.0) / std::cbrt(6.0 * a), 1.0, 0.01) << p;
  }
  EXPECT_NEAR(pm.blockedForce(8.0) / pm.blockedForce(1.0), 4.0, 0.01 * 4.0);  // 8^(2/3) at a -> 0
  double prev = pm.blockedForce(10e3);
  for (double e = 0.01; e < 0.36; e += 0.01) {
    EXPECT_LT(pm.force(10e3, e), prev) << e;
    prev = pm.force(10e3, e);
  }
}

// Equal pressures: no moment on a straight section (round-off of the 120-degree directions), but a bent one is
// pushed back: the convex-side pouches are less contracted and pull harder (co-contraction stiffening); and the
// common mode shortens the body axially, the three pulls together exactly using up the wall's pre-tension.
TEST(SteeringActuators, EqualPressuresStraightNoMomentBentRestoring) {
  const RobotDescription d = competitionRobot();
  const SteeringActuators act(d);
  const double p = 14e3;
  const double tail = 0.5 * p * kPi * d.body_radius_m * d.body_radius_m;
  const SectionLoad straight = act.section(Eigen::Vector2d::Zero(), {p, p, p}, p, tail);
  EXPECT_NEAR(straight.actuator_moment_nm.norm(), 0.0, 1e-13);
  EXPECT_NEAR(straight.actuator_tension_n, act.wallPretension(p, tail), 1e-8);
  EXPECT_GT(straight.axial_contraction, 0.0);
  for (double phi = 0.0; phi < 2.0 * kPi; phi += kPi / 7.0) {
    const Eigen::Vector2d u(std::cos(phi), std::sin(phi));
    for (double k : {0.5, 2.0, 4.0}) {
      EXPECT_LT(act.section(k * u, {p, p, p}, p, tail).actuator_moment_nm.dot(u), 0.0) << phi << " " << k;
    }
  }
}

// The wall's axial balance: one actuator on a straight section pulls its blocked force while that is below the
// pre-tension N_0 = p pi R^2 - T, and exactly N_0 above it (the section shortens axially instead); the moment is
// that pull at lever R + r_a.
TEST(SteeringActuators, StraightSectionPullCappedByWallPretension) {
  const RobotDescription d = competitionRobot();
  const SteeringActuators act(d);
  const double p = 14e3;
  const double lever = d.body_radius_m + d.actuator_radius_m;
  for (double tail : {0.0, 0.5 * p * kPi * d.body_radius_m * d.body_radius_m}) {
    const double n0 = act.wallPretension(p, tail);
    for (double pa : {1e3, 4e3, 14e3, 21e3}) {
      const SectionLoad s = act.section(Eigen::Vector2d::Zero(), {pa, 0.0, 0.0}, p, tail);
      const double fb = act.pouch().blockedForce(pa);
      if (fb <= n0) {
        EXPECT_NEAR(s.actuator_tension_n, fb, 1e-12) << pa << " " << tail;
        EXPECT_EQ(s.axial_contraction, 0.0);
        EXPECT_NEAR(s.wall_tension_n, n0 - fb, 1e-12);
      } else {
        EXPECT_NEAR(s.actuator_tension_n, n0, 1e-8 * n0) << pa << " " << tail;
        EXPECT_GT(s.axial_contraction, 0.0);
        EXPECT_NEAR(s.wall_tension_n, 0.0, 1e-8 * n0);
      }
      EXPECT_NEAR(s.actuator_moment_nm.x(), lever * s.actuator_tension_n, 1e-12);
      EXPECT_NEAR(s.net_moment_nm.x(), s.actuator_moment_nm.x(), 1e-15);  // straight: the body resists nothing
    }
  }
  // 14 kPa on the competition robot: the blocked force (30 N) exceeds both the slack-tail and the holding-tail N_0.
  EXPECT_GT(act.pouch().blockedForce(p), act.wallPretension(p, 0.0));
}

TEST(SteeringActuators, RotatingPressuresBy120RotatesMoment) {
  const SteeringActuators act(competitionRobot());
  const Eigen::Rotation2Dd rot(2.0 * kPi / 3.0);
  const std::array<double, 3> p{9e3, 2e3, 5e3};
  const std::array<double, 3> p_rot{p[2], p[0], p[1]};  // actuator i+1 gets actuator i's pressure
  for (double phi = 0.1; phi < 2.0 * kPi; phi += kPi / 5.0) {
    for (double k : {0.0, 0.3, 1.5, 3.0}) {
      const Eigen::Vector2d kv = k * Eigen::Vector2d(std::cos(phi), std::sin(phi));
      const Eigen::Vector2d m = act.section(kv, p, 14e3, 5.0).net_moment_nm;
      const Eigen::Vector2d m_rot = act.section(rot * kv, p_rot, 14e3, 5.0).net_moment_nm;
      EXPECT_NEAR((m_rot - rot * m).norm(), 0.0, 1e-12 * (1.0 + m.norm())) << phi << " " << k;  // round-off only
    }
  }
}

TEST(SteeringActuators, SingleActuatorGeometryAndCollapseBalance) {
  const RobotDescription d = competitionRobot();
  const SteeringActuators act(d);
  const double R = d.body_radius_m;
  const double ra = d.actuator_radius_m;
  // Toward actuator 0 the lever about the taut line is 2R + r_a; opposite ones sit at R - (R + r_a)/2.
  const Eigen::Vector2d kv(2.0, 0.0);
  EXPECT_NEAR(act.bendContraction(0, kv), 2.0 * (2.0 * R + ra), 1e-15);
  EXPECT_NEAR(act.bendContraction(1, kv), 2.0 * (R - 0.5 * (R + ra)), 1e-15);
  EXPECT_NEAR(act.maxCurvature(), (1.0 - 2.0 / kPi) / (2.0 * R + ra), 1e-15);  // notes 4.4: 5.8 1/m
  EXPECT_NEAR(act.maxCurvature(), 5.8, 0.05);
  // In the fully wrinkled limit the net moment must reduce to the taut-line balance of notes 4.3,
  // F (2R + r_a) - (pA - T) R, since M_body at the wall tension pA - T - F tends to (pA - T - F) R. Reach that limit with a near-rigid wall
  // (E = 1e12 Pa: kappa_w = 1.4e-4 1/m, so at kappa = 3 1/m the wrinkled half-angle is within 0.08 rad of pi and
  // 1 - alpha ~ 0.006): the two references must agree to 0.01 N m (1.5 % of M_c).
  RobotDescription stiff = d;
  stiff.wall_material.youngs_modulus_pa = 1e12;
  const SteeringActuators act_stiff(stiff);
  const double k = 3.0;
  const std::array<double, 3> p{14e3, 0.0, 0.0};
  const double f = act_stiff.pouch().force(14e3, k * (2.0 * R + ra));
  const double tail = 3.0;
  const double net = act_stiff.netMoment({k, 0.0}, p, 14e3, tail).x();
  const double taut_line = f * (2.0 * R + ra) - (kPi * 14e3 * R * R - tail) * R;
  EXPECT_NEAR(net, taut_line, 0.01);
  // The moment points at the pressurised actuator.
  EXPECT_GT(act.netMoment({0.0, 0.0}, p, 14e3, tail).x(), 0.0);
  EXPECT_NEAR(act.netMoment({0.0, 0.0}, p, 14e3, tail).y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace vine::model
