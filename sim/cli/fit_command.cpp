#include "sim/cli/fit_command.h"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "scenes/fit_file.h"
#include "scenes/robot.h"
#include "scenes/scene_loader.h"
#include "scenes/yaml_document.h"
#include "sim/fit/fitter.h"
#include "sim/run/measured_inputs.h"
#include "sim/cli/gnuplot.h"
#include "sim/run/summary.h"

namespace vine::cli {

namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitFailed = 3;

nlohmann::ordered_json number(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); }


// The robot file with the fitted values written in (the same tree the fit ran on).
std::optional<std::string> fittedRobotText(const scenes::FitSpec& spec, const sim::FitResult& r) {
  scenes::LoadResult<scenes::Node> doc = scenes::parseYamlFile(spec.robot);
  if (!doc.ok()) return std::nullopt;
  std::vector<double> values;
  for (const auto& p : r.parameters) values.push_back(p.value);
  scenes::Diagnostics diags;
  for (scenes::Override o : scenes::parameterOverrides(spec, values)) {
    o.path = o.path.substr(std::string("robot.").size());
    scenes::applyOverride(*doc.value, o, diags);
  }
  if (!diags.empty()) return std::nullopt;
  return "# " + spec.name + ": fitted by vinesim fit " + spec.source + " (fit.json gives the uncertainties)\n" +
         scenes::emitYaml(*doc.value);
}

nlohmann::ordered_json fitJson(const scenes::FitSpec& spec, const sim::FitResult& r, double wall_s,
                       const std::string& robot_out, const std::string& version) {
  nlohmann::ordered_json j;
  j["vinesim_version"] = version;
  j["fit"] = spec.name;
  j["scene"] = spec.scene;
  j["robot_start"] = spec.robot;
  j["robot_fitted"] = robot_out;
  j["solver"] = "ceres levenberg_marquardt";
  j["converged"] = r.converged;
  j["termination"] = r.termination;
  j["iterations"] = r.iterations;
  j["runs"] = r.runs;
  j["runs_uncertainty"] = r.runs_uncertainty;
  j["wall_time_s"] = wall_s;
  j["initial_cost"] = r.initial_cost;
  j["cost"] = r.final_cost;
  j["residuals"] = r.residual_count;
  j["parameters"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    const auto& p = r.parameters[i];
    nlohmann::ordered_json q;
    q["path"] = p.path;
    q["start"] = p.start;
    q["value"] = p.value;
    q["sigma"] = number(p.sigma);
    q["identifiable"] = std::isfinite(p.sigma);
    q["at_bound"] = p.at_bound;
    q["min"] = spec.parameters[i].min;
    q["max"] = spec.parameters[i].max;
    j["parameters"].push_back(q);
  }
  nlohmann::ordered_json corr = nlohmann::ordered_json::array();
  for (Eigen::Index a = 0; a < r.correlation.rows(); ++a) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (Eigen::Index b = 0; b < r.correlation.cols(); ++b) row.push_back(number(r.correlation(a, b)));
    corr.push_back(row);
  }
  j["correlation"] = corr;
  j["singular_values"] = r.singular_values;
  j["logs"] = nlohmann::ordered_json::array();
  for (const auto& l : r.logs) {
    nlohmann::ordered_json q;
    q["name"] = l.name;
    q["held_out"] = l.held_out;
    q["observe"] = l.observe == scenes::Observed::Tip ? "tip" : "length";
    q["ok"] = l.run.ok;
    if (!l.run.ok) q["error"] = l.run.error;
    q["rmse_m"] = number(l.rmse_m);
    q["final_length_m"] = number(l.final_length_m);
    q["rmse_pct_of_final_length"] = number(l.rmse_pct_of_final_length);
    j["logs"].push_back(q);
  }
  return j;
}

// Per log: the data file and the measured-against-simulated plot.
void writeLogPlot(const scenes::FitLog& log, const sim::FittedLog& fl, const std::string& dir) {
  const bool tip = log.observe == scenes::Observed::Tip;
  std::string csv = tip ? "t_s,tip_x_m,tip_y_m,tip_z_m,sim_tip_x_m,sim_tip_y_m,sim_tip_z_m\n" : "t_s,length_m,sim_length_m\n";
  const std::size_t dim = tip ? 3 : 1;
  for (std::size_t i = 0; i < log.log.t_s.size(); ++i) {
    csv += fmt::format("{}", log.log.t_s[i]);
    for (std::size_t c = 0; c < dim; ++c) csv += fmt::format(",{}", fl.run.measured_m[i * dim + c]);
    for (std::size_t c = 0; c < dim; ++c) {
      csv += fl.run.ok ? fmt::format(",{}", fl.run.simulated_m[i * dim + c]) : std::string(",nan");
    }
    csv += "\n";
  }
  const std::string data = dir + "/" + log.name + ".csv";
  const std::string png = dir + "/" + log.name + ".png";
  sim::writeFileAtomically(data, csv);
  std::string script = "set terminal pngcairo size 900,540 font 'DejaVu Sans,11' noenhanced\n";
  script += "set output " + gnuplotQuoted(png) + "\nset datafile separator ','\nset key top left\nset grid\n";
  script += "set title " +
            gnuplotQuoted(fmt::format("{}{}: RMSE {:.1f} mm ({:.2f} % of the final length)", log.name,
                               log.held_out ? " (held out)" : "", 1e3 * fl.rmse_m, fl.rmse_pct_of_final_length)) +
            "\nset xlabel 'time [s]'\n";
  if (tip) {
    script += "set ylabel 'tip position [m]'\nplot " + gnuplotQuoted(data) +
              " every ::1 using 1:2 with points pt 7 ps 0.3 lc rgb '#888888' title 'measured x', '' every ::1 using "
              "1:3 with points pt 7 ps 0.3 lc rgb '#bbbbbb' title 'measured y', '' every ::1 using 1:5 with lines lw "
              "2 lc rgb '#d62728' title 'simulated x', '' every ::1 using 1:6 with lines lw 2 lc rgb '#1f77b4' title "
              "'simulated y'\n";
  } else {
    script += "set ylabel 'everted length [m]'\nplot " + gnuplotQuoted(data) +
              " every ::1 using 1:2 with points pt 7 ps 0.3 lc rgb '#888888' title 'measured', '' every ::1 using "
              "1:3 with lines lw 2 lc rgb '#d62728' title 'simulated (fitted)'\n";
  }
  runGnuplot(script, png);
}

}  // namespace

