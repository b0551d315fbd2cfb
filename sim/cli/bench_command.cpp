#include "sim/cli/bench_command.h"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "scenes/diagnostic.h"
#include "sim/cli/gnuplot.h"
#include "sim/cli/run_command.h"
#include "sim/render/png_writer.h"
#include "sim/run/bench_report.h"
#include "sim/run/bench_run.h"
#include "sim/run/summary.h"

namespace vine::cli {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitDiverged = 3;
constexpr std::size_t kCostTableRows = 12;

using sim::Phase;

double micro(double s) { return 1e6 * s; }

std::string hashText(std::uint64_t h) { return fmt::format("{:016x}", h); }

// One line on stderr, redrawn in place.
void drawBenchProgress(int repeat, int repeats, double t, double duration, bool baseline) {
  fmt::print(stderr, "\r{} repeat {}/{} {:<10} {:6.1f}/{:.1f} s ", progressBar(t, duration), repeat + 1, repeats,
             baseline ? "bare chain" : "scene", t, duration);
}

void printRates(const sim::BenchSummary& s, std::size_t repeats) {
  fmt::print("\nrates (min / median / max over {} repeat{})\n", repeats, repeats == 1 ? "" : "s");
  const auto row = [](const char* name, const sim::Spread& v, const char* fmt_spec) {
    fmt::print("  {:<28}{:>12}{:>12}{:>12}\n", name, fmt::format(fmt::runtime(fmt_spec), v.min),
               fmt::format(fmt::runtime(fmt_spec), v.median), fmt::format(fmt::runtime(fmt_spec), v.max));
  };
  row("real-time factor", s.real_time_factor, "{:.2f}x");
  row("  on CPU time", s.real_time_factor_cpu, "{:.2f}x");
  row("steps/s", s.steps_per_s, "{:.0f}");
  row("link-steps/s, active links", s.active_link_steps_per_s, "{:.3g}");
  row("link-steps/s, frozen links", s.frozen_link_steps_per_s, "{:.3g}");
}

void printPhases(const sim::BenchSummary& s, std::int64_t steps_per_repeat, std::size_t repeats) {
  fmt::print("\nwhere the time goes (mean per step over {} x {} steps)\n", repeats, steps_per_repeat);
  fmt::print("  {:<54}{:>10}{:>9}\n", "phase", "us/step", "share");
  for (const sim::PhaseRow& p : s.phases) {
    const std::string name = std::string(static_cast<std::size_t>(2 * p.depth), ' ') + p.label;
    fmt::print("  {:<54}{:>10.2f}{:>8.1f}%\n", name, micro(p.per_step_s), 100.0 * p.share);
  }
  fmt::print("  {:<54}{:>10.2f}{:>8.1f}%\n", "sum of the phases", micro(s.phases_sum_s),
             s.step_s > 0.0 ? 100.0 * s.phases_sum_s / s.step_s : 0.0);
  fmt::print("  {:<54}{:>10.2f}{:>8.1f}%\n", "measured step", micro(s.step_s), 100.0);
  fmt::print("  base station: {:.2f} CVODE steps and {:.2f} rhs evaluations per step\n", s.cvode_steps_per_step,
             s.cvode_rhs_evals_per_step);
}

void printBaseline(const sim::BenchSummary& s) {
  if (s.baseline_links == 0) return;
  fmt::print("\nsame-run baseline: a bare Bullet chain of {} links (the largest active count), {} steps per repeat\n",
             s.baseline_links, s.baseline_steps);
  fmt::print("  {:<28}{:>10.2f} us/step (min {:.2f}, max {:.2f})\n", "bare chain", micro(s.baseline_step_s.median),
             micro(s.baseline_step_s.min), micro(s.baseline_step_s.max));
  fmt::print("  {:<28}{:>10.2f}    (min {:.2f}, max {:.2f})\n", "body / bare chain", s.body_over_bare_chain.median,
             s.body_over_bare_chain.min, s.body_over_bare_chain.max);
  fmt::print("  {:<28}{:>10.2f}    (min {:.2f}, max {:.2f})\n", "whole step / bare chain",
             s.step_over_bare_chain.median, s.step_over_bare_chain.min, s.step_over_bare_chain.max);
  fmt::print("  {:<28}{:>10.2f}    (min {:.2f}, max {:.2f})\n", "  on CPU time", s.step_over_bare_chain_cpu.median,
             s.step_over_bare_chain_cpu.min, s.step_over_bare_chain_cpu.max);
}

// The cost table: at most kCostTableRows rows, each a run of whole buckets.
void printCost(const sim::BenchSummary& s) {
  if (s.cost.empty()) return;
  const std::size_t per_row = (s.cost.size() + kCostTableRows - 1) / kCostTableRows;
  fmt::print("\ncost per simulated second (wall s per simulated s; 1 / the real-time factor)\n");
  fmt::print("  {:<16}{:>12}{:>9}{:>9}   {}\n", "t [s]", "wall/sim", "active", "frozen", "largest phase");
  for (std::size_t first = 0; first < s.cost.size(); first += per_row) {
    const std::size_t last = std::min(s.cost.size(), first + per_row);
    double sim = 0.0;
    double wall = 0.0;
    sim::PhaseSeconds phase{};
    int active = 0;
    int frozen = 0;
    for (std::size_t i = first; i < last; ++i) {
      const sim::CostRow& c = s.cost[i];
      const double width = c.t_end_s - c.t_start_s;
      sim += width;
      wall += c.wall_per_sim_s * width;
      for (std::size_t p = 0; p < sim::kPhaseCount; ++p) phase[p] += c.phase_per_sim_s[p] * width;
      active = std::max(active, c.max_active_links);
      frozen = std::max(frozen, c.max_frozen_links);
    }
    // The largest top-level phase, or Bullet's largest child when Bullet is the largest.
    std::size_t top = 0;
    for (std::size_t p = 0; p < sim::kPhaseCount; ++p) {
      if (sim::phaseParent(static_cast<Phase>(p)) == sim::kPhaseCount && phase[p] > phase[top]) top = p;
    }
    std::string largest = sim::phaseLabel(static_cast<Phase>(top));
    if (top == sim::index(Phase::kBullet)) {
      std::size_t child = sim::index(Phase::kSolver);
      for (std::size_t p = 0; p < sim::kPhaseCount; ++p) {
        if (sim::phaseParent(static_cast<Phase>(p)) == top && phase[p] > phase[child]) child = p;
      }
      largest += fmt::format(" ({} {:.0f}%)", sim::phaseLabel(static_cast<Phase>(child)),
                             wall > 0.0 ? 100.0 * phase[child] / wall : 0.0);
    }
    fmt::print("  {:<16}{:>12.3f}{:>9}{:>9}   {} {:.0f}%\n",
               fmt::format("{:.1f}-{:.1f}", s.cost[first].t_start_s, s.cost[last - 1].t_end_s),
               sim > 0.0 ? wall / sim : 0.0, active, frozen, largest, wall > 0.0 ? 100.0 * phase[top] / wall : 0.0);
  }
}

void printMachine(const sim::MachineInfo& m) {
  fmt::print("\nmachine: {} cores, {}, {} build, {}\n", m.cores, m.cpu_model, m.build_type, m.compiler);
  fmt::print("  Bullet {} ({} precision), SUNDIALS {}, Eigen {}, assimp {}, yaml-cpp {}\n", m.physics.bullet_version,
             m.physics.bullet_double_precision ? "double" : "single", m.physics.sundials_version,
             m.physics.eigen_version, m.scenes.assimp_version, m.scenes.yaml_cpp_version);
}

// The stacked groups of the plot, bottom to top: Bullet's solver, collision detection and the rest of its step,
// then the body's own work, the base station, and everything else.
struct PlotGroup {
  const char* title;
  std::vector<Phase> phases;
  bool bullet_rest = false;  // Bullet minus its solver and collision children
};

std::vector<PlotGroup> plotGroups() {
  return {{"Bullet solver", {Phase::kSolver}, false},
          {"Bullet collision detection", {Phase::kBroadPhase, Phase::kNarrowPhase}, false},
          {"Bullet, the rest", {}, true},
          {"body preparation", {Phase::kBodyPrepare}, false},
          {"growth and freezing", {Phase::kGrowthFreezing}, false},
          {"base station (CVODE)", {Phase::kBaseStation}, false},
          {"controller, input, feedback, checks, logging",
           {Phase::kTeleop, Phase::kController, Phase::kFeedback, Phase::kSceneChecks, Phase::kLogging},
           false}};
}


// Draws the cost over time with gnuplot; a warning (not an error) when gnuplot is missing or fails.
void drawPlot(const sim::BenchSummary& s, const std::string& scene_name, double h_s, std::size_t repeats,
              const std::string& png) {
  const auto groups = plotGroups();
  std::string script;
  script += "set terminal pngcairo size 1000,600 font 'DejaVu Sans,11' noenhanced\n";
  script += "set output " + gnuplotQuoted(png) + "\n";
  script += "set title " +
            gnuplotQuoted(fmt::format("{}: cost per simulated second ({} repeat{}, h = {:g} ms)", scene_name, repeats,
                               repeats == 1 ? "" : "s", 1e3 * h_s)) +
            "\n";
  script += "set xlabel 'simulated time [s]'\nset ylabel 'wall s per simulated s'\n";
  script += "set y2label 'links'\nset y2tics\nset ytics nomirror\nset yrange [0:*]\nset y2range [0:*]\n";
  script += "set key below maxrows 4\nset grid\nset style fill solid 0.85 noborder\n";
  // Columns: t_mid, width, the groups' cumulative sums (bottom to top), measured total, active, frozen.
  script += "$cost << EOD\n";
  for (const sim::CostRow& c : s.cost) {
    std::string line = fmt::format("{} {}", 0.5 * (c.t_start_s + c.t_end_s), c.t_end_s - c.t_start_s);
    double sum = 0.0;
    for (const PlotGroup& g : groups) {
      double v = 0.0;
      for (Phase p : g.phases) v += c.phase_per_sim_s[sim::index(p)];
      if (g.bullet_rest) {
        v = c.phase_per_sim_s[sim::index(Phase::kBullet)] - c.phase_per_sim_s[sim::index(Phase::kSolver)] -
            c.phase_per_sim_s[sim::index(Phase::kBroadPhase)] - c.phase_per_sim_s[sim::index(Phase::kNarrowPhase)];
      }
      sum += v;
      line += fmt::format(" {}", sum);
    }
    line += fmt::format(" {} {} {}\n", c.wall_per_sim_s, c.max_active_links, c.max_frozen_links);
    script += line;
  }
  script += "EOD\nplot ";
  const std::size_t n = groups.size();
  for (std::size_t i = n; i >= 1; --i) {
    script += fmt::format("$cost using 1:{}:2 with boxes title {}, ", i + 2, gnuplotQuoted(groups[i - 1].title));
  }
  script += fmt::format("$cost using 1:{} with linespoints lc 'black' pt 7 ps 0.4 title 'measured step', ", n + 3);
  script += fmt::format("$cost using 1:{} axes x1y2 with lines lw 2 dt 2 title 'active links', ", n + 4);
  script += fmt::format("$cost using 1:{} axes x1y2 with lines lw 2 dt 3 title 'frozen links'\n", n + 5);
  if (runGnuplot(script, png)) fmt::print("plot: {}\n", png);
}

}  // namespace

