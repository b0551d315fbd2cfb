#include "sim/cli/run_command.h"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "scenes/diagnostic.h"
#include "scenes/overrides.h"
#include "scenes/scene_loader.h"
#include "scenes/validate.h"
#include "sim/cli/render_command.h"
#include "sim/run/measured_inputs.h"
#include "sim/run/render_record.h"
#include "sim/run/scenario.h"
#include "sim/run/summary.h"
#include "sim/twin/trajectory_csv.h"

namespace vine::cli {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitDiverged = 3;

// Set by SIGINT and SIGTERM. A signal handler can only talk to the program
// through an object of static storage that is a lock-free atomic (or a
// volatile sig_atomic_t, which other threads may not read); this is that one
// object, read by InterruptFlag::raised() between steps, from any thread.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void onInterrupt(int) { g_interrupted.store(true); }

void printDiagnostics(const std::vector<scenes::Diagnostic>& diags) {
  for (const auto& d : diags) fmt::print(stderr, "{}\n", scenes::formatDiagnostic(d));
}

// One line, redrawn in place: simulated time, real-time factor and ETA.
void drawProgress(double t, double duration, double wall_s) {
  const double rtf = wall_s > 0.0 ? t / wall_s : 0.0;
  const double eta = rtf > 0.0 ? (duration - t) / rtf : 0.0;
  fmt::print(stderr, "\r{} {:6.1f}/{:.0f} s  {:5.1f}x real time  ETA {:4.0f} s ", progressBar(t, duration), t,
             duration, rtf, eta);
}

void printObstacleTable(const sim::Scenario& scenario) {
  const auto outcomes = scenario.outcomes();
  if (outcomes.empty()) return;
  fmt::print("{:<22} {:<8} {:>9} {:>13} {:>10}\n", "obstacle", "passed", "time_s", "knocked_over", "displaced");
  for (const auto& o : outcomes) {
    fmt::print("{:<22} {:<8} {:>9} {:>13} {:>10}\n", o.name, o.passed ? "yes" : "no",
               o.time_s ? fmt::format("{:.1f}", *o.time_s) : std::string("-"), o.knocked_over, o.displaced);
  }
}

}  // namespace

std::string progressBar(double done, double total) {
  const double frac = total > 0.0 ? std::clamp(done / total, 0.0, 1.0) : 0.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(frac * kWidth);
  return fmt::format("[{:#<{}}{:.<{}}]", "", filled, "", kWidth - filled);
}

InterruptFlag::InterruptFlag() {
  g_interrupted.store(false);
  previous_int_ = std::signal(SIGINT, onInterrupt);
  previous_term_ = std::signal(SIGTERM, onInterrupt);
}

InterruptFlag::~InterruptFlag() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

bool InterruptFlag::raised() const { return g_interrupted.load(); }

bool checkDurationOption(const std::optional<double>& duration_s) {
  if (!duration_s || (std::isfinite(*duration_s) && *duration_s > 0.0)) return true;
  fmt::print(stderr, "--duration:1:1: error: duration must be a positive, finite number of seconds, got {}\n",
             *duration_s);
  return false;
}

std::optional<scenes::Scene> loadSceneForCli(const std::string& scene_path, const std::vector<std::string>& sets,
                                             const std::string& robot, const std::string& teleop) {
  std::vector<scenes::Override> overrides;
  std::vector<scenes::Diagnostic> diags;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    auto o = scenes::parseOverride(sets[i], scenes::SourceMark{"--set", static_cast<int>(i + 1), 1});
    if (o.ok()) {
      overrides.push_back(*o.value);
    } else {
      diags.insert(diags.end(), o.diagnostics.begin(), o.diagnostics.end());
    }
  }
  if (!diags.empty()) {
    printDiagnostics(diags);
    return std::nullopt;
  }
  scenes::SceneLoadOptions load_options;
  load_options.robot = robot;
  load_options.teleop = teleop;
  auto loaded = scenes::loadScene(scene_path, overrides, load_options);
  if (!loaded.ok()) {
    printDiagnostics(loaded.diagnostics);
    return std::nullopt;
  }
  return std::move(*loaded.value);
}

std::unique_ptr<sim::Scenario> makeScenarioForCli(const scenes::Scene& scene, const sim::ScenarioSettings& settings,
                                                  const std::string& scene_path) {
  try {
    return std::make_unique<sim::Scenario>(scene, settings);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "{}:1:1: error: {}\n", scene_path, e.what());
    return nullptr;
  }
}

