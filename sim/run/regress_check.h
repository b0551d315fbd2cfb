// regress_check: the verdicts of regression cases (`vinesim regress` and
// vinesim.regress in Python): each metric of a case compared with its golden
// value, and the reference tip paths an earlier `--update` stored.
//
// A metric passes when |value - golden| <= tolerance, or, for the exact
// metrics (scenes::isExactMetric: state_hash), when its text equals the
// golden text. Every metric of a run that failed (exit code 3) misses.
// Units: the metric's own (its summary.json key names it). Value types.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenes/batch.h"
#include "scenes/diagnostic.h"
#include "sim/run/batch_run.h"

namespace vine::sim {

struct MetricVerdict {
  std::string case_name;
  std::string metric;
  double golden = 0.0;
  double tolerance = 0.0;
  std::string golden_shown;     // the golden as printed (exact metrics: the golden string)
  bool exact = false;           // compared as text
  std::string got;              // the value as printed (metricText)
  std::optional<double> value;  // none: null or missing
  bool pass = false;
  std::string note;             // why it failed when the run did
};

// CASES.golden next to CASES.yaml: where --update keeps the reference tip paths.
std::string goldenDirectory(const std::string& cases_path);
// The reference tip path file of one case.
std::string referenceTipPathFile(const std::string& cases_path, const std::string& case_name);
// Per case, its reference tip path when one is stored (none otherwise).
scenes::LoadResult<std::vector<std::optional<TipPath>>> loadReferenceTipPaths(
    const std::string& cases_path, const std::vector<scenes::RegressionCase>& cases);

// The verdict of each of the case's metrics on its run's result, in the case's order.
std::vector<MetricVerdict> checkCase(const scenes::RegressionCase& regression_case, const BatchRunResult& result);

}  // namespace vine::sim
