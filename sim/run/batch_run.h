// batch_run: what `vinesim regress` and `vinesim sweep` share: load one
// RunSpec's scene with its overrides, run it to the end headless, and return
// its summary.json (with the metrics of sim/run/metrics.h added as top-level
// keys) and its tip path; and a pool that runs many such jobs on threads.
//
// Every job owns its scene, Scenario and recorder; nothing is shared between
// jobs, so a job's result does not depend on which thread ran it or on how
// many ran at once (see runParallel for the check of shared state).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenes/batch.h"
#include "scenes/diagnostic.h"
#include "sim/run/metrics.h"

namespace vine::sim {

struct BatchRunResult {
  int exit_code = 0;                          // SPEC: 0 ran, 2 bad input, 3 diverged / internal error
  std::vector<scenes::Diagnostic> diagnostics;  // exit_code 2
  std::string error;                          // exit_code 3: what went wrong
  bool interrupted = false;                   // `stop` ended the run early (exit_code stays 0)
  nlohmann::json summary;                     // summary.json + metric keys; null when exit_code 2
  RunMetrics metrics;
  TipPath tip_path;
};

// Runs spec to the end. `reference` (may be null): tip path for
// tip_path_deviation_m. `stop` (may be empty) is asked between steps; when
// it says true the run ends there, with `interrupted` set and the summary
// marked incomplete. Never throws: failures are in the result.
BatchRunResult runToEnd(const scenes::RunSpec& spec, const TipPath* reference, const std::string& vinesim_version,
                        const std::function<bool()>& stop = {});

// The value of a metric path (scenes::isKnownMetric names, plus the metric
// keys added here) in a summary: numbers as is, booleans 0/1; none when the
// key is absent, null (e.g. an obstacle never passed has time_s null) or a
// string (state_hash: compare it with metricText).
std::optional<double> metricValue(const nlohmann::json& summary, const std::string& metric);
// The value as text for tables: shortest round-trip numbers, true/false,
// strings as they are, "null".
std::string metricText(const nlohmann::json& summary, const std::string& metric);

// A run or case name as a relative path: each '/'-separated part keeps
// [A-Za-z0-9._-] and has other characters replaced by '_'; empty, "." and
// ".." parts become "_", so the result stays below the directory it is
// joined to. "aperture/3" stays "aperture/3".
std::string safeRunName(const std::string& name);

// The keys runToEnd adds to summary.json (in this order).
const std::vector<std::string>& addedMetricKeys();

// Calls job(i) for i in [0, count) on `threads` worker threads (>= 1), each
// index exactly once, in any order. Exceptions from a job are caught and
// rethrown (the first) after all workers have stopped.
void runParallel(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& job);

}  // namespace vine::sim
