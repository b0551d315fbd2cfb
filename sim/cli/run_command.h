// `vinesim run` and `vinesim validate` (SPEC "CLI"): option structs and the
// functions that carry them out, returning the process exit code.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenes/measured_log.h"
#include "scenes/scene.h"
#include "sim/run/scenario.h"

namespace vine::cli {

struct RunOptions {
  std::string scene;
  std::string robot;                 // --robot PRESET|FILE ("" = the scene's)
  std::string teleop;                // --teleop FILE ("" = the scene's)
  std::optional<double> duration_s;  // --duration [s] (none: the scene's)
  std::string out_dir;               // --out ("" = out/<scene name>)
  std::vector<std::string> sets;     // --set PATH=VALUE, in order
  std::string record;                // --record FILE: the raw readings, replayable with --teleop
  std::string inputs;                // --inputs LOG.csv: measured inputs replayed (scenes/measured_log.h)
  bool quiet = false;
  // --render: also keep states for rendering (DIR/render_states.bin, at
  // render_rate_hz plus each obstacle's pass and the end) and draw
  // DIR/overview.png, so that figures need no second replay.
  bool render = false;
  double render_rate_hz = 10.0;      // --render-rate [1/s]
};

int runScene(const RunOptions& options, const std::string& vinesim_version);

// A --duration, when given, must be a positive, finite number of seconds;
// otherwise prints `--duration:1:1: error: ...` and returns false.
bool checkDurationOption(const std::optional<double>& duration_s);

// SIGINT and SIGTERM set a flag instead of ending the process, for as long
// as an InterruptFlag lives (one at a time): a long command polls it between
// steps, stops, and marks its outputs incomplete. The previous handlers come
// back on destruction.
class InterruptFlag {
 public:
  InterruptFlag();
  ~InterruptFlag();
  InterruptFlag(const InterruptFlag&) = delete;
  InterruptFlag& operator=(const InterruptFlag&) = delete;
  bool raised() const;

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

// Parses the --set arguments and loads the scene with them and with the
// --robot / --teleop replacements. On any problem prints one
// `file:line:col: error:` line each to stderr and returns nothing.
std::optional<scenes::Scene> loadSceneForCli(const std::string& scene, const std::vector<std::string>& sets,
                                             const std::string& robot, const std::string& teleop);

// Builds the scenario of a loaded scene; a scene that cannot be run (no
// teleop, a shape the simulator cannot build) is reported as
// `scene_path:1:1: error:` and gives nothing.
std::unique_ptr<sim::Scenario> makeScenarioForCli(const scenes::Scene& scene, const sim::ScenarioSettings& settings,
                                                  const std::string& scene_path);
int validateFiles(const std::vector<std::string>& files);

// Reads a --inputs log and checks it against the scene's robot; on any
// problem prints `file:line:col: error:` lines and returns nothing.
std::shared_ptr<const scenes::MeasuredLog> loadInputsForCli(const std::string& path, const scenes::Scene& scene);

// "[#####.........]": done / total as a bar of 30 characters, for the progress lines on stderr.
std::string progressBar(double done, double total);

}  // namespace vine::cli