int fitCommand(const FitOptions& options, const std::string& vinesim_version) {
  scenes::LoadResult<scenes::FitSpec> loaded = scenes::loadFitFile(options.fit);
  if (!loaded.ok()) {
    for (const auto& d : loaded.diagnostics) fmt::print(stderr, "{}\n", scenes::formatDiagnostic(d));
    return kExitBadInput;
  }
  const scenes::FitSpec& spec = *loaded.value;
  {
    // Each log must suit the robot (its voltage within the supply, no absent actuators), as for run --inputs.
    std::vector<double> start;
    for (const auto& p : spec.parameters) start.push_back(p.start);
    scenes::SceneLoadOptions load;
    load.robot = spec.robot;
    const auto scene = scenes::loadScene(spec.scene, scenes::parameterOverrides(spec, start), load);
    bool bad = !scene.ok();
    for (const auto& d : scene.diagnostics) fmt::print(stderr, "{}\n", scenes::formatDiagnostic(d));
    for (std::size_t l = 0; scene.ok() && l < spec.logs.size(); ++l) {
      const scenes::MeasuredLog& m = spec.logs[l].log;
      if (const auto problem = sim::checkMeasuredLog(m, scene.value->robot.station.motor.supply_v,
                                                     scene.value->robot.body.actuator_count)) {
        fmt::print(stderr, "{}\n", scenes::formatDiagnostic({m.source, problem->line, problem->col, problem->message}));
        bad = true;
      }
    }
    if (bad) return kExitBadInput;
  }
  const std::string dir = options.out_dir.empty() ? "out/fit/" + spec.name : options.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    fmt::print(stderr, "{}:1:1: error: cannot create the output directory\n", dir);
    return kExitBadInput;
  }
  sim::FitOptions fo;
  fo.jobs = options.jobs;
  const auto start = std::chrono::steady_clock::now();
  if (!options.quiet) {
    fo.progress = [&](const sim::FitProgress& p) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::string values;
      for (std::size_t i = 0; i < p.values.size(); ++i) {
        values += fmt::format("  {}={:.6g}", spec.parameters[i].path, p.values[i]);
      }
      fmt::print(stderr, "fit: iteration {:3d}  cost {:.6g}  runs {:4d}  {:6.1f} s{}\n", p.iteration, p.cost, p.runs,
                 wall, values);
    };
    fmt::print(stderr, "fit: {} parameters, {} logs ({} held out), {} jobs\n", spec.parameters.size(), spec.logs.size(),
               std::count_if(spec.logs.begin(), spec.logs.end(), [](const scenes::FitLog& l) { return l.held_out; }),
               options.jobs);
  }
  sim::FitResult result;
  try {
    result = sim::fitParameters(spec, fo);
  } catch (const std::exception& e) {
    fmt::print(stderr, "vinesim: error: the fit failed: {}\n", e.what());
    return kExitFailed;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::optional<std::string> robot_text = fittedRobotText(spec, result);
  const std::string robot_out = dir + "/" + std::filesystem::path(spec.robot).stem().string() + "_fitted.yaml";
  if (!robot_text) {
    fmt::print(stderr, "vinesim: internal error: the fitted robot file cannot be written\n");
    return kExitFailed;
  }
  sim::writeFileAtomically(robot_out, *robot_text);
  if (auto check = scenes::loadRobot(robot_out); !check.ok()) {
    for (const auto& d : check.diagnostics) fmt::print(stderr, "{}\n", scenes::formatDiagnostic(d));
    fmt::print(stderr, "vinesim: internal error: the fitted robot file does not load\n");
    return kExitFailed;
  }
  for (std::size_t l = 0; l < spec.logs.size(); ++l) writeLogPlot(spec.logs[l], result.logs[l], dir);
  sim::writeFileAtomically(dir + "/fit.json", fitJson(spec, result, wall, robot_out, vinesim_version).dump(2) + "\n");
  if (!options.quiet) {
    fmt::print("{}: {} after {} iterations, {} twin runs, {:.1f} s; cost {:.6g} -> {:.6g}\n", spec.name,
               result.converged ? "converged" : "stopped", result.iterations, result.runs, wall, result.initial_cost,
               result.final_cost);
    for (const auto& p : result.parameters) {
      fmt::print("  {:<40} {:>12.6g} +/- {:<10.3g} (start {:.6g})\n", p.path, p.value, p.sigma, p.start);
    }
    for (const auto& l : result.logs) {
      fmt::print("  log {:<20} {:<9} RMSE {:8.2f} mm  {:6.2f} % of {:.3f} m\n", l.name, l.held_out ? "held out" : "fitted",
                 1e3 * l.rmse_m, l.rmse_pct_of_final_length, l.final_length_m);
    }
    fmt::print("outputs: {}/fit.json, {}\n", dir, robot_out);
  }
  return kExitOk;
}

}  // namespace vine::cli
