#include "sim/fit/fitter.h"

#include <ceres/ceres.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

#include "scenes/scene_loader.h"
#include "sim/run/batch_run.h"

namespace vine::sim {

namespace {

constexpr double kRelativeStep = 1e-2;
constexpr double kSpanStep = 0.01;
constexpr double kSingularCutoff = 1e-9;

// Runs the logs at many parameter vectors, in parallel, remembering results
// by the exact values (Ceres evaluates the accepted point twice: once for its
// cost, again with the Jacobian).
class LogRunner {
 public:
  LogRunner(const scenes::FitSpec& spec, std::vector<std::size_t> logs, unsigned jobs)
      : spec_(spec), logs_(std::move(logs)), jobs_(jobs) {}

  // Results per point, per log (in logs_ order).
  std::vector<std::vector<LogRunResult>> run(const std::vector<std::vector<double>>& points) {
    std::vector<std::vector<LogRunResult>> out(points.size(), std::vector<LogRunResult>(logs_.size()));
    std::vector<std::pair<std::size_t, std::size_t>> todo;
    for (std::size_t p = 0; p < points.size(); ++p) {
      if (auto it = cache_.find(points[p]); it != cache_.end()) {
        out[p] = it->second;
      } else {
        for (std::size_t l = 0; l < logs_.size(); ++l) todo.emplace_back(p, l);
      }
    }
    std::mutex mutex;
    runParallel(todo.size(), jobs_, [&](std::size_t i) {
      const auto [p, l] = todo[i];
      scenes::SceneLoadOptions options;
      options.robot = spec_.robot;
      scenes::LoadResult<scenes::Scene> scene =
          scenes::loadScene(spec_.scene, scenes::parameterOverrides(spec_, points[p]), options);
      LogRunResult r;
      if (!scene.ok()) {
        r.error = scene.diagnostics.empty() ? "the scene does not load" : scenes::formatDiagnostic(scene.diagnostics[0]);
      } else {
        r = runLog(*scene.value, spec_.logs[logs_[l]]);
      }
      const std::lock_guard<std::mutex> lock(mutex);
      out[p][l] = std::move(r);
    });
    runs_ += static_cast<long>(todo.size());
    for (std::size_t p = 0; p < points.size(); ++p) {
      if (cache_.size() > 64) cache_.clear();
      cache_[points[p]] = out[p];
    }
    return out;
  }
  long runs() const { return runs_; }

