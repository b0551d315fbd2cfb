// `run --inputs` (sim/run/measured_inputs.h): a run under the controller,
// logged at the controller's rate as a rig would log it (pressures, motor
// voltage), converted to a measured-input log and replayed with those
// pressures and that voltage prescribed, reproduces the run's pressures and
// everted lengths within the regulator's lag: the pressure change, and the
// growth, over one regulator time constant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fmt/core.h>

#include "scenes/measured_log.h"
#include "scenes/scene_loader.h"
#include "sim/run/scenario.h"
#include "../scenes/test_util.h"

namespace vine {
namespace {

using scenes::test::sourcePath;

struct Row {
  double t, p_body, length;
  std::array<double, 3> p_act;
  double motor_u;
};

Row rowOf(const sim::Scenario& s) {
  const auto& st = s.twin().station();
  return {s.twin().time(), st.p_body_pa, s.twin().body().body().grownLength(), st.p_act_pa, s.twin().command().motor_u_v};
}

TEST(Replay, PrescribedPressuresReproduceTheRunWithinTheRegulatorLag) {
  scenes::SceneLoadOptions options;
  options.teleop = sourcePath("tests/python/data/constant_teleop.yaml");
  const auto scene = scenes::loadScene(sourcePath("examples/flat_floor.yaml"), {}, options);
  ASSERT_TRUE(scene.ok()) << scenes::test::formatAll(scene.diagnostics);
  sim::ScenarioSettings settings;
  settings.duration_s = 3.0;
  const int every = static_cast<int>(std::lround(scene.value->control_period_s / scene.value->physics_step_s));

  std::vector<Row> original;
  {
    sim::Scenario run(*scene.value, settings);
    original.push_back(rowOf(run));
    while (run.step() == sim::RunStatus::Running) {
      if (run.twin().steps() % every == 0) original.push_back(rowOf(run));
    }
    ASSERT_EQ(run.status(), sim::RunStatus::Completed);
  }
  // The log a rig would write: kPa and volts, 6 significant digits.
  std::string csv = "t_s,p_body_kpa,p_act1_kpa,p_act2_kpa,p_act3_kpa,motor_u_v,length_m\n";
  for (const Row& r : original) {
    csv += fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", r.t, r.p_body / 1e3, r.p_act[0] / 1e3,
                       r.p_act[1] / 1e3, r.p_act[2] / 1e3, r.motor_u, r.length);
  }
  auto log = scenes::parseMeasuredLog("run.csv", csv);
  ASSERT_TRUE(log.ok()) << scenes::test::formatAll(log.diagnostics);

  sim::ScenarioSettings replay_settings = settings;
  replay_settings.inputs = std::make_shared<const scenes::MeasuredLog>(*log.value);
  sim::Scenario replay(*scene.value, replay_settings);
  std::vector<Row> replayed{rowOf(replay)};
  while (replay.step() == sim::RunStatus::Running) {
    if (replay.twin().steps() % every == 0) replayed.push_back(rowOf(replay));
  }
  ASSERT_EQ(replayed.size(), original.size());

  // The lag: what the body pressure and the length change by over one regulator time constant.
  const double tau = scene.value->robot.station.regulator.time_constant_s;
  const int lag_rows = std::max(1, static_cast<int>(std::lround(tau / scene.value->control_period_s)));
  double p_lag = 0.0, l_lag = 0.0, act_lag = 0.0;
  for (std::size_t i = lag_rows; i < original.size(); ++i) {
    p_lag = std::max(p_lag, std::abs(original[i].p_body - original[i - lag_rows].p_body));
    l_lag = std::max(l_lag, std::abs(original[i].length - original[i - lag_rows].length));
    for (int a = 0; a < 3; ++a) act_lag = std::max(act_lag, std::abs(original[i].p_act[a] - original[i - lag_rows].p_act[a]));
  }
  ASSERT_GT(original.back().length - original.front().length, 0.05) << "the run must grow to test anything";
  ASSERT_GT(act_lag, 100.0) << "the run must steer";
  double p_err = 0.0, l_err = 0.0, act_err = 0.0;
  for (std::size_t i = 0; i < original.size(); ++i) {
    p_err = std::max(p_err, std::abs(replayed[i].p_body - original[i].p_body));
    l_err = std::max(l_err, std::abs(replayed[i].length - original[i].length));
    for (int a = 0; a < 3; ++a) act_err = std::max(act_err, std::abs(replayed[i].p_act[a] - original[i].p_act[a]));
  }
  RecordProperty("body_pressure_error_pa", std::to_string(p_err));
  RecordProperty("length_error_m", std::to_string(l_err));
  EXPECT_LT(p_err, p_lag) << "lag " << p_lag << " Pa";
  EXPECT_LT(act_err, act_lag) << "lag " << act_lag << " Pa";
  EXPECT_LT(l_err, l_lag) << "lag " << l_lag << " m";
  // The logged pressures are replayed, not regulated: at the log's rows they are the log's (6 digits).
  EXPECT_LT(p_err, 1e-5 * original.back().p_body + 1e-3);
}

}  // namespace
}  // namespace vine
