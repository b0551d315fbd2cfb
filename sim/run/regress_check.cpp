#include "sim/run/regress_check.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

namespace vine::sim {

namespace fs = std::filesystem;

std::string goldenDirectory(const std::string& cases_path) {
  const fs::path p(cases_path);
  return (p.parent_path() / (p.stem().string() + ".golden")).string();
}

std::string referenceTipPathFile(const std::string& cases_path, const std::string& case_name) {
  return goldenDirectory(cases_path) + "/" + safeRunName(case_name) + ".tip.csv";
}

scenes::LoadResult<std::vector<std::optional<TipPath>>> loadReferenceTipPaths(
    const std::string& cases_path, const std::vector<scenes::RegressionCase>& cases) {
  std::vector<std::optional<TipPath>> references(cases.size());
  std::vector<scenes::Diagnostic> diags;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string ref = referenceTipPathFile(cases_path, cases[i].name);
    if (!fs::exists(ref)) continue;
    auto path = readTipPathCsv(ref);
    if (path.ok()) {
      references[i] = std::move(*path.value);
    } else {
      diags.insert(diags.end(), path.diagnostics.begin(), path.diagnostics.end());
    }
  }
  if (!diags.empty()) return scenes::LoadResult<std::vector<std::optional<TipPath>>>::failure(std::move(diags));
  return scenes::LoadResult<std::vector<std::optional<TipPath>>>::success(std::move(references));
}

std::vector<MetricVerdict> checkCase(const scenes::RegressionCase& c, const BatchRunResult& result) {
  std::vector<MetricVerdict> verdicts;
  for (const auto& m : c.metrics) {
    MetricVerdict v;
    v.case_name = c.name;
    v.metric = m.metric;
    v.golden = m.golden;
    v.tolerance = m.tolerance;
    v.exact = scenes::isExactMetric(m.metric);
    v.golden_shown = v.exact ? m.golden_text : fmt::format("{}", m.golden);
    v.value = metricValue(result.summary, m.metric);
    v.got = metricText(result.summary, m.metric);
    v.pass = v.exact ? v.got == m.golden_text : v.value && std::abs(*v.value - m.golden) <= m.tolerance;
    if (result.exit_code != 0) {
      v.pass = false;
      v.note = " (the run failed: " + result.error + ")";
    }
    verdicts.push_back(v);
  }
  return verdicts;
}

}  // namespace vine::sim