 private:
  const scenes::FitSpec& spec_;
  std::vector<std::size_t> logs_;
  unsigned jobs_;
  std::map<std::vector<double>, std::vector<LogRunResult>> cache_;
  long runs_ = 0;
};

// The residual vector of one point; false when a run failed.
bool residualsOf(const scenes::FitSpec& spec, const std::vector<std::size_t>& fitted,
                 const std::vector<LogRunResult>& runs, const std::vector<double>& values, double* out) {
  std::size_t k = 0;
  for (std::size_t l = 0; l < fitted.size(); ++l) {
    const scenes::FitLog& log = spec.logs[fitted[l]];
    const LogRunResult& r = runs[l];
    if (!r.ok) return false;
    const double scale = std::sqrt(log.weight) / log.sigma_m;
    for (std::size_t i = 0; i < r.measured_m.size(); ++i) out[k++] = scale * (r.simulated_m[i] - r.measured_m[i]);
  }
  for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
    if (const auto& prior = spec.parameters[j].prior) out[k++] = (values[j] - prior->mean) / prior->sigma;
  }
  return true;
}

int residualCount(const scenes::FitSpec& spec, const std::vector<std::size_t>& fitted) {
  int n = 0;
  for (std::size_t l : fitted) {
    const scenes::FitLog& log = spec.logs[l];
    n += static_cast<int>(log.log.t_s.size()) * (log.observe == scenes::Observed::Tip ? 3 : 1);
  }
  for (const auto& p : spec.parameters) n += p.prior ? 1 : 0;
  return n;
}

double stepOf(const scenes::FitParameter& p, double value) {
  const double h = kRelativeStep * std::max(std::abs(value), kSpanStep * (p.max - p.min));
  return value + h > p.max ? -h : h;  // inward at the upper bound
}

class TwinCost final : public ceres::CostFunction {
 public:
  TwinCost(const scenes::FitSpec& spec, std::vector<std::size_t> fitted, LogRunner& runner)
      : spec_(spec), fitted_(std::move(fitted)), runner_(runner) {
    set_num_residuals(residualCount(spec_, fitted_));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(spec_.parameters.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const std::size_t p = spec_.parameters.size();
    const std::vector<double> x(parameters[0], parameters[0] + p);
    std::vector<std::vector<double>> points{x};
    std::vector<double> steps(p, 0.0);
    const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    if (want_jacobian) {
      for (std::size_t j = 0; j < p; ++j) {
        steps[j] = stepOf(spec_.parameters[j], x[j]);
        std::vector<double> xj = x;
        xj[j] += steps[j];
        points.push_back(xj);
      }
    }
    const auto runs = runner_.run(points);
    if (!residualsOf(spec_, fitted_, runs[0], x, residuals)) return false;
    if (!want_jacobian) return true;
    const int n = num_residuals();
    std::vector<double> rj(static_cast<std::size_t>(n));
    for (std::size_t j = 0; j < p; ++j) {
      if (!residualsOf(spec_, fitted_, runs[j + 1], points[j + 1], rj.data())) return false;
      for (int i = 0; i < n; ++i) {
        jacobians[0][static_cast<std::size_t>(i) * p + j] = (rj[static_cast<std::size_t>(i)] - residuals[i]) / steps[j];
      }
    }
    return true;
  }

 private:
  const scenes::FitSpec& spec_;
  std::vector<std::size_t> fitted_;
  LogRunner& runner_;
};

class Progress final : public ceres::IterationCallback {
 public:
  Progress(const FitOptions& options, const LogRunner& runner, const double* x, std::size_t p)
      : options_(options), runner_(runner), x_(x), p_(p) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (options_.progress) options_.progress({s.iteration, s.cost, runner_.runs(), std::vector<double>(x_, x_ + p_)});
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const FitOptions& options_;
  const LogRunner& runner_;
  const double* x_;
  std::size_t p_;
};

}  // namespace

FitResult fitParameters(const scenes::FitSpec& spec, const FitOptions& options) {
  const std::size_t p = spec.parameters.size();
  std::vector<std::size_t> fitted;
  std::vector<std::size_t> all;
  for (std::size_t l = 0; l < spec.logs.size(); ++l) {
    all.push_back(l);
    if (!spec.logs[l].held_out) fitted.push_back(l);
  }
  LogRunner runner(spec, fitted, std::max(1U, options.jobs));
  std::vector<double> x;
  for (const auto& q : spec.parameters) x.push_back(q.start);
  {
    const auto start = runner.run({x});
    for (std::size_t l = 0; l < fitted.size(); ++l) {
      if (!start[0][l].ok) {
        throw std::runtime_error("log '" + spec.logs[fitted[l]].name + "' at the start values: " + start[0][l].error);
      }
    }
  }

  ceres::Problem problem;
  auto* cost = new TwinCost(spec, fitted, runner);  // owned by the problem
  problem.AddResidualBlock(cost, nullptr, x.data());
  for (std::size_t j = 0; j < p; ++j) {
    problem.SetParameterLowerBound(x.data(), static_cast<int>(j), spec.parameters[j].min);
    problem.SetParameterUpperBound(x.data(), static_cast<int>(j), spec.parameters[j].max);
  }
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = spec.max_iterations;
  // A relative decrease below 1e-6 is a change of the chi-square far below 1 (0.0014 for N = 1500), which
  // moves no parameter by a visible fraction of its sigma; it is also the size of the runs' round-off
  // (CVODE's adaptive steps), so asking for less only spends runs on noise.
  so.function_tolerance = 1e-6;
  // Ceres improves a step clipped by a bound with a projected line search, whose every trial needs a
  // Jacobian (p + 1 runs per log); measured on the worked example it spent 400 runs without a better
  // point. The clipped step alone is taken instead.
  so.max_num_line_search_step_size_iterations = 0;
  so.parameter_tolerance = 1e-6;
  so.gradient_tolerance = 1e-12;
  so.num_threads = 1;  // the parallelism is in the runs
  so.logging_type = ceres::SILENT;
  so.update_state_every_iteration = true;
  Progress progress(options, runner, x.data(), p);
  so.callbacks.push_back(&progress);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);

  FitResult r;
  r.initial_cost = summary.initial_cost;
  r.final_cost = summary.final_cost;
  r.iterations = static_cast<int>(summary.iterations.size()) - 1;
  r.converged = summary.termination_type == ceres::CONVERGENCE;
  r.termination = summary.message;
  r.residual_count = cost->num_residuals();

