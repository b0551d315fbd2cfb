#include "sim/run/sweep_table.h"

#include <algorithm>

#include "sim/run/batch_run.h"

namespace vine::sim {

using nlohmann::json;

const std::vector<std::string>& standardSweepColumns() {
  static const std::vector<std::string> cols{"grown_length_m",
                                             "slack_max_m",
                                             "growth_overshoot_max_mps",
                                             "growth_speed_rms_error_mps",
                                             "obstacles_passed",
                                             "completion_time_s",
                                             "buckled",
                                             "state_hash"};
  return cols;
}

std::vector<std::string> sweepMetricColumns(const std::vector<std::string>& sweep_metrics) {
  std::vector<std::string> cols = sweep_metrics;
  for (const auto& m : standardSweepColumns()) {
    if (std::find(cols.begin(), cols.end(), m) == cols.end()) cols.push_back(m);
  }
  return cols;
}

std::vector<std::string> sweepOverrideColumns(const std::vector<const scenes::SweepRun*>& runs) {
  std::vector<std::string> cols;
  for (const scenes::SweepRun* run : runs) {
    for (const auto& o : run->run.overrides) {
      if (std::find(cols.begin(), cols.end(), o.path) == cols.end()) cols.push_back(o.path);
    }
  }
  return cols;
}

std::string overrideValue(const scenes::SweepRun& run, const std::string& path) {
  std::string value;
  for (const auto& o : run.run.overrides) {
    if (o.path == path) value = o.value;  // the last one applied wins
  }
  return value;
}

json sweepResultRow(const scenes::SweepRun& run, const json& summary, const std::vector<std::string>& override_columns,
                    const std::vector<std::string>& metric_columns) {
  json row{{"run", run.name}, {"status", summary.value("status", std::string("?"))}};
  json overrides = json::object();
  for (const auto& c : override_columns) overrides[c] = overrideValue(run, c);
  json metrics = json::object();
  for (const auto& c : metric_columns) {
    if (const auto v = metricValue(summary, c)) {
      metrics[c] = *v;
    } else {
      const std::string t = metricText(summary, c);
      metrics[c] = t == "null" ? json(nullptr) : json(t);
    }
  }
  row["overrides"] = overrides;
  row["metrics"] = metrics;
  return row;
}

}  // namespace vine::sim
