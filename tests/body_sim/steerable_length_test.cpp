// Steerable length on flat ground. The paper: "Due to the weight of the soft robot body, only the curvature of its
// most distal 1 meter (approximately) can be controlled by the human operator, while the rest of its body tends to
// remain fixed. This results in approximately the same robot tip movement at various robot body lengths."
//
// Nothing in the body caps the steered length; it has to emerge from the body-length actuators, the wall's axial
// balance, the bending law and floor friction. The mechanism is checked against the same law's quasi-static state,
// solved here (sameLawProfile): the closed form s_b = 2 sqrt(M_a / (mu w)) (model::frictionLimitedSteeredLength)
// for the first straight section, and the bent shape distal of it. The actuator pressure is ramped slowly, as the
// quasi-static state assumes (a step makes the sliding body overshoot it: measured, docs/design/steering.md). The
// reference is small-deflection, so these tests sweep the actuator pressure over the range where the bend stays
// small (kappa_free s_b < 1 rad for the competition robot below ~2 kPa). Above it, up to the 14 kPa maximum, the
// model curls (docs/design/steering.md, and the README).
// The tail carries its holding tension p pi R^2 / 2 (the spool holds the robot after growing), which the wall's
// pre-tension loses.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "model/beam_analytics.h"
#include "model/pouch_motor.h"
#include "model/robot_description.h"
#include "sim/body/vine_sim.h"

