// fit_file: a fit file (`vinesim fit FIT.yaml`, kind: fit), compiled and
// checked: the scene and the robot file to start from, the parameters to fit
// by their robot-file path with bounds and optional priors, and the measured
// logs with the channel each is matched on. Format: docs/file-formats.md "Fit
// file".
//
// Checked before any run: every log parses (scenes/measured_log.h) and holds
// its observed channel; every parameter path is one the robot file accepts
// (the scene is loaded with the parameters at their start values, so an
// unknown path or a value out of range is reported at the parameter's line);
// the start lies within the bounds. Units: a parameter's value, bounds and
// prior are in the unit its path names (yield_kpa: kPa). Value types.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenes/diagnostic.h"
#include "scenes/measured_log.h"
#include "scenes/overrides.h"

namespace vine::scenes {

struct Prior {
  double mean = 0.0;   // in the parameter's unit
  double sigma = 0.0;  // > 0, same unit
};

struct FitParameter {
  std::string path;  // robot-file path ("base_station.growth.yield_kpa")
  SourceMark mark;   // the parameter's item in the fit file
  double start = 0.0;
  double min = 0.0;
  double max = 0.0;  // min < max, min <= start <= max
  std::optional<Prior> prior;
};

enum class Observed { Length, Tip };

struct FitLog {
  std::string name;   // unique in the fit: `name`, else the file's stem ("p20" for logs/p20.csv)
  MeasuredLog log;
  Observed observe = Observed::Length;
  double weight = 1.0;    // > 0: multiplies the log's squared residuals
  double sigma_m = 1e-3;  // the observation's noise [m]: residuals are in units of it
  bool held_out = false;  // validation only: run and scored, not fitted
  SourceMark mark;
};

struct FitSpec {
  std::string source;     // the fit file
  std::string name;
  std::string scene;      // resolved relative to the fit file
  std::string robot;      // robot file, resolved relative to the fit file
  std::vector<FitParameter> parameters;
  std::vector<FitLog> logs;  // at least one fitted
  int max_iterations = 30;
};

// The `--set` overrides that put the parameters at `values` (same order as
// spec.parameters), for the scene loader ("robot.<path>=<value>").
std::vector<Override> parameterOverrides(const FitSpec& spec, const std::vector<double>& values);

LoadResult<FitSpec> loadFitFile(const std::string& path);
LoadResult<FitSpec> loadFitText(const std::string& path, const std::string& text);

}  // namespace vine::scenes