int benchScene(const BenchOptions& options, const std::string& vinesim_version, const std::string& build_type) {
  const auto loaded = loadSceneForCli(options.scene, options.sets, options.robot, options.teleop);
  if (!loaded) return kExitBadInput;
  const scenes::Scene& scene = *loaded;
  if (options.duration_s < 0.0) {
    fmt::print(stderr, "--duration:1:1: error: duration must be positive\n");
    return kExitBadInput;
  }
  if (options.repeats < 1) {
    fmt::print(stderr, "--repeat:1:1: error: repeat must be >= 1\n");
    return kExitBadInput;
  }
  // Outputs checked before the run, so that a long bench does not end in an unwritable path.
  const std::string png = options.plot.empty() ? "out/" + scene.name + "/bench_cost.png" : options.plot;
  for (const std::string& out : {options.json, png}) {
    if (out.empty()) continue;
    try {
      if (out == png && std::filesystem::path(png).has_parent_path()) {
        std::filesystem::create_directories(std::filesystem::path(png).parent_path());
      }
      render::checkWritablePath(out);
    } catch (const std::exception& e) {
      fmt::print(stderr, "{}:1:1: error: {}\n", out, e.what());
      return kExitBadInput;
    }
  }
  sim::BenchSettings settings;
  settings.duration_s = options.duration_s;
  settings.repeats = options.repeats;
  settings.baseline = options.baseline;

  const bool progress = !options.quiet && isatty(STDERR_FILENO) != 0;
  auto last_draw = std::chrono::steady_clock::now();
  const sim::BenchProgress on_progress = [&](int repeat, double t, double duration, bool baseline) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_draw < std::chrono::milliseconds(250)) return;
    last_draw = now;
    drawBenchProgress(repeat, options.repeats, t, duration, baseline);
  };
  sim::BenchResult result;
  try {
    result = sim::runBench(scene, settings, progress ? on_progress : sim::BenchProgress{});
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "{}:1:1: error: {}\n", options.scene, e.what());
    return kExitBadInput;
  }
  if (progress) fmt::print(stderr, "\n");
  const sim::BenchSummary summary = sim::summarize(result);
  const sim::MachineInfo machine = sim::probeMachine(build_type);

  const std::int64_t steps = result.repeats.empty() ? 0 : result.repeats.front().steps;
  fmt::print("vinesim bench: {} (robot {}), {:g} s simulated at h = {:g} ms, {} repeat{}\n", scene.name,
             scene.robot.name, result.repeats.empty() ? 0.0 : result.repeats.back().sim_time_s,
             1e3 * result.physics_step_s, result.repeats.size(), result.repeats.size() == 1 ? "" : "s");
  fmt::print("  status {}, state_hash {} ({})\n",
             sim::runStatusName(summary.status == sim::RunStatus::Running ? sim::RunStatus::Completed : summary.status),
             hashText(summary.state_hash),
             summary.state_hash_consistent ? "the same in every repeat" : "DIFFERENT between repeats");
  printRates(summary, result.repeats.size());
  printPhases(summary, steps, result.repeats.size());
  printBaseline(summary);
  printCost(summary);
  printMachine(machine);

  drawPlot(summary, scene.name, result.physics_step_s, result.repeats.size(), png);
  if (!options.json.empty()) {
    try {
      sim::writeFileAtomically(options.json,
                               sim::benchReportJson(scene, result, summary, machine, vinesim_version));
    } catch (const std::exception& e) {
      fmt::print(stderr, "{}:1:1: error: cannot write the report: {}\n", options.json, e.what());
      return kExitBadInput;
    }
    fmt::print("json: {}\n", options.json);
  }
  if (summary.status == sim::RunStatus::Diverged) {
    fmt::print(stderr, "vinesim: error: repeat {} diverged at t = {:.3f} s: {}\n", result.repeats.size(),
               result.repeats.back().sim_time_s, summary.divergence);
    return kExitDiverged;
  }
  return kExitOk;
}

int compareBench(const std::string& a_path, const std::string& b_path) {
  const auto compared = sim::compareBenchReports(a_path, b_path);
  if (!compared.ok()) {
    for (const auto& d : compared.diagnostics) fmt::print(stderr, "{}\n", scenes::formatDiagnostic(d));
    return kExitBadInput;
  }
  fmt::print("A: {}\nB: {}\n", a_path, b_path);
  fmt::print("{:<40}{:>14}{:>14}{:>9}{:>10}\n", "metric", "A", "B", "B/A", "speed-up");
  const auto ratio = [](double v) { return std::isnan(v) ? std::string("-") : fmt::format("{:.3f}", v); };
  for (const sim::CompareRow& r : compared.value->rows) {
    fmt::print("{:<40}{:>14.6g}{:>14.6g}{:>9}{:>10}\n", r.metric, r.a, r.b, ratio(r.ratio), ratio(r.speedup));
  }
  fmt::print("speed-up > 1: B is faster (A/B for a time, B/A for a rate)\n");
  for (const std::string& n : compared.value->notes) fmt::print("note: {}\n", n);
  return kExitOk;
}

}  // namespace vine::cli