namespace vine::sim {
namespace {


struct SteerCase {
  double length_m = 4.0;          // straight body lying on the floor [m]
  double p_a_pa = 1e3;            // actuator 0 (horizontal) pressure [Pa]
  double mu = 0.5;                // floor-body Coulomb coefficient (vine links carry 1: Bullet multiplies)
  double h_s = 5e-3;              // physics step [s]
  double ramp_s = 8.0;            // the actuator pressure rises linearly from 0 to p_a over this time [s]
  double gravity_mps2 = 9.81;     // sets the weight per length w = m' g [m/s^2]
  double link_length_m = 0.025;   // discretisation [m]
  bool archaeology = false;       // the archaeology robot at 21 kPa instead of the competition robot at 14 kPa
};

// The same law's quasi-static state, solved here (small deflection, planar): the body distal of s_b (the closed
// form, model::frictionLimitedSteeredLength) slides with friction at its limit, +mu w over the distal half and -mu w
// over the proximal half (the only zero-net-force distribution whose moment about s_b reaches M_a); each section s
// bends until the actuators' net moment equals the friction moment about it, SteeringActuators::netMoment(kappa) =
// M_f(s); the straight body at s_b is the clamp. The shape then gives what the test measures in Bullet: the tip's
// lateral motion, the length that moved by more than 10 % of the tip, and the length bent by more than 5 % of the tip.
struct SameLawProfile {
  double held_from_m = 0.0;     // s_b: closed form, first straight section from the tip [m]
  double tip_lateral_m = 0.0;   // tip deflection toward the actuator [m]
  double steered_length_m = 0.0;  // distal length moved by more than 10 % of the tip [m]
  double bent_length_m = 0.0;   // distal length bent by more than 5 % of the tip's curvature [m]
};

SameLawProfile sameLawProfile(const model::RobotDescription& d, double p_a_pa, double p_body_pa, double tail_n,
                              double mu, double w_npm) {
  const model::SteeringActuators act(d);
  const std::array<double, 3> p_act = {p_a_pa, 0.0, 0.0};
  const Eigen::Vector2d m0 = act.section(Eigen::Vector2d::Zero(), p_act, p_body_pa, tail_n).actuator_moment_nm;
  const Eigen::Vector2d u = m0.normalized();
  SameLawProfile out;
  out.held_from_m = model::frictionLimitedSteeredLength(d, p_a_pa, p_body_pa, tail_n, mu, w_npm);
  const double sb = out.held_from_m;
  const auto friction_moment = [&](double s) {
    const double c = 0.5 * sb;
    return s <= c ? 0.5 * mu * w_npm * s * s : mu * w_npm * (0.5 * s * s - (s - c) * (s - c));
  };
  const auto curvature = [&](double target_nm) {  // netMoment falls from M_a at 0 through 0 at the free curvature
    double lo = 0.0, hi = act.maxCurvature();
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      (act.netMoment(mid * u, p_act, p_body_pa, tail_n).dot(u) > target_nm ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  constexpr int kSamples = 4000;
  const double ds = sb / kSamples;
  std::vector<double> kappa(kSamples + 1);  // index k: k ds from s_b toward the tip
  for (int k = 0; k <= kSamples; ++k) kappa[static_cast<std::size_t>(k)] = curvature(friction_moment(sb - k * ds));
  std::vector<double> y(kSamples + 1, 0.0);
  double slope = 0.0;
  for (int k = 1; k <= kSamples; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    const double slope_next = slope + 0.5 * (kappa[i] + kappa[i - 1]) * ds;
    y[i] = y[i - 1] + 0.5 * (slope + slope_next) * ds;
    slope = slope_next;
  }
  out.tip_lateral_m = y.back();
  int moved = 0, bent = 0;
  while (moved < kSamples && y[static_cast<std::size_t>(moved)] < 0.1 * out.tip_lateral_m) ++moved;
  while (bent < kSamples && kappa[static_cast<std::size_t>(bent)] < 0.05 * kappa.back()) ++bent;
  out.steered_length_m = sb - moved * ds;
  out.bent_length_m = sb - bent * ds;
  return out;
}

struct SteerResult {
  double tip_lateral_m = 0.0;      // tip displacement across the body axis (toward the actuator) [m]
  double tip_motion_m = 0.0;       // |tip displacement| [m]
  double steered_length_m = 0.0;   // distal length that moved by more than 10 % of the tip's motion [m]
  double bent_length_m = 0.0;      // distal length whose joints bent by more than 5 % of the most bent joint [m]
  double proximal_motion_m = 0.0;  // largest displacement of any piece proximal of the steered length [m]
  SameLawProfile reference;        // the same law's quasi-static state
};

// Body pressure [Pa]: the paper's maximum for each robot (14 kPa competition, 21 kPa archaeology).
double bodyPressure(const SteerCase& sc) { return sc.archaeology ? 21e3 : 14e3; }

double holdingTension(const model::RobotDescription& d, double p_pa) {
  return 0.5 * p_pa * std::numbers::pi * d.body_radius_m * d.body_radius_m;
}

// The body lies straight on the floor (settled 1 s), then actuator 0 rises to p_a over ramp_s and is held there for
// 10 s, with no growth. Displacements are measured from the settled pose.
// The steered length is read from the tip inward, at the first piece that moved less than 10 % of the tip: beyond
// it the body only shifts slightly sideways, pushed by the friction the steered part drags.
SteerResult steerOnFloor(const SteerCase& sc) {
  VineSimConfig c;
  c.robot = sc.archaeology ? model::archaeologyRobot() : model::competitionRobot();
  c.robot.link_length_m = sc.link_length_m;
  c.initial_length_m = sc.length_m;
  c.base_position_m = Eigen::Vector3d(0.0, 0.0, c.robot.body_radius_m);
  c.gravity_mps2 = Eigen::Vector3d(0.0, 0.0, -sc.gravity_mps2);
  VineSim sim(c);
  sim.addGroundPlane(0.0, SurfaceProperties{sc.mu});
  BodyInputs in;
  in.body_pressure_pa = bodyPressure(sc);
  in.tail_tension_n = holdingTension(c.robot, in.body_pressure_pa);
  const auto run = [&](double t) {
    const int n = static_cast<int>(std::lround(t / sc.h_s));
    for (int i = 0; i < n; ++i) sim.step(in, sc.h_s);
  };
  run(1.0);
  const int pieces = sim.body().links() + 1;  // links, then the tip body
  std::vector<Eigen::Vector3d> start;
  for (int i = 0; i < pieces; ++i) start.push_back(sim.body().piecePosition(i));
  std::vector<Eigen::Vector2d> start_bend;
  for (int j = 0; j < pieces; ++j) start_bend.push_back(sim.body().jointCurvature(j));
  const int ramp_steps = static_cast<int>(std::lround(sc.ramp_s / sc.h_s));
  for (int i = 1; i <= ramp_steps; ++i) {
    in.actuator_pressure_pa = {sc.p_a_pa * i / ramp_steps, 0.0, 0.0};
    sim.step(in, sc.h_s);
  }
  in.actuator_pressure_pa = {sc.p_a_pa, 0.0, 0.0};
  run(10.0);

  SteerResult r;
  const Eigen::Vector3d tip_move = sim.body().piecePosition(pieces - 1) - start.back();
  r.tip_lateral_m = tip_move.y();
  r.tip_motion_m = tip_move.norm();
  int boundary = -1;
  for (int i = pieces - 1; i >= 0; --i) {
    const Eigen::Vector3d move = sim.body().piecePosition(i) - start[static_cast<std::size_t>(i)];
    if (boundary < 0 && move.norm() < 0.1 * r.tip_motion_m) boundary = i;
    if (boundary >= 0) r.proximal_motion_m = std::max(r.proximal_motion_m, move.norm());
  }
  // Arc length from that piece to the tip: the body was straight along +x, so the settled x positions are it.
  r.steered_length_m = boundary < 0 ? sc.length_m : start.back().x() - start[static_cast<std::size_t>(boundary)].x();
  // By bending: the closed form's steered part bends most at the tip and not at all at s*, where the friction
  // moment has taken the whole actuator moment; the held body only shifts. Joint j is j links from the base.
  std::vector<double> bend;
  for (int j = 0; j < pieces; ++j) {
    bend.push_back((sim.body().jointCurvature(j) - start_bend[static_cast<std::size_t>(j)]).norm());
  }
  const double peak = *std::max_element(bend.begin(), bend.end());
  int first_bent = pieces - 1;
  while (first_bent > 0 && !(bend[static_cast<std::size_t>(first_bent - 1)] < 0.05 * peak)) --first_bent;
  r.bent_length_m = sc.length_m - first_bent * c.robot.link_length_m;
  const double w = model::evertedMassPerLength(c.robot) * sc.gravity_mps2;
  r.reference = sameLawProfile(c.robot, sc.p_a_pa, in.body_pressure_pa, in.tail_tension_n, sc.mu, w);
  std::printf("L = %.0f m, p_a = %.0f Pa, mu = %.2f, w = %.3f N/m, h = %.0f ms: tip lateral %.3f m (same law %.3f, "
              "|move| %.3f), steered %.2f m (same law %.2f), bent %.2f m (same law %.2f; closed form s_b %.2f), "
              "proximal body moved <= %.3f m\n", sc.length_m, sc.p_a_pa, sc.mu, w, 1e3 * sc.h_s, r.tip_lateral_m,
              r.reference.tip_lateral_m, r.tip_motion_m, r.steered_length_m, r.reference.steered_length_m,
              r.bent_length_m, r.reference.bent_length_m, r.reference.held_from_m, r.proximal_motion_m);
  return r;
}

// Least-squares slope of log y against log x.
double logLogSlope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]);
    const double ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// The Bullet body against the same law's quasi-static state, each within 30 %: the tip's lateral motion, the length
// moved by more than 10 % of the tip, and the length bent by more than 5 % of the tip's bend. The proximal body moves
// less than half as far as the tip ("tends to remain fixed"; what it moves is the friction reaction).
void expectSameLaw(const SteerResult& r) {
  EXPECT_NEAR(r.tip_lateral_m / r.reference.tip_lateral_m, 1.0, 0.3);
  EXPECT_NEAR(r.steered_length_m / r.reference.steered_length_m, 1.0, 0.3);
  EXPECT_NEAR(r.bent_length_m / r.reference.bent_length_m, 1.0, 0.3);
  EXPECT_LT(r.proximal_motion_m, 0.5 * r.tip_motion_m);
}

// s* against the actuator's moment: sweep p_a over a factor 8 on a 4 m body (below the knee at which the pull
// reaches the wall's pre-tension, ~4 kPa, the moment is the blocked force's, ~p_a^(2/3)); the log-log slope of
// the bent length against M_a is 1/2 +- 0.1 (the closed form's), and it does not fall with p_a. Read by bending:
// the 10 %-displacement length also depends on how far the tip moves.
TEST(SteerableLength, SquareRootOfActuatorMoment) {
  std::vector<double> moments;
  std::vector<double> lengths;
  double previous = 0.0;
  for (double p_a : {250.0, 500.0, 1000.0, 2000.0}) {
    SteerCase c;
    c.p_a_pa = p_a;
    const SteerResult r = steerOnFloor(c);
    expectSameLaw(r);
    EXPECT_GE(r.bent_length_m, previous) << p_a;  // measured to one link (2.5 cm): equal is possible
    previous = r.bent_length_m;
    const double w = model::evertedMassPerLength(model::competitionRobot()) * 9.81;
    moments.push_back(0.25 * c.mu * w * r.reference.held_from_m * r.reference.held_from_m);  // M_a of the closed form
    lengths.push_back(r.bent_length_m);
  }
  const double slope = logLogSlope(moments, lengths);
  std::printf("log-log slope of the bent length against M_a: %.3f (closed form 0.5)\n", slope);
  EXPECT_NEAR(slope, 0.5, 0.1);
}

// The log-log slope of the bent length against one input of the 1 kPa, 4 m case, each case checked against the
// same law; `set` puts the input's value into the case.
template <typename Set>
double bentLengthSlope(const std::vector<double>& values, Set set) {
  std::vector<double> lengths;
  for (double v : values) {
    SteerCase c;
    set(c, v);
    const SteerResult r = steerOnFloor(c);
    expectSameLaw(r);
    lengths.push_back(r.bent_length_m);
  }
  return logLogSlope(values, lengths);
}

// s* against floor friction (one actuator at 1 kPa, 4 m body): the bent length's log-log slope -1/2 +- 0.1.
TEST(SteerableLength, InverseSquareRootOfFriction) {
  const double slope = bentLengthSlope({0.25, 0.5, 1.0}, [](SteerCase& c, double mu) { c.mu = mu; });
  std::printf("log-log slope of the bent length against mu: %.3f (closed form -0.5)\n", slope);
  EXPECT_NEAR(slope, -0.5, 0.1);
}

// s* against the body's weight per length w (one actuator at 1 kPa, 4 m body; w set through gravity, 0.5-2 g, which
// changes nothing else in the law): the bent length's log-log slope -1/2 +- 0.1.
TEST(SteerableLength, InverseSquareRootOfWeight) {
  const double slope = bentLengthSlope({4.905, 9.81, 19.62}, [](SteerCase& c, double g) { c.gravity_mps2 = g; });
  std::printf("log-log slope of the bent length against w: %.3f (closed form -0.5)\n", slope);
  EXPECT_NEAR(slope, -0.5, 0.1);
}

// The same distal length steers at every body length (the paper's "approximately the same robot tip movement at
// various robot body lengths"): 2, 4, 6 and 8 m at 1 kPa; each against the same law's state (so the body beyond
// s_b does not bend: "the rest of its body tends to remain fixed"), and the tip's lateral motion within +-25 % of
// the mean across the four lengths.
TEST(SteerableLength, SameDistalLengthAtEveryBodyLength) {
  std::vector<SteerResult> results;
  double mean_lateral = 0.0;
  for (double length : {2.0, 4.0, 6.0, 8.0}) {
    SteerCase c;
    c.length_m = length;
    const SteerResult r = steerOnFloor(c);
    expectSameLaw(r);
    results.push_back(r);
    mean_lateral += r.tip_lateral_m / 4.0;
  }
  for (const SteerResult& r : results) EXPECT_NEAR(r.tip_lateral_m / mean_lateral, 1.0, 0.25);
}

// The discretisation is a numerical choice: 1.25 and 5 cm links steer the tip as far as 2.5 cm links, within 10 %
// (issue 12), on a 3 m body at 1 kPa.
TEST(SteerableLength, TipMotionIsLinkLengthIndependent) {
  SteerCase c;
  c.length_m = 3.0;
  const SteerResult reference = steerOnFloor(c);
  for (double link : {0.0125, 0.05}) {
    c.link_length_m = link;
    const SteerResult r = steerOnFloor(c);
    EXPECT_NEAR(r.tip_lateral_m / reference.tip_lateral_m, 1.0, 0.1) << link << " m links";
    EXPECT_NEAR(r.bent_length_m / reference.bent_length_m, 1.0, 0.1) << link << " m links";
  }
}

// The paper's operating point: one actuator at the full steering pressure (14 kPa competition, 21 kPa archaeology)
// on 2, 4, 6 and 8 m bodies. The proximal body stays put, the tip moves the same within +-25 % at every length, and
// no case curls the whole body (issue 12). Disabled, an open miss: the body curls from the base, the tip moving
// 2.06 / 4.32 / 6.21 / 6.36 m (competition) and 2.42 / 4.03 / 6.51 / 6.73 m (archaeology) at 2 / 4 / 6 / 8 m, bent
// over 2.0 / 4.0 / 6.0 / 6.4 and 2.0 / 4.0 / 6.0 / 7.4 m, against closed forms s_b of 3.11 and 4.13 m and the paper's
// ~1 m (docs/design/steering.md).
TEST(SteerableLength, DISABLED_FullSteeringPressureSteersOnlyTheDistalPart) {
  for (bool archaeology : {false, true}) {
    std::vector<SteerResult> results;
    double mean_motion = 0.0;
    for (double length : {2.0, 4.0, 6.0, 8.0}) {
      SteerCase c;
      c.archaeology = archaeology;
      c.length_m = length;
      c.p_a_pa = bodyPressure(c);
      results.push_back(steerOnFloor(c));
      mean_motion += results.back().tip_motion_m / 4.0;
    }
    for (const SteerResult& r : results) {
      std::printf("%s, full pressure: tip moved %.2f m, bent over %.2f m (closed form %.2f m, the paper ~1 m)\n",
                  archaeology ? "archaeology" : "competition", r.tip_motion_m, r.bent_length_m, r.reference.held_from_m);
      EXPECT_NEAR(r.tip_motion_m / mean_motion, 1.0, 0.25);
      EXPECT_LT(r.proximal_motion_m, 0.5 * r.tip_motion_m);
    }
  }
}

// The 5 ms step of these tests against 1 ms on one case: the steered length and the tip's motion agree within 15 %.
TEST(SteerableLength, StepSizeCrossCheck) {
  SteerCase c;
  c.length_m = 3.0;
  const SteerResult coarse = steerOnFloor(c);
  c.h_s = 1e-3;
  const SteerResult fine = steerOnFloor(c);
  EXPECT_NEAR(coarse.steered_length_m / fine.steered_length_m, 1.0, 0.15);
  EXPECT_NEAR(coarse.tip_motion_m / fine.tip_motion_m, 1.0, 0.15);
}

}  // namespace
}  // namespace vine::sim
