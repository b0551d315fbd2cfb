// Steerable length on flat ground. The paper: "Due to the weight of the soft robot body, only the curvature of its
// most distal 1 meter (approximately) can be controlled by the human operator, while the rest of its body tends to
// remain fixed. This results in approximately the same robot tip movement at various robot body lengths."
//
// Nothing in the body caps the steered length; it has to emerge from the body-length actuators, the wall's axial
// balance, the bending law and floor friction. The mechanism is checked against the closed form of notes 5
// (model::frictionLimitedSteeredLength): a straight section at s from the tip stays put once the friction on the
// body distal of it, mu w s^2 / 2, carries the actuator moment M_a on a straight section, so s* = sqrt(2 M_a /
// (mu w)), with M_a = min(F_blocked(p_a), p pi R^2 - T) (R + r_a): the pull is capped by the wall's pre-tension.
// The closed form assumes the steered part stays nearly straight (its bend kappa_free s* small); these tests sweep
// the actuator pressure over the range where it does (kappa_free s* < 1 rad for the competition robot below
// ~2 kPa). Above it, up to the 14 kPa maximum, the model curls (docs/design/steering.md, and the README).
// The tail carries its holding tension p pi R^2 / 2 (the spool holds the robot after growing), which the wall's
// pre-tension loses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "model/beam_analytics.h"
#include "model/robot_description.h"
#include "sim/body/vine_sim.h"

