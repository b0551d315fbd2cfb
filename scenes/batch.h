// batch: regression-case files (`vinesim regress`) and sweep files
// (`vinesim sweep`), compiled and checked; every referenced scene is loaded
// with the item's overrides, so a bad path or value is found before any run.
//
// Units: golden values and tolerances in the metric's own unit (the
// summary.json key names it, e.g. grown_length_m). Value types.
#pragma once

#include <string>
#include <vector>

#include "scenes/diagnostic.h"
#include "scenes/overrides.h"
#include "scenes/robot.h"

namespace vine::scenes {

// What one run needs besides the scene file.
struct RunSpec {
  std::string scene;              // resolved relative to the case/sweep file
  std::string robot;              // preset or file ("" = the scene's)
  std::string teleop;             // file ("" = the scene's)
  std::vector<Override> overrides;
};

struct MetricCheck {
  std::string metric;       // summary.json path: "grown_length_m", "tip_position_m.2", "obstacles.aperture.passed"
  double golden = 0.0;      // booleans as 0/1
  double tolerance = 0.0;   // absolute, >= 0: |value - golden| <= tolerance passes
  std::string golden_text;  // exact metrics (isExactMetric) only: the golden string, compared byte for byte
};

struct RegressionCase {
  std::string name;
  RunSpec run;
  std::vector<MetricCheck> metrics;
};

struct CaseFile {
  std::vector<RegressionCase> cases;
};

struct SweepRun {
  std::string name;  // "<sweep>/<index>" for grid points, the item's name for lists
  RunSpec run;
};

struct SweepFile {
  std::string name;
  std::vector<std::string> metrics;  // summary.json paths to tabulate
  std::vector<SweepRun> runs;        // grid expanded in row-major order of the file's axes
};

// Metric paths a case may check: numeric summary.json keys of SPEC, an
// index into tip_position_m, obstacles.<name>.{passed,time_s,knocked_over,displaced},
// or the exact state_hash.
bool isKnownMetric(const std::string& metric);
// Metrics compared as text, exactly, with no tolerance: "state_hash".
bool isExactMetric(const std::string& metric);

// True for "competition" and "archaeology".
bool robotIsPreset(const std::string& name);

LoadResult<CaseFile> loadCaseFile(const std::string& path);
LoadResult<SweepFile> loadSweepFile(const std::string& path);
// The same for text already in memory, as if read from `path` (marks, and
// the directory that scene references are relative to).
LoadResult<CaseFile> loadCaseText(const std::string& path, const std::string& text);
LoadResult<SweepFile> loadSweepText(const std::string& path, const std::string& text);

}  // namespace vine::scenes