  // The Jacobian for the uncertainty: central differences at the optimum (second order, so the
  // estimate does not lean on the step Ceres's forward differences happened to take), from runs of its own.
  const int n = r.residual_count;
  std::vector<double> res(static_cast<std::size_t>(n));
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jac(n, static_cast<Eigen::Index>(p));
  {
    LogRunner fresh(spec, fitted, std::max(1U, options.jobs));
    std::vector<std::vector<double>> points{x};
    std::vector<double> steps(p);
    for (std::size_t j = 0; j < p; ++j) {
      const scenes::FitParameter& q = spec.parameters[j];
      // A central pair within the bounds: the step shrinks to fit against a bound it would cross.
      const double h = std::min({std::abs(stepOf(q, x[j])), x[j] - q.min > 0.0 ? x[j] - q.min : HUGE_VAL,
                                 q.max - x[j] > 0.0 ? q.max - x[j] : HUGE_VAL});
      steps[j] = h;
      for (const double sign : {1.0, -1.0}) {
        std::vector<double> xj = x;
        xj[j] = std::clamp(x[j] + sign * h, q.min, q.max);
        points.push_back(xj);
      }
    }
    const auto runs = fresh.run(points);
    r.runs_uncertainty = fresh.runs();
    if (!residualsOf(spec, fitted, runs[0], x, res.data())) throw std::runtime_error("a run failed at the fitted values");
    std::vector<double> plus(static_cast<std::size_t>(n));
    std::vector<double> minus(static_cast<std::size_t>(n));
    for (std::size_t j = 0; j < p; ++j) {
      if (!residualsOf(spec, fitted, runs[1 + 2 * j], points[1 + 2 * j], plus.data()) ||
          !residualsOf(spec, fitted, runs[2 + 2 * j], points[2 + 2 * j], minus.data())) {
        throw std::runtime_error("a run failed next to the fitted values");
      }
      const double span = points[1 + 2 * j][j] - points[2 + 2 * j][j];
      for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        jac(i, static_cast<Eigen::Index>(j)) = span > 0.0 ? (plus[k] - minus[k]) / span : 0.0;
      }
    }
  }
  double ssr = 0.0;
  for (double v : res) ssr += v * v;
  const double dof = std::max(1, n - static_cast<int>(p));
  const double s2 = ssr / dof;
  // Columns scaled to unit norm first, so the cut-off compares like with like.
  Eigen::VectorXd scale(static_cast<Eigen::Index>(p));
  for (Eigen::Index j = 0; j < scale.size(); ++j) {
    const double norm = jac.col(j).norm();
    scale[j] = norm > 0.0 ? norm : 1.0;
  }
  const Eigen::MatrixXd js = jac * scale.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(js, Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  const Eigen::MatrixXd& v = svd.matrixV();
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd cov_scaled = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
  std::vector<bool> undetermined(p, false);
  for (Eigen::Index k = 0; k < sv.size(); ++k) {
    r.singular_values.push_back(sv[k]);
    if (sv[k] > kSingularCutoff * sv[0]) {
      cov_scaled += v.col(k) * v.col(k).transpose() / (sv[k] * sv[k]);
    } else {
      for (Eigen::Index j = 0; j < v.rows(); ++j) {
        if (std::abs(v(j, k)) > 1e-6) undetermined[static_cast<std::size_t>(j)] = true;
      }
    }
  }
  r.covariance = s2 * scale.cwiseInverse().asDiagonal() * cov_scaled * scale.cwiseInverse().asDiagonal();
  r.correlation = Eigen::MatrixXd(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
  for (std::size_t j = 0; j < p; ++j) {
    const auto J = static_cast<Eigen::Index>(j);
    FittedParameter fp;
    fp.path = spec.parameters[j].path;
    fp.start = spec.parameters[j].start;
    fp.value = x[j];
    fp.sigma = undetermined[j] ? inf : std::sqrt(r.covariance(J, J));
    fp.at_bound = x[j] <= spec.parameters[j].min || x[j] >= spec.parameters[j].max;
    r.parameters.push_back(fp);
    if (undetermined[j]) {
      r.covariance.row(J).setConstant(inf);
      r.covariance.col(J).setConstant(inf);
    }
  }
  for (std::size_t i = 0; i < p; ++i) {
    for (std::size_t j = 0; j < p; ++j) {
      const double si = r.parameters[i].sigma;
      const double sj = r.parameters[j].sigma;
      const auto I = static_cast<Eigen::Index>(i);
      const auto J = static_cast<Eigen::Index>(j);
      r.correlation(I, J) = std::isfinite(si) && std::isfinite(sj) && si > 0.0 && sj > 0.0
                                ? r.covariance(I, J) / (si * sj)
                                : (i == j ? 1.0 : NAN);
    }
  }

  // Every log, held-out ones too, at the fitted values.
  LogRunner scorer(spec, all, std::max(1U, options.jobs));
  const auto final_runs = scorer.run({x});
  r.runs = runner.runs() + r.runs_uncertainty + scorer.runs();
  for (std::size_t l = 0; l < spec.logs.size(); ++l) {
    const scenes::FitLog& log = spec.logs[l];
    FittedLog fl;
    fl.name = log.name;
    fl.held_out = log.held_out;
    fl.observe = log.observe;
    fl.run = final_runs[0][l];
    fl.rmse_m = fl.run.ok ? rmse(fl.run, log.observe) : NAN;
    fl.final_length_m = log.log.length_m ? log.log.length_m->values.back() : fl.run.final_length_m;
    fl.rmse_pct_of_final_length = fl.final_length_m > 0.0 ? 100.0 * fl.rmse_m / fl.final_length_m : NAN;
    r.logs.push_back(std::move(fl));
  }
  return r;
}

}  // namespace vine::sim