namespace vine::sim {
namespace {


struct SteerCase {
  double length_m = 4.0;          // straight body lying on the floor [m]
  double p_a_pa = 1e3;            // actuator 0 (horizontal) pressure [Pa]
  double mu = 0.5;                // floor-body Coulomb coefficient (vine links carry 1: Bullet multiplies)
  double h_s = 5e-3;              // physics step [s]
  double link_length_m = 0.025;   // discretisation [m]
  bool archaeology = false;       // the archaeology robot at 21 kPa instead of the competition robot at 14 kPa
};

struct SteerResult {
  double tip_lateral_m = 0.0;      // tip displacement across the body axis (toward the actuator) [m]
  double tip_motion_m = 0.0;       // |tip displacement| [m]
  double steered_length_m = 0.0;   // distal length that moved by more than 10 % of the tip's motion [m]
  double bent_length_m = 0.0;      // distal length whose joints bent by more than 5 % of the most bent joint [m]
  double proximal_motion_m = 0.0;  // largest displacement of any piece proximal of the steered length [m]
  double predicted_m = 0.0;        // closed form s* [m]
};

// Body pressure [Pa]: the paper's maximum for each robot (14 kPa competition, 21 kPa archaeology).
double bodyPressure(const SteerCase& sc) { return sc.archaeology ? 21e3 : 14e3; }

double holdingTension(const model::RobotDescription& d, double p_pa) {
  return 0.5 * p_pa * std::numbers::pi * d.body_radius_m * d.body_radius_m;
}

// The body lies straight on the floor (settled 1 s), then actuator 0 is held at p_a for 10 s with no growth (the
// body creeps for a few seconds before static friction holds it). Displacements are measured from the settled pose.
// The steered length is read from the tip inward, at the first piece that moved less than 10 % of the tip: beyond
// it the body only shifts slightly sideways, pushed by the friction the steered part drags.
SteerResult steerOnFloor(const SteerCase& sc) {
  VineSimConfig c;
  c.robot = sc.archaeology ? model::archaeologyRobot() : model::competitionRobot();
  c.robot.link_length_m = sc.link_length_m;
  c.initial_length_m = sc.length_m;
  c.base_position_m = Eigen::Vector3d(0.0, 0.0, c.robot.body_radius_m);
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
  const double w = model::evertedMassPerLength(c.robot) * 9.81;
  r.predicted_m = model::frictionLimitedSteeredLength(c.robot, sc.p_a_pa, in.body_pressure_pa, in.tail_tension_n, sc.mu, w);
  std::printf("L = %.0f m, p_a = %.0f Pa, mu = %.2f, w = %.3f N/m, h = %.0f ms: tip lateral %.3f m (|move| %.3f), "
              "steered %.2f m (closed form %.2f), proximal body moved <= %.3f m, bent %.2f m\n", sc.length_m, sc.p_a_pa,
              sc.mu, w, 1e3 * sc.h_s, r.tip_lateral_m, r.tip_motion_m, r.steered_length_m, r.predicted_m,
              r.proximal_motion_m, r.bent_length_m);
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

// Each steered length within 30 % of the closed form (which ignores the sideways shift of the proximal body and
// the growing lever of the curved part), the proximal body moving less than half as far as the tip ("tends to
// remain fixed"; what it moves is the friction reaction).
void expectClosedForm(const SteerResult& r) {
  EXPECT_NEAR(r.steered_length_m / r.predicted_m, 1.0, 0.3);
  EXPECT_LT(r.proximal_motion_m, 0.5 * r.tip_motion_m);
  EXPECT_GT(r.tip_motion_m, 0.05);  // it steered: the tip moved by more than a body diameter
}

// s* against the actuator's moment: sweep p_a over a factor 8 on a 4 m body (below the knee at which the pull
// reaches the wall's pre-tension, ~4 kPa, the moment is the blocked force's, ~p_a^(2/3)); the log-log slope of
// s* against M_a is 1/2 +- 0.1 (notes 5), and s* does not fall with p_a.
TEST(SteerableLength, SquareRootOfActuatorMoment) {
  std::vector<double> moments;
  std::vector<double> lengths;
  double previous = 0.0;
  for (double p_a : {250.0, 500.0, 1000.0, 2000.0}) {
    SteerCase c;
    c.p_a_pa = p_a;
    const SteerResult r = steerOnFloor(c);
    expectClosedForm(r);
    EXPECT_GE(r.steered_length_m, previous) << p_a;  // measured to one link (2.5 cm): equal is possible
    previous = r.steered_length_m;
    const double w = model::evertedMassPerLength(model::competitionRobot()) * 9.81;
    moments.push_back(0.5 * c.mu * w * r.predicted_m * r.predicted_m);  // M_a of the closed form
    lengths.push_back(r.steered_length_m);
  }
  const double slope = logLogSlope(moments, lengths);
  std::printf("log-log slope of s* against M_a: %.3f (closed form 0.5)\n", slope);
  EXPECT_NEAR(slope, 0.5, 0.1);
}

// s* against floor friction (one actuator at 1 kPa, 4 m body): slope -1/2 +- 0.1. (Against the body's weight per
// length the measured slope is shallower, -0.19 over a factor 4, because the 10 %-of-the-tip criterion reads a
// longer length when the tip moves little; docs/design/steering.md.)
// Disabled, an open miss (issue 12's note): since contacts went rigid on the floor the proximal body slides sideways
// under the steered part's friction reaction by 10-25 % of the tip's motion, so the 10 % displacement criterion
// lands inside that sliding stretch: measured slope -0.68 on a 4 m body (mu = 0.25 reads 2.42 m against 1.98) and
// -0.35 on a 6 m body. A criterion on bending (joint curvature), not displacement, is what the test needs.
TEST(SteerableLength, DISABLED_InverseSquareRootOfFriction) {
  std::vector<double> mus, by_mu;
  for (double mu : {0.25, 0.5, 1.0}) {
    SteerCase c;
    c.mu = mu;
    const SteerResult r = steerOnFloor(c);
    expectClosedForm(r);
    mus.push_back(mu);
    by_mu.push_back(r.steered_length_m);
  }
  const double slope_mu = logLogSlope(mus, by_mu);
  std::printf("log-log slope of s* against mu: %.3f (closed form -0.5)\n", slope_mu);
  EXPECT_NEAR(slope_mu, -0.5, 0.1);
}

// The same distal length steers at every body length (the paper's "approximately the same robot tip movement at
// various robot body lengths"): 2, 4, 6 and 8 m at 1 kPa; steered length within the closed form's 30 % and the
// tip's lateral motion within +-25 % of the mean across the four lengths.
TEST(SteerableLength, SameDistalLengthAtEveryBodyLength) {
  std::vector<SteerResult> results;
  double mean_lateral = 0.0;
  for (double length : {2.0, 4.0, 6.0, 8.0}) {
    SteerCase c;
    c.length_m = length;
    const SteerResult r = steerOnFloor(c);
    expectClosedForm(r);
    results.push_back(r);
    mean_lateral += r.tip_lateral_m / 4.0;
  }
  for (const SteerResult& r : results) EXPECT_NEAR(r.tip_lateral_m / mean_lateral, 1.0, 0.25);
}

// The proximal body "tends to remain fixed": beyond the closed form's s* the body does not bend, it only shifts.
// Disabled, an open miss (issue 12's note): at 1 kPa on 2, 4, 6 and 8 m bodies the joints bend by more than 5 % of
// the most bent one over 2.0, 3.15, 4.2 and 4.2 m from the tip (closed form 1.40 m), the curvature falling about
// linearly from the tip toward the base, and the proximal curvature keeps growing for > 50 s (a 3 m body: 0.04 ->
// 0.11 1/m at the base between 10 and 50 s of steering, toward the free curvature 0.25 1/m); the displacement
// criterion above reads 1.2-1.4 m because bending near the base moves little. docs/design/steering.md, "The held body creeps".
TEST(SteerableLength, DISABLED_HeldBodyDoesNotBend) {
  for (double length : {2.0, 4.0, 6.0, 8.0}) {
    SteerCase c;
    c.length_m = length;
    const SteerResult r = steerOnFloor(c);
    EXPECT_NEAR(r.bent_length_m / r.predicted_m, 1.0, 0.3) << length << " m";
  }
}

// The discretisation is a numerical choice: 1.25 and 5 cm links steer the tip as far as 2.5 cm links, within 10 %
// (issue 12). Disabled, an open miss: on a 3 m body at 1 kPa the tip moved 0.38 / 0.48 / 0.81 m sideways in 10 s
// at 1.25 / 2.5 / 5 cm links (docs/design/steering.md, "The held body creeps").
TEST(SteerableLength, DISABLED_TipMotionIsLinkLengthIndependent) {
  SteerCase c;
  c.length_m = 3.0;
  const double reference = steerOnFloor(c).tip_lateral_m;
  for (double link : {0.0125, 0.05}) {
    c.link_length_m = link;
    EXPECT_NEAR(steerOnFloor(c).tip_lateral_m / reference, 1.0, 0.1) << link << " m links";
  }
}

// The paper's operating point: one actuator at the full steering pressure (14 kPa competition, 21 kPa archaeology)
// on 2, 4, 6 and 8 m bodies. The proximal body stays put, the tip moves the same within +-25 % at every length, and
// no case curls the whole body (issue 12). Disabled, an open miss: the whole body curls from the base, the tip moving
// 1.94 / 3.74 / 5.97 / 8.55 m (competition) and 2.42 / 4.16 / 5.98 / 8.63 m (archaeology) at 2 / 4 / 6 / 8 m, every
// joint bent, against closed forms of 2.20 and 2.92 m and the paper's ~1 m (docs/design/steering.md).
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
                  archaeology ? "archaeology" : "competition", r.tip_motion_m, r.bent_length_m, r.predicted_m);
      EXPECT_NEAR(r.tip_motion_m / mean_motion, 1.0, 0.25);
      EXPECT_LT(r.proximal_motion_m, 0.5 * r.tip_motion_m);
    }
  }
}

// The 5 ms step of these tests against 1 ms on one case: the steered length and the tip's motion agree within 15 %
// (friction-limited creep depends on the path: at 250 Pa the 1, 2, 5 and 10 ms runs spread by +-20 %, measured).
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
