#include "python/src/batch_binding.h"

#include <pybind11/stl.h>

#include <fmt/core.h>

#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "python/src/input_error.h"
#include "python/src/json_convert.h"
#include "python/src/scene_binding.h"
#include "scenes/batch.h"
#include "scenes/scene_loader.h"
#include "sim/run/batch_run.h"
#include "sim/run/regress_check.h"
#include "sim/run/sweep_table.h"

namespace vine::python {
namespace py = pybind11;

namespace {

unsigned threadsFor(const py::object& jobs) {
  if (jobs.is_none()) return std::max(1U, std::thread::hardware_concurrency());
  const long n = jobs.cast<long>();
  if (n < 1) throw std::invalid_argument("jobs must be >= 1");
  return static_cast<unsigned>(n);
}

// Runs every spec to its end on `threads` threads, GIL released, with a
// progress line per finished run on stderr unless quiet.
std::vector<sim::BatchRunResult> runAll(const std::vector<scenes::RunSpec>& specs, const std::vector<std::string>& names,
                                        const std::vector<const sim::TipPath*>& references, unsigned threads,
                                        bool quiet) {
  std::vector<sim::BatchRunResult> results(specs.size());
  py::gil_scoped_release release;
  std::mutex mutex;
  std::size_t done = 0;
  sim::runParallel(specs.size(), threads, [&](std::size_t i) {
    results[i] = sim::runToEnd(specs[i], references.empty() ? nullptr : references[i], VINESIM_VERSION);
    if (quiet) return;
    std::lock_guard<std::mutex> lock(mutex);
    fmt::print(stderr, "[{}/{}] {}: {} ({:.1f} s)\n", ++done, specs.size(), names[i],
               results[i].summary.is_object() ? results[i].summary.value("status", std::string("?")) : "bad input",
               results[i].summary.is_object() ? results[i].summary.value("wall_time_s", 0.0) : 0.0);
  });
  return results;
}

void throwBadInput(const std::vector<sim::BatchRunResult>& results) {
  std::vector<scenes::Diagnostic> diags;
  for (const auto& r : results) diags.insert(diags.end(), r.diagnostics.begin(), r.diagnostics.end());
  if (!diags.empty()) throw InputFailure(std::move(diags));
}

py::list sweepRows(const std::vector<scenes::SweepRun>& runs, const std::vector<std::string>& metrics,
                   unsigned threads, bool quiet) {
  std::vector<scenes::RunSpec> specs;
  std::vector<std::string> names;
  std::vector<const scenes::SweepRun*> selected;
  for (const auto& r : runs) {
    specs.push_back(r.run);
    names.push_back(r.name);
    selected.push_back(&r);
  }
  const std::vector<sim::BatchRunResult> results = runAll(specs, names, {}, threads, quiet);
  throwBadInput(results);
  const std::vector<std::string> override_cols = sim::sweepOverrideColumns(selected);
  const std::vector<std::string> metric_cols = sim::sweepMetricColumns(metrics);
  py::list rows;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    nlohmann::json row = sim::sweepResultRow(runs[i], results[i].summary, override_cols, metric_cols);
    row["error"] = results[i].error.empty() ? nlohmann::json(nullptr) : nlohmann::json(results[i].error);
    rows.append(toPython(row));
  }
  return rows;
}

py::list sweepFile(const py::object& path_like, const py::object& jobs, bool quiet) {
  const std::string path = py::str(path_like);
  const scenes::SweepFile sweep = loadedOrThrow([&] { return scenes::loadSweepFile(path); });
  return sweepRows(sweep.runs, sweep.metrics, threadsFor(jobs), quiet);
}

// runs: [{"name", "scene", "robot", "teleop", "overrides"}], checked the way a
// sweep file's runs are: every scene loads with its overrides before any runs.
py::list sweepSpecs(const py::list& runs, const std::vector<std::string>& metrics, const py::object& jobs,
                    bool quiet) {
  std::vector<scenes::SweepRun> specs;
  for (const auto& item : runs) {
    const py::dict d = item.cast<py::dict>();
    scenes::SweepRun r;
    r.name = d["name"].cast<std::string>();
    r.run.scene = py::str(d["scene"]);
    if (d.contains("robot") && !d["robot"].is_none()) r.run.robot = d["robot"].cast<std::string>();
    if (d.contains("teleop") && !d["teleop"].is_none()) r.run.teleop = py::str(d["teleop"]);
    const std::string origin = "run '" + r.name + "' overrides";
    r.run.overrides = overridesFromPython(d.contains("overrides") ? py::object(d["overrides"]) : py::none(),
                                          origin.c_str());
    specs.push_back(std::move(r));
  }
  std::vector<scenes::Diagnostic> diags;
  {
    py::gil_scoped_release release;
    for (const auto& r : specs) {
      auto loaded = scenes::loadScene(r.run.scene, r.run.overrides, scenes::SceneLoadOptions{r.run.robot, r.run.teleop});
      diags.insert(diags.end(), loaded.diagnostics.begin(), loaded.diagnostics.end());
    }
  }
  if (!diags.empty()) throw InputFailure(std::move(diags));
  return sweepRows(specs, metrics, threadsFor(jobs), quiet);
}

py::list regressFile(const py::object& path_like, const py::object& jobs, bool quiet) {
  const std::string path = py::str(path_like);
  const scenes::CaseFile file = loadedOrThrow([&] { return scenes::loadCaseFile(path); });
  const auto& cases = file.cases;
  const std::vector<std::optional<sim::TipPath>> refs =
      loadedOrThrow([&] { return sim::loadReferenceTipPaths(path, cases); });
  std::vector<scenes::RunSpec> specs;
  std::vector<std::string> names;
  std::vector<const sim::TipPath*> references;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    specs.push_back(cases[i].run);
    names.push_back(cases[i].name);
    references.push_back(refs[i] ? &*refs[i] : nullptr);
  }
  const std::vector<sim::BatchRunResult> results = runAll(specs, names, references, threadsFor(jobs), quiet);
  throwBadInput(results);
  py::list rows;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    for (const sim::MetricVerdict& v : sim::checkCase(cases[i], results[i])) {
      py::dict row;
      row["case"] = v.case_name;
      row["metric"] = v.metric;
      row["golden"] = v.exact ? py::object(py::str(v.golden_shown)) : py::object(py::float_(v.golden));
      row["tolerance"] = v.tolerance;
      row["got"] = v.exact || !v.value ? py::object(py::str(v.got)) : py::object(py::float_(*v.value));
      row["pass"] = v.pass;
      row["error"] = results[i].error.empty() ? py::object(py::none()) : py::object(py::str(results[i].error));
      rows.append(row);
    }
  }
  return rows;
}

}  // namespace

void bindBatch(py::module_& m) {
  m.def("_sweep_file", &sweepFile, py::arg("path"), py::arg("jobs") = py::none(), py::arg("quiet") = false);
  m.def("_sweep_runs", &sweepSpecs, py::arg("runs"), py::arg("metrics"), py::arg("jobs") = py::none(),
        py::arg("quiet") = false);
  m.def("_regress_file", &regressFile, py::arg("path"), py::arg("jobs") = py::none(), py::arg("quiet") = false);
}

}  // namespace vine::python
