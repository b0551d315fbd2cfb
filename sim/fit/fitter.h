// fitter: `vinesim fit`: bounded nonlinear least squares of robot-file
// parameters against measured logs, solved by Ceres Solver
// (Levenberg-Marquardt, dense QR), every residual evaluation a set of twin
// runs (sim/fit/log_run.h).
//
// Residuals: per fitted log and row, sqrt(weight) (simulated - measured) /
// sigma (tip logs: x, y, z each); per prior, (value - mean) / sigma. The
// solver's Jacobian is by forward differences, step h = 1e-2 x max(|value|,
// 1 % of the bounds' span) (inward at a bound), its p + 1 runs per log done
// in parallel on `jobs` threads. Every run is deterministic, but carries
// the round-off of CVODE's adaptive steps (about 1e-6 of the length): the
// step is large enough that this stays below 1 % of the differences
// (docs/design/fit.md). Uncertainty at the optimum: from a Jacobian of
// central differences (+/- h, within the bounds; 2p + 1 runs per log, their
// own), covariance s^2 (J^T J)^-1
// with s^2 = sum r^2 / (N - p) (the reduced chi-square: the stated sigma
// need not be right), by SVD; a direction whose singular value is below
// 1e-9 of the largest is not identifiable (its parameters' sigma is
// infinite). Units: each parameter in its path's unit.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "scenes/fit_file.h"
#include "sim/fit/log_run.h"

namespace vine::sim {

struct FitProgress {
  int iteration = 0;
  double cost = 0.0;      // 1/2 sum r^2 at the current values
  long runs = 0;          // twin runs so far
  std::vector<double> values;
};

struct FitOptions {
  unsigned jobs = 2;  // runs at once (threads)
  std::function<void(const FitProgress&)> progress;  // after every iteration (may be empty)
};

struct FittedParameter {
  std::string path;
  double start = 0.0;
  double value = 0.0;
  double sigma = 0.0;   // 1-sigma uncertainty; +inf when not identifiable
  bool at_bound = false;  // the optimum lies on min or max (sigma is then a local estimate)
};

struct FittedLog {
  std::string name;
  bool held_out = false;
  scenes::Observed observe = scenes::Observed::Length;
  double rmse_m = 0.0;
  double final_length_m = 0.0;     // the measured final length when the log has one, else the simulated
  double rmse_pct_of_final_length = 0.0;
  LogRunResult run;                // at the fitted values
};

struct FitResult {
  std::vector<FittedParameter> parameters;
  Eigen::MatrixXd covariance;   // p x p, in the parameters' units (inf entries: not identifiable)
  Eigen::MatrixXd correlation;  // p x p (NaN where a sigma is infinite)
  std::vector<double> singular_values;  // of the scaled Jacobian at the optimum, largest first
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int residual_count = 0;
  int iterations = 0;
  long runs = 0;                // all twin runs: the solver's, the uncertainty's, the final scoring's
  long runs_uncertainty = 0;     // of which the central-difference Jacobian at the optimum
  bool converged = false;
  std::string termination;      // Ceres's message
  std::vector<FittedLog> logs;  // every log of the spec, fitted and held out, in file order
};

// Throws std::runtime_error when a run at the start fails (the starting robot diverges on a log).
FitResult fitParameters(const scenes::FitSpec& spec, const FitOptions& options);

}  // namespace vine::sim
