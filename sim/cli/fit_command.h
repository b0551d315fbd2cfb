// `vinesim fit FIT.yaml [--out DIR] [--jobs N] [--quiet]`: fits robot-file
// parameters to measured logs (sim/fit/fitter.h) and writes, only once the
// fit is done, DIR/fit.json, the fitted robot file DIR/<robot>_fitted.yaml
// (a valid `run --robot` input), and per log DIR/<log>.csv and
// DIR/<log>.png (measured against simulated, gnuplot). Progress on stderr.
#pragma once

#include <string>

namespace vine::cli {

struct FitOptions {
  std::string fit;      // the fit file
  std::string out_dir;  // "" = out/fit/<fit name>
  unsigned jobs = 2;    // runs at once
  bool quiet = false;
};

int fitCommand(const FitOptions& options, const std::string& vinesim_version);

}  // namespace vine::cli
