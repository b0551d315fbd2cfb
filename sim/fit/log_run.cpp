#include "sim/fit/log_run.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "sim/run/scenario.h"

namespace vine::sim {

namespace {

struct Sample {
  double t_s = 0.0;
  double length_m = 0.0;
  Eigen::Vector3d tip_m = Eigen::Vector3d::Zero();
};

Sample sampleOf(const Scenario& s) {
  const VineBody& b = s.twin().body().body();
  return {s.twin().time(), b.grownLength(), b.tipPosition()};
}

}  // namespace

LogRunResult runLog(const scenes::Scene& scene, const scenes::FitLog& log) {
  LogRunResult r;
  const scenes::MeasuredLog& m = log.log;
  const bool tip = log.observe == scenes::Observed::Tip;
  for (std::size_t i = 0; i < m.t_s.size(); ++i) {
    if (tip) {
      for (const auto& c : m.tip_m) r.measured_m.push_back(c->values[i]);
    } else {
      r.measured_m.push_back(m.length_m->values[i]);
    }
  }
  try {
    ScenarioSettings settings;
    settings.duration_s = m.t_s.back();
    // Not owned: the log outlives the run (aliasing constructor, no deleter).
    settings.inputs = std::shared_ptr<const scenes::MeasuredLog>(std::shared_ptr<const void>(), &m);
    Scenario scenario(scene, settings);
    Sample before = sampleOf(scenario);
    Sample after = before;
    std::size_t row = 0;
    const auto emit = [&](std::size_t k) {
      const double t = m.t_s[k];
      const double w = after.t_s > before.t_s ? std::clamp((t - before.t_s) / (after.t_s - before.t_s), 0.0, 1.0) : 1.0;
      if (tip) {
        const Eigen::Vector3d p = before.tip_m + w * (after.tip_m - before.tip_m);
        for (int c = 0; c < 3; ++c) r.simulated_m.push_back(p[c]);
      } else {
        r.simulated_m.push_back(before.length_m + w * (after.length_m - before.length_m));
      }
    };
    while (row < m.t_s.size() && m.t_s[row] <= after.t_s) emit(row++);
    while (row < m.t_s.size() && scenario.step() == RunStatus::Running) {
      before = after;
      after = sampleOf(scenario);
      while (row < m.t_s.size() && m.t_s[row] <= after.t_s) emit(row++);
    }
    if (scenario.status() == RunStatus::Diverged) {
      r.error = "the run diverged at t = " + std::to_string(scenario.twin().time()) + " s: " + scenario.divergence();
      return r;
    }
    // The run ends on the physics step at or after the last row; rows it did not reach hold its end.
    before = after;
    while (row < m.t_s.size()) emit(row++);
    r.final_length_m = after.length_m;
    r.ok = true;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

double rmse(const LogRunResult& r, scenes::Observed observe) {
  const std::size_t dim = observe == scenes::Observed::Tip ? 3 : 1;
  const std::size_t rows = r.measured_m.size() / dim;
  if (rows == 0 || r.simulated_m.size() != r.measured_m.size()) return NAN;
  double sum = 0.0;
  for (std::size_t i = 0; i < r.measured_m.size(); ++i) {
    const double d = r.simulated_m[i] - r.measured_m[i];
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(rows));
}

}  // namespace vine::sim
