// Closed-loop validation of the base station with the paper's controller (issue 4 list).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "model/base_station/pneumatics.h"
#include "tests/base_station/closed_loop.h"

namespace vine::test {
namespace {

namespace bs = model::base_station;

Operator grow(double knob, double slider) { return {knob, slider, -1, false}; }

// Mean growth speed over the last `window_s` of a full-knob, full-slider run of `duration_s`.
struct SpeedRun {
  double sustained_mps = 0.0;
  double max_mps = 0.0;
  double p_body_end_pa = 0.0;
  double p_tank_end_pa = 0.0;
  bool compressor_on_end = false;
};
SpeedRun fullSpeedRun(const bs::BaseStationParams& st, const controller::ControllerConfig& cc, double duration_s,
                      double window_s, double p_tank0_pa, double length0_m) {
  sim::BaseStationInit init;
  init.length_m = length0_m;
  init.p_tank_pa = p_tank0_pa;
  init.p_volumes_pa = {cc.p_max_body_pa, 0.0, 0.0, 0.0};
  ClosedLoop loop(st, cc, init);
  SpeedRun r;
  double l_start = 0.0;
  loop.run(duration_s - window_s, [](const sim::BaseStationState&) { return grow(1.0, 1.0); },
           [&](const sim::BaseStationState& s) { r.max_mps = std::max(r.max_mps, s.growth_speed_mps); });
  l_start = loop.station().state().length_m;
  loop.run(window_s, [](const sim::BaseStationState&) { return grow(1.0, 1.0); },
           [&](const sim::BaseStationState& s) { r.max_mps = std::max(r.max_mps, s.growth_speed_mps); });
  const auto& s = loop.station().state();
  r.sustained_mps = (s.length_m - l_start) / window_s;
  r.p_body_end_pa = s.p_body_pa;
  r.p_tank_end_pa = s.p_tank_pa;
  r.compressor_on_end = s.compressor_on;
  std::printf("[%s] sustained %.4f m/s max %.4f m/s, L=%.2f m, p_body %.0f Pa, tank %.0f Pa, comp %d\n",
              st.name.c_str(), r.sustained_mps, r.max_mps, s.length_m, r.p_body_end_pa, r.p_tank_end_pa,
              static_cast<int>(r.compressor_on_end));
  return r;
}

TEST(BaseStationClosedLoop, ArchaeologyMaxSpeedIsCompressorLimited) {
  const auto cc = controller::archaeologyConfig();
  auto st = bs::archaeologyStation();
  // Continuous operation: the tank's reserve (2 L at a few bar, ~5 L of free air, i.e. ~1 m of
  // growth) has been spent by earlier growth, so the run starts with the tank down at the body
  // pressure and the compressor alone feeds the body. Speed over the last 5 s of 10 s (the body
  // pressure droops to its new balance within ~5 s).
  // Short body (0.1 m): the spool is nearly full (r_s ~ 4.7 cm), so the full slider allows ~11.5
  // cm/s and does not mask the air supply (it does at long lengths, where r_s shrinks).
  const double p_tank_spent = 21e3;
  const SpeedRun base = fullSpeedRun(st, cc, 10.0, 5.0, p_tank_spent, 0.1);
  // Paper: ~10 cm/s; issue: 8-12 cm/s.
  EXPECT_GT(base.sustained_mps, 0.08);
  EXPECT_LT(base.sustained_mps, 0.12);
  // Compressor-limited: the body pressure droops below the 21 kPa set-point with the compressor on.
  EXPECT_LT(base.p_body_end_pa, 0.95 * cc.p_max_body_pa);
  EXPECT_TRUE(base.compressor_on_end);
  EXPECT_LT(base.p_tank_end_pa, st.compressor.cut_in_pa);
  st.compressor.free_air_flow_m3ps = 1000e-6;
  const SpeedRun big = fullSpeedRun(st, cc, 10.0, 5.0, p_tank_spent, 0.1);
  // A larger compressor grows faster. At 470 cm^3/s the body droops to ~18.7 kPa (compressor
  // limit, ~9.3 cm/s); at 1000 cm^3/s it holds ~20.5 kPa and the pressure law minus the drag of the
  // backdriven spool (~2 T / A with T ~ 1 N of residual friction) limits at ~10 cm/s. The runs are
  // deterministic; require 4 %, above the ~1 % PI/encoder ripple of the sustained speed.
  EXPECT_GT(big.sustained_mps, 1.04 * base.sustained_mps);
}

TEST(BaseStationClosedLoop, CompetitionMaxSpeed) {
  const auto cc = controller::competitionConfig();
  const SpeedRun r = fullSpeedRun(bs::competitionStation(), cc, 12.0, 5.0, bs::competitionStation().compressor.cut_out_pa, 0.3);
  EXPECT_GE(r.sustained_mps, 0.08);  // issue: >= 8 cm/s
}

double maxSlackWithTeleop(bool backdrive_rule) {
  // Knob at 60 % (8.4 kPa: pressure-driven speed ~5 cm/s) and the slider at full (10 cm/s at the
  // nominal radius): the slider asks for more than the pressure can give.
  auto cc = controller::competitionConfig();
  cc.backdrive_rule_enabled = backdrive_rule;
  sim::BaseStationInit init;
  init.length_m = 0.3;
  init.p_tank_pa = 4e5;
  init.p_volumes_pa = {0.6 * cc.p_max_body_pa, 0.0, 0.0, 0.0};
  ClosedLoop loop(bs::competitionStation(), cc, init);
  double slack_max = 0.0;
  loop.run(10.0, [](const sim::BaseStationState&) { return grow(0.6, 1.0); },
           [&](const sim::BaseStationState& s) { slack_max = std::max(slack_max, s.slack_m); });
  std::printf("backdrive rule %d: slack max %.4f m, L %.3f\n", static_cast<int>(backdrive_rule), slack_max,
              loop.station().state().length_m);
  return slack_max;
}

TEST(BaseStationClosedLoop, BackdriveRulePreventsSlack) {
  EXPECT_LT(maxSlackWithTeleop(true), 1e-3);   // issue: 0 (< 1 mm) with the rule
  EXPECT_GT(maxSlackWithTeleop(false), 0.05);  // issue: > 5 cm with a plain PI
}

TEST(BaseStationClosedLoop, StraightShortBodyRetractsCurvedLongBodyBuckles) {
  const auto cc = controller::archaeologyConfig();
  auto retract = [&](double length_m, double curvature_per_m) {
    sim::BaseStationInit init;
    init.length_m = length_m;
    init.p_volumes_pa = {0.5 * cc.p_max_body_pa, 0.0, 0.0, 0.0};
    ClosedLoop loop(bs::archaeologyStation(), cc, init);
    sim::BodyFeedback fb;
    fb.curvature_per_m = curvature_per_m;
    fb.turning_angle_rad = curvature_per_m * length_m;
    bool buckled = false;
    loop.run(3.0, [](const sim::BaseStationState&) { return Operator{0.5, 0.5, +1, false}; },
             [&](const sim::BaseStationState& s) { buckled = buckled || s.buckled; }, fb);
    std::printf("retract L0 %.2f kappa %.2f -> L %.3f buckled %d\n", length_m, curvature_per_m,
                loop.station().state().length_m, static_cast<int>(buckled));
    return std::pair{loop.station().state().length_m, buckled};
  };
  // Straight 0.2 m at half pressure: the motor exceeds P A / 2 + F_inv and the body inverts.
  const auto [l_short, b_short] = retract(0.2, 0.0);
  EXPECT_LT(l_short, 0.2 - 0.05);  // retracted by more than 5 cm in 3 s
  EXPECT_FALSE(b_short);
  // Curved 2 m (kappa 0.5 1/m, 1 rad total turn): sagitta 0.25 m >> R, the body kinks instead.
  const auto [l_long, b_long] = retract(2.0, 0.5);
  EXPECT_TRUE(b_long);
  EXPECT_GT(l_long, 2.0 - 1e-3);  // no inversion
}

// The paper's tunnels: a 5 m archaeology body at full pressure after a turn.
// The motor stalls short of the inversion tension (P A / 2 = 46 N plus the
// capstan friction of the turn), but the tension it does pull already exceeds
// what the curved body carries (M_w / sagitta), so it kinks: "retraction in
// the tunnels always buckled". The same body straight and short inverts.
// The archaeology robot 5 m out at full pressure, after a 90 degree turn spread over its length.
struct CurvedFiveMetres {
  controller::ControllerConfig cc = controller::archaeologyConfig();
  ClosedLoop loop{bs::archaeologyStation(), cc, [this] {
                    sim::BaseStationInit init;
                    init.length_m = 5.0;
                    init.p_volumes_pa = {cc.p_max_body_pa, 0.0, 0.0, 0.0};
                    return init;
                  }()};
  sim::BodyFeedback fb = [] {
    sim::BodyFeedback f;
    f.curvature_per_m = 0.3;
    f.turning_angle_rad = 0.3 * 5.0;
    return f;
  }();
};

TEST(BaseStationClosedLoop, StalledRetractionOfACurvedLongBodyBuckles) {
  CurvedFiveMetres c;
  bool buckled = false;
  c.loop.run(3.0, [](const sim::BaseStationState&) { return Operator{1.0, 1.0, +1, false}; },
             [&](const sim::BaseStationState& s) { buckled = buckled || s.buckled; }, c.fb);
  EXPECT_TRUE(buckled);
  EXPECT_GT(c.loop.station().state().length_m, 5.0 - 1e-3);  // it did not invert
}

// Holding is not retracting: the same curved 5 m body with the slider at 0 in
// the grow direction rests at the holding tension, which the pressure end
// load balances at the tip, so nothing compresses the body and it must not be
// reported buckled (the paper's robot held still in the tunnels). Its Euler
// load (~1 N) is far below that tension (14 N measured), so counting the whole
// tension as compression would flag it.
TEST(BaseStationClosedLoop, HeldCurvedLongBodyDoesNotBuckle) {
  CurvedFiveMetres c;
  ClosedLoop& loop = c.loop;
  bool buckled = false;
  double tension_max = 0.0;
  loop.run(3.0, [](const sim::BaseStationState&) { return Operator{1.0, 0.0, -1, false}; },
           [&](const sim::BaseStationState& s) {
             buckled = buckled || s.buckled;
             tension_max = std::max(tension_max, s.tail_tension_n);
           },
           c.fb);
  std::printf("held: tail tension max %.2f N, L %.4f m, buckled %d\n", tension_max, loop.station().state().length_m,
              static_cast<int>(buckled));
  EXPECT_GT(tension_max, 5.0);  // the motor really holds the tail (not a slack spool)
  EXPECT_FALSE(buckled);
  EXPECT_NEAR(loop.station().state().length_m, 5.0, 0.05);  // held: neither grows nor inverts much
}

}  // namespace
}  // namespace vine::test
