// sweep_table: the rows of a sweep's results table (`vinesim sweep`'s
// results.json and results.csv, and vinesim.sweep in Python), one per run,
// from the run's summary (summary.json + the metric keys of batch_run.h).
//
// Columns: the run's name and status, one column per override path used by
// any run of the selection (its value text, "" where the run does not set
// it), then the sweep's metrics followed by the standard ones. Metric values
// are numbers (booleans 0/1) where the summary has one, the text otherwise
// (state_hash), null where absent or null. Value types (nlohmann::json).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenes/batch.h"

namespace vine::sim {

// Metrics every results table carries after the sweep's own.
const std::vector<std::string>& standardSweepColumns();
// The sweep's metrics, then the standard ones not already among them.
std::vector<std::string> sweepMetricColumns(const std::vector<std::string>& sweep_metrics);
// Override paths of these runs, in order of first appearance.
std::vector<std::string> sweepOverrideColumns(const std::vector<const scenes::SweepRun*>& runs);

// The value text the run gives an override path ("" when it does not set it).
std::string overrideValue(const scenes::SweepRun& run, const std::string& path);
// One results.json row: {"run", "status", "overrides": {path: text}, "metrics": {name: value}}.
nlohmann::json sweepResultRow(const scenes::SweepRun& run, const nlohmann::json& summary,
                              const std::vector<std::string>& override_columns,
                              const std::vector<std::string>& metric_columns);

}  // namespace vine::sim
