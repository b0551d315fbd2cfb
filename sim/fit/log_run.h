// log_run: one twin run of a scene driven by a measured-input log (as `run
// --inputs`), compared with what the log observed: the everted length, or
// the tip position, at every row of the log. The simulated value at a row's
// time is interpolated linearly between the two physics steps around it.
//
// Units: residuals in units of the log's sigma (dimensionless), lengths [m].
// Deterministic: the same scene and log give bit-identical results.
#pragma once

#include <string>
#include <vector>

#include "scenes/fit_file.h"
#include "scenes/scene.h"

namespace vine::sim {

struct LogRunResult {
  bool ok = false;            // false: the run diverged or failed (error says why)
  std::string error;
  // Per row of the log: the observed values and the simulated ones (length:
  // one per row; tip: x, y, z per row, row-major).
  std::vector<double> measured_m;
  std::vector<double> simulated_m;
  double final_length_m = 0.0;  // the simulated everted length at the log's end
};

LogRunResult runLog(const scenes::Scene& scene, const scenes::FitLog& log);

// Root-mean-square of simulated - measured [m] (tip: of the 3-D distance).
double rmse(const LogRunResult& r, scenes::Observed observe);

}  // namespace vine::sim
