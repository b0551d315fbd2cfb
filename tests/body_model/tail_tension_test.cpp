// The tail's tension along the body (model/tail_tension.h) against the two ends the plant's growth law balances
// (model/base_station/growth_law.h) and against a direct integration of the tail's friction ODE.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/base_station/growth_law.h"
#include "model/base_station/station_params.h"
#include "model/tail_tension.h"

namespace vine::model {
namespace {

using base_station::BaseStationParams;
using base_station::TailLoad;

TailFriction frictionOf(const BaseStationParams& p) { return {p.growth.capstan_mu, p.growth.tail_drag_npm}; }

double area(const BaseStationParams& p) { return std::numbers::pi * p.robot.body_radius_m * p.robot.body_radius_m; }

TEST(TailTension, GrowingItReachesTheTipTensionOfTheGrowthLaw) {
  // The growth law (G1) holds the fold at speed v with a tip tension 0.5 A (P - F_c / A - Y0 - v / phi); the base
  // tension it asks of the spool, carried along the body to s = L, must arrive as exactly that.
  const BaseStationParams p = base_station::competitionStation();
  const double pressure = 14e3;
  for (double theta : {0.0, 1.0, 3.0}) {
    for (double v : {0.0, 0.03}) {
      const TailLoad load{4.0, theta, 2.0};
      const double base = base_station::growthBaseTension(p, pressure, load, v);
      ASSERT_GT(base, 0.0) << theta << " " << v;
      const double tip = 0.5 * area(p) *
                         (pressure - load.tip_contact_n / area(p) - p.growth.yield_pa - v / p.growth.fluidity_mpspa);
      EXPECT_NEAR(tailTensionAt(frictionOf(p), TailSlide::kGrowing, base, theta, load.length_m), tip, 1e-9 * tip)
          << theta << " " << v;
    }
  }
}

TEST(TailTension, InvertingItReachesTheTipTensionOfTheInversionLaw) {
  // Inverting at speed w the fold takes 0.5 A (P + w / phi) + F_inv at the tip (notes 2.6).
  const BaseStationParams p = base_station::archaeologyStation();
  const double pressure = 10e3;
  for (double theta : {0.0, 1.5, 4.0}) {
    const TailLoad load{6.0, theta, 0.0};
    const double w = 0.02;
    const double base = base_station::inversionBaseTension(p, pressure, load, w);
    const double tip = 0.5 * area(p) * (pressure + w / p.growth.fluidity_mpspa) + p.growth.inversion_loss_n;
    EXPECT_NEAR(tailTensionAt(frictionOf(p), TailSlide::kInverting, base, theta, load.length_m), tip, 1e-9 * tip)
        << theta;
  }
}

// dT/ds = +-(mu T dtheta/ds + f_L) by RK4 over a body that turns by theta_total, uniformly over [s0, s1] of [0, L].
double integrated(const TailFriction& f, double sign, double base, double theta_total, double s0, double s1,
                  double length) {
  const int n = 200000;
  const double ds = length / n;
  const double rate = theta_total / (s1 - s0);
  // The turning rate is held over each step (taken at its midpoint), so no step straddles the turn's ends.
  double t = base;
  for (int i = 0; i < n; ++i) {
    const double mid = (i + 0.5) * ds;
    const double turning = (mid >= s0 && mid < s1) ? rate : 0.0;
    const auto slope = [&](double tension) { return sign * (f.capstan_mu * tension * turning + f.drag_npm); };
    const double k1 = slope(t);
    const double k2 = slope(t + 0.5 * ds * k1);
    const double k3 = slope(t + 0.5 * ds * k2);
    const double k4 = slope(t + ds * k3);
    t += ds * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
  }
  return t;
}

TEST(TailTension, ExactWhereTheTurnComesFirstAndWithinTheStatedBoundElsewhere) {
  // The closed form adds the drag without the capstan factor of the turns after it: exact when the body turns
  // before it drags (the turn at the base), short by at most f_L s (e^{mu Theta} - 1) when it turns at the end.
  const TailFriction f{0.3, 0.1};
  const double base = 5.0;
  const double length = 5.0;
  const double theta = 2.0;
  const double closed = tailTensionAt(f, TailSlide::kGrowing, base, theta, length);
  // The turns over the first or last millimetre: the drag picked up within them is 1e-4 N; RK4's error at 2e5 steps
  // is far below that.
  EXPECT_NEAR(integrated(f, 1.0, base, theta, 0.0, 0.001, length), closed, 1e-3);
  const double at_end = integrated(f, 1.0, base, theta, 4.5, 5.0, length);
  EXPECT_GT(at_end, closed);
  EXPECT_LE(at_end - closed, f.drag_npm * length * (std::exp(f.capstan_mu * theta) - 1.0) + 1e-3);
  // Inverting, the tail loses drag first and capstan after: exact with the turn at the end.
  const double inverting = tailTensionAt(f, TailSlide::kInverting, 20.0, theta, length);
  EXPECT_NEAR(integrated(f, -1.0, 20.0, theta, 4.999, 5.0, length), inverting, 1e-3);
  const double inverting_at_base = integrated(f, -1.0, 20.0, theta, 0.0, 0.5, length);
  EXPECT_LT(inverting_at_base, inverting);
  EXPECT_LE(inverting - inverting_at_base, f.drag_npm * length * (1.0 - std::exp(-f.capstan_mu * theta)) + 1e-3);
}

TEST(TailTension, HeldItIsTheSpoolsAndSlackIsZero) {
  const TailFriction f{0.3, 0.1};
  EXPECT_EQ(tailTensionAt(f, TailSlide::kHeld, 7.0, 3.0, 4.0), 7.0);
  EXPECT_EQ(tailTensionAt(f, TailSlide::kHeld, -1.0, 3.0, 4.0), 0.0);
  // A slack tail still drags while the body grows (the free growth law's 2 f_L L / A), and cannot push inverting.
  EXPECT_NEAR(tailTensionAt(f, TailSlide::kGrowing, 0.0, 3.0, 4.0), 0.4, 1e-12);
  EXPECT_EQ(tailTensionAt(f, TailSlide::kInverting, 0.2, 0.0, 4.0), 0.0);
}

}  // namespace
}  // namespace vine::model