int runScene(const RunOptions& options, const std::string& vinesim_version) {
  if (!checkDurationOption(options.duration_s)) return kExitBadInput;
  const auto loaded = loadSceneForCli(options.scene, options.sets, options.robot, options.teleop);
  if (!loaded) return kExitBadInput;
  const scenes::Scene& scene = *loaded;

  sim::ScenarioSettings settings;
  settings.duration_s = options.duration_s.value_or(0.0);
  if (!options.inputs.empty()) {
    settings.inputs = loadInputsForCli(options.inputs, scene);
    if (!settings.inputs) return kExitBadInput;
    if (!options.duration_s) settings.duration_s = settings.inputs->t_s.back();
  }
  const auto scenario = makeScenarioForCli(scene, settings, options.scene);
  if (!scenario) return kExitBadInput;

  const std::string out_dir = options.out_dir.empty() ? "out/" + scene.name : options.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  const std::string traj_path = out_dir + "/trajectory.csv";
  std::ofstream traj(traj_path);
  if (ec || !traj) {
    fmt::print(stderr, "{}:1:1: error: cannot write the run's outputs here\n", out_dir);
    return kExitBadInput;
  }
  std::ofstream record;
  if (!options.record.empty()) {
    record.open(options.record);
    if (!record) {
      fmt::print(stderr, "{}:1:1: error: cannot open for writing\n", options.record);
      return kExitBadInput;
    }
    record << "t_s,r_p,r_m,d,q_w,q_x,q_y,q_z,estop\n";
  }

  sim::Twin& twin = scenario->twin();
  sim::TrajectoryCsv csv(traj);
  const long log_every = std::max(1L, std::lround(1.0 / (scene.log_rate_hz * scene.physics_step_s)));
  const long control_every = std::max(1L, std::lround(scene.control_period_s / scene.physics_step_s));
  const bool progress = !options.quiet && isatty(STDERR_FILENO) != 0;
  const InterruptFlag interrupt;

  // --render: the states figures are drawn from after the run.
  std::optional<sim::RenderRecorder> render_states;
  if (options.render) render_states.emplace(scene, options.render_rate_hz);

  sim::RunTiming timing;
  std::string internal_error;
  const auto start = std::chrono::steady_clock::now();
  auto last_draw = start;
  // Every row reaches the file whole and at once (one flush per row), so a
  // run killed at any moment leaves a trajectory.csv that parses to its
  // last row.
  csv.write(twin);
  traj.flush();
  if (render_states) render_states->observe(*scenario);
  try {
    while (scenario->status() == sim::RunStatus::Running) {
      if (interrupt.raised()) {
        timing.incomplete = true;
        break;
      }
      const bool control_tick = twin.steps() % control_every == 0;
      const double t_read = twin.time();
      scenario->step();
      if (record.is_open() && control_tick) {
        const auto& r = scenario->lastReadings();
        record << fmt::format("{},{},{},{},{},{},{},{},{}\n", t_read, r.r_p, r.r_m, r.direction, r.q_w, r.q_x,
                              r.q_y, r.q_z, r.estop ? 1 : 0);
      }
      // A diverged step is not logged: the file ends at the last finite state.
      if (scenario->status() != sim::RunStatus::Diverged && twin.steps() % log_every == 0) {
        csv.write(twin);
        traj.flush();
      }
      if (render_states) render_states->observe(*scenario);
      if (progress) {
        const auto now = std::chrono::steady_clock::now();
        if (now - last_draw > std::chrono::milliseconds(250)) {
          drawProgress(twin.time(), scenario->duration(), std::chrono::duration<double>(now - start).count());
          last_draw = now;
        }
      }
    }
  } catch (const std::exception& e) {
    // Outside the step (the scenario turns a failed step into a divergence):
    // an internal error; keep what was made, marked incomplete.
    internal_error = e.what();
    timing.incomplete = true;
  }
  timing.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress) fmt::print(stderr, "\n");

  std::string summary;
  try {
    summary = sim::summaryJson(scene, *scenario, timing, vinesim_version);
    sim::writeFileAtomically(out_dir + "/summary.json", summary);
  } catch (const std::exception& e) {
    fmt::print(stderr, "vinesim: internal error: {}\n", e.what());
    return kExitDiverged;
  }
  if (render_states) {
    render_states->finish(*scenario);
    const bool failed = !internal_error.empty() || scenario->status() == sim::RunStatus::Diverged;
    if (const int rc = writeRunRenderOutputs(scene, render_states->record(), out_dir, !failed, options.quiet);
        rc != kExitOk) {
      return rc;
    }
  }
  if (!internal_error.empty()) {
    fmt::print(stderr, "vinesim: internal error at t = {:.3f} s: {} (partial outputs in {})\n", twin.time(),
               internal_error, out_dir);
    return kExitDiverged;
  }
  if (scenario->status() == sim::RunStatus::Diverged) {
    fmt::print(stderr, "vinesim: error: the simulation diverged at t = {:.3f} s: {} (partial outputs in {})\n",
               twin.time(), scenario->divergence(), out_dir);
    return kExitDiverged;
  }
  if (!options.quiet) {
    fmt::print("{}: {} after {:.2f} s simulated ({:.1f}x real time), grown {:.2f} m\n", scene.name,
               timing.incomplete ? "interrupted" : sim::runStatusName(scenario->status()), twin.time(),
               timing.wall_time_s > 0 ? twin.time() / timing.wall_time_s : 0.0,
               twin.body().body().grownLength());
    printObstacleTable(*scenario);
    fmt::print("outputs: {}/summary.json, {}\n", out_dir, traj_path);
  }
  return kExitOk;
}

std::shared_ptr<const scenes::MeasuredLog> loadInputsForCli(const std::string& path, const scenes::Scene& scene) {
  auto log = scenes::loadMeasuredLog(path);
  if (!log.ok()) {
    printDiagnostics(log.diagnostics);
    return nullptr;
  }
  if (const auto problem = sim::checkMeasuredLog(*log.value, scene.robot.station.motor.supply_v,
                                                     scene.robot.body.actuator_count)) {
    printDiagnostics({{path, problem->line, problem->col, problem->message}});
    return nullptr;
  }
  if (!(log.value->t_s.back() > 0.0)) {
    printDiagnostics({{path, log.value->line.back(), 1, "the log ends at t <= 0 s: nothing to replay"}});
    return nullptr;
  }
  return std::make_shared<const scenes::MeasuredLog>(std::move(*log.value));
}

int validateFiles(const std::vector<std::string>& files) {
  bool any = false;
  for (const auto& f : files) {
    const auto report = scenes::validateFile(f);
    if (report.diagnostics.empty()) {
      fmt::print("{}: ok ({})\n", f, scenes::fileKindName(report.kind));
    } else {
      printDiagnostics(report.diagnostics);
      any = true;
    }
  }
  return any ? kExitBadInput : kExitOk;
}

}  // namespace vine::cli
