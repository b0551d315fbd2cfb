// render_record: the snapshots (render_adapter.h) a run keeps so that its
// figures are drawn after it, from its own states, without a second replay
// (`vinesim run --render` writes DIR/render_states.bin; `vinesim render
// --run DIR` reads it). Format: docs/file-formats.md, "Render states".
//
// What is kept: the state at t = 0, every 1 / rate_hz seconds, at the step
// each obstacle is passed (so a close-up of the pass is exact), at chosen
// extra steps, and at the end of the run.
//
// Units SI. Ownership: RenderRecorder keeps a reference to the scene (which
// must outlive it) and owns the record it builds. Errors: reading a missing,
// foreign or truncated file throws RenderRecordError naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenes/scene.h"
#include "sim/run/render_adapter.h"
#include "sim/run/scenario.h"

namespace vine::sim {

struct RenderRecord {
  std::string scene_name;
  std::size_t dynamic_bodies = 0;           // must match the scene it is drawn with
  std::vector<std::string> obstacle_names;  // scene order
  double rate_hz = 0.0;                     // [1/s] regular snapshots (0: none)
  std::vector<RenderSnapshot> snapshots;    // in step order; the last is the end of the run

  // The snapshot nearest to time t [s] (the first of equals); null when empty.
  const RenderSnapshot* nearest(double t_s) const;
  // The first snapshot in which the obstacle counts as passed; null when it
  // never was (or is unknown).
  const RenderSnapshot* passed(const std::string& obstacle) const;
};

class RenderRecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RenderRecorder {
 public:
  // rate_hz 0: no regular snapshots. extra_steps: steps to keep as well.
  // after_pass: per obstacle name, steps after its pass to keep as well.
  RenderRecorder(const scenes::Scene& scene, double rate_hz, std::vector<std::int64_t> extra_steps = {},
                 std::map<std::string, std::vector<std::int64_t>> after_pass = {});
  // Call at t = 0 and after every step; keeps a snapshot when one is due.
  void observe(const Scenario& scenario);
  // Keeps the final state (once per step).
  void finish(const Scenario& scenario);
  const RenderRecord& record() const { return record_; }
  RenderRecord take() { return std::move(record_); }

 private:
  void keep(const Scenario& scenario);

  const scenes::Scene& scene_;
  RenderRecord record_;
  std::int64_t every_ = 0;  // regular period [steps], 0 = none
  std::vector<std::int64_t> extra_;  // sorted
  std::map<std::string, std::vector<std::int64_t>> after_pass_;
  std::vector<bool> was_passed_;
  std::vector<std::int64_t> due_after_pass_;  // sorted
};

// Writes the record (through a temporary file renamed into place).
// Throws RenderRecordError when the file cannot be written.
void writeRenderRecord(const std::filesystem::path& file, const RenderRecord& record);
RenderRecord readRenderRecord(const std::filesystem::path& file);

}  // namespace vine::sim
