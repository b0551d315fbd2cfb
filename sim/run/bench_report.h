// Bench report: the numbers `vinesim bench` prints and writes, computed from a BenchResult (bench_run.h), its
// JSON form (schema: docs/outputs.md "vinesim bench --json", machine-readable in docs/bench_report.schema.json),
// and the comparison of two such files (`vinesim bench --compare A.json B.json`).
// Units: SI; times are wall-clock seconds; a share is a fraction of the measured step (0-1).
// Ownership: plain values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenes/build_info.h"
#include "scenes/diagnostic.h"
#include "scenes/scene.h"
#include "sim/build_info.h"
#include "sim/run/bench_run.h"

namespace vine::sim {

struct Spread {
  double min = 0.0;
  double median = 0.0;
  double max = 0.0;
};
Spread spreadOf(std::vector<double> values);  // empty: all 0

// One row of the phase tree, in print order: a phase, then its children, then its remainder.
struct PhaseRow {
  std::string key;
  std::string label;
  std::string parent;     // key of the parent; "" at the top
  int depth = 0;          // 0 at the top
  double per_step_s = 0.0;  // mean wall time per step, over every repeat [s]
  double share = 0.0;     // per_step_s / the measured step
  bool remainder = false;  // the parent's time outside its measured children, not measured itself
};

// Cost of one slice of simulated time: wall seconds per simulated second, over every repeat.
struct CostRow {
  double t_start_s = 0.0;        // simulated [s]
  double t_end_s = 0.0;          // simulated [s]; the last slice ends where the run ended
  double wall_per_sim_s = 0.0;   // [s / s]: 1 / the slice's real-time factor
  PhaseSeconds phase_per_sim_s{};  // per phase [s / s]
  int max_active_links = 0;
  int max_frozen_links = 0;
};

struct BenchSummary {
  Spread real_time_factor;         // simulated / measured wall time, per repeat
  Spread real_time_factor_cpu;     // simulated / CPU time of the run's loop, per repeat
  Spread steps_per_s;
  Spread active_link_steps_per_s;  // sum over steps of the links not frozen, per wall second
  Spread frozen_link_steps_per_s;
  double step_s = 0.0;             // mean measured step, over every repeat [s]
  double phases_sum_s = 0.0;       // sum of the top-level phases per step [s]
  std::vector<PhaseRow> phases;
  double cvode_steps_per_step = 0.0;
  double cvode_rhs_evals_per_step = 0.0;
  // The bare-chain baseline (baseline_links == 0: none).
  int baseline_links = 0;          // the largest over the repeats
  std::int64_t baseline_steps = 0; // per repeat (the run's steps)
  Spread baseline_step_s;          // bare chain per step [s]
  Spread body_over_bare_chain;     // (body preparation + Bullet + growth and freezing) / bare chain, per step
  Spread step_over_bare_chain;     // whole measured step / bare chain
  Spread step_over_bare_chain_cpu; // the same in CPU time (the run's loop / the bare chain's)
  std::vector<CostRow> cost;       // over time, in order
  std::uint64_t state_hash = 0;    // of the last repeat
  bool state_hash_consistent = true;  // every repeat ended with the same hash
  RunStatus status = RunStatus::Running;  // of the last repeat
  std::string divergence;
};

BenchSummary summarize(const BenchResult& result);


struct MachineInfo {
  int cores = 0;            // hardware threads
  std::string cpu_model;    // /proc/cpuinfo "model name" ("unknown" elsewhere)
  std::string build_type;   // CMake build type of the binary
  std::string compiler;     // compiler and version
  PhysicsBuildInfo physics;
  scenes::SceneBuildInfo scenes;
};
MachineInfo probeMachine(const std::string& build_type);

// The --json report (pretty-printed).
std::string benchReportJson(const scenes::Scene& scene, const BenchResult& result, const BenchSummary& summary,
                            const MachineInfo& machine, const std::string& vinesim_version);

// --compare: one row per metric found in both reports; ratio = B / A; speedup > 1 means B is faster
// (A / B for a time, B / A for a rate).
struct CompareRow {
  std::string metric;
  double a = 0.0;
  double b = 0.0;
  double ratio = 0.0;
  double speedup = 0.0;
};
struct BenchComparison {
  std::vector<CompareRow> rows;
  std::vector<std::string> notes;  // what differs between the two runs or machines
};
// Diagnostics (file:line:col) for a file that cannot be read, is not JSON or is not a bench report.
scenes::LoadResult<BenchComparison> compareBenchReports(const std::string& a_path, const std::string& b_path);

}  // namespace vine::sim
