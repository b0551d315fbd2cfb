// `vinesim fit` (sim/fit/fitter.h) on logs the twin itself generated from
// known parameters, with a rig's sensor noise and timing jitter added:
// the fit recovers the known values from a start 30-50 % off, within the
// uncertainty it reports and within 5 %; and a pair the data cannot tell
// apart is reported as such (a correlation near +/-1).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "scenes/fit_file.h"
#include "scenes/scene_loader.h"
#include "sim/fit/fitter.h"
#include "../scenes/test_util.h"

namespace vine {
namespace {

using scenes::test::sourcePath;

// A body pressure profile a rig would run: steps between `levels` [Pa], each held `hold_s`.
struct Profile {
  std::vector<double> levels;
  double hold_s;
  double at(double t) const {
    const auto i = std::min(levels.size() - 1, static_cast<std::size_t>(t / hold_s));
    return levels[i];
  }
};

scenes::FitSpec baseSpec() {
  scenes::FitSpec spec;
  spec.name = "test";
  spec.scene = sourcePath("examples/plain_tube/floor.yaml");
  spec.robot = sourcePath("examples/plain_tube/plain_tube.yaml");
  spec.max_iterations = 20;
  return spec;
}

// Sampled at ~50 Hz with +/-4 ms of jitter; pressure read with 20 Pa of noise; the length is
// the twin's at the true parameters plus 1 mm of sensor noise.
scenes::FitLog makeLog(const std::string& name, const Profile& profile, double duration_s,
                       const scenes::FitSpec& spec, const std::vector<double>& truth, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.004, 0.004);
  std::normal_distribution<double> p_noise(0.0, 20.0);
  std::normal_distribution<double> l_noise(0.0, 1e-3);
  scenes::FitLog l;
  l.name = name;
  l.sigma_m = 1e-3;
  scenes::MeasuredLog& m = l.log;
  m.source = name + ".csv";
  m.p_body_pa.column = "p_body_pa";
  m.length_m = scenes::MeasuredChannel{"length_m", 1, {}};
  for (int k = 0; 0.02 * k <= duration_s; ++k) {
    const double t = k == 0 ? 0.0 : 0.02 * k + jitter(rng);
    m.t_s.push_back(t);
    m.line.push_back(k + 2);
    m.p_body_pa.values.push_back(std::max(0.0, profile.at(t) + p_noise(rng)));
    m.length_m->values.push_back(0.0);
  }
  scenes::SceneLoadOptions options;
  options.robot = spec.robot;
  const auto scene = scenes::loadScene(spec.scene, scenes::parameterOverrides(spec, truth), options);
  EXPECT_TRUE(scene.ok()) << scenes::test::formatAll(scene.diagnostics);
  const sim::LogRunResult r = sim::runLog(*scene.value, l);
  EXPECT_TRUE(r.ok) << r.error;
  for (std::size_t i = 0; i < r.simulated_m.size(); ++i) m.length_m->values[i] = r.simulated_m[i] + l_noise(rng);
  return l;
}

scenes::FitParameter param(const std::string& path, double start, double lo, double hi) {
  scenes::FitParameter p;
  p.path = path;
  p.start = start;
  p.min = lo;
  p.max = hi;
  p.mark = {"test", 1, 1};
  return p;
}

TEST(Fit, RecoversGrowthParametersFromNoisyTwinLogs) {
  scenes::FitSpec spec = baseSpec();
  // High pressures, so that 3 s logs grow the tube by 0.3-0.4 m and the drag, which grows with the
  // length, shows against the yield, which does not.
  const std::vector<double> truth{2.5, 1.2e-5, 1.0};
  // Starts 40 %, 42 % and 35 % off.
  spec.parameters = {param("base_station.growth.yield_kpa", 1.5, 0.2, 8.0),
                     param("base_station.growth.fluidity_mpspa", 1.7e-5, 1e-6, 1e-4),
                     param("base_station.growth.tail_drag_npm", 0.65, 0.0, 5.0)};
  std::mt19937 rng(14);
  spec.logs.push_back(makeLog("steps", {{9e3, 12e3, 10e3}, 1.0}, 3.0, spec, truth, rng));
  spec.logs.push_back(makeLog("high", {{13e3, 10.5e3}, 1.5}, 3.0, spec, truth, rng));
  spec.logs.push_back(makeLog("held", {{11e3, 9e3, 12.5e3}, 1.0}, 3.0, spec, truth, rng));
  spec.logs.back().held_out = true;

  sim::FitOptions options;
  options.jobs = 2;
  const sim::FitResult r = sim::fitParameters(spec, options);
  EXPECT_TRUE(r.converged) << r.termination;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const auto& p = r.parameters[i];
    SCOPED_TRACE(p.path);
    RecordProperty(p.path, std::to_string(p.value) + " +/- " + std::to_string(p.sigma));
    EXPECT_TRUE(std::isfinite(p.sigma));
    EXPECT_LE(std::abs(p.value - truth[i]), 3.0 * p.sigma) << p.value << " +/- " << p.sigma;
    EXPECT_LE(std::abs(p.value - truth[i]), 0.05 * truth[i]) << p.value;
  }
  // Fitted and held out alike, the length is matched to about the sensor noise.
  ASSERT_EQ(r.logs.size(), 3u);
  for (const auto& l : r.logs) {
    SCOPED_TRACE(l.name);
    EXPECT_TRUE(l.run.ok);
    EXPECT_LT(l.rmse_m, 2e-3);
    EXPECT_GT(l.final_length_m, 0.3);
  }
  EXPECT_TRUE(r.logs[2].held_out);
  EXPECT_GT(r.runs, 3);
}

// Yield and the reel's Coulomb friction both take a constant pressure off the
// growth (Y and 2 c_C / (r A)); only the slow change of the wound radius r tells them
// apart: the fit must say so.
TEST(Fit, ReportsATradeOffItCannotResolve) {
  scenes::FitSpec spec = baseSpec();
  const std::vector<double> truth{2.5, 0.004};
  spec.parameters = {param("base_station.growth.yield_kpa", 1.8, 0.2, 8.0),
                     param("base_station.reel.coulomb_nm", 0.006, 0.0, 0.05)};
  std::mt19937 rng(7);
  spec.logs.push_back(makeLog("const", {{6e3}, 10.0}, 2.0, spec, truth, rng));
  sim::FitOptions options;
  options.jobs = 2;
  const sim::FitResult r = sim::fitParameters(spec, options);
  ASSERT_EQ(r.correlation.rows(), 2);
  const double corr = r.correlation(0, 1);
  RecordProperty("correlation", std::to_string(corr));
  EXPECT_GT(std::abs(corr), 0.95) << corr;
  // And so the friction is known only to much worse than its own size.
  EXPECT_GT(r.parameters[1].sigma, 0.3 * truth[1]) << r.parameters[1].sigma;
}

}  // namespace
}  // namespace vine
