// Bench run: what `vinesim bench` measures. The scene is run headless as `vinesim run` runs it (the same
// Scenario steps, trajectory rows formatted at the scene's log rate; the formatted rows are dropped instead of
// written), `repeats` times from the start, with a StepProfiler around every step and, when profiling, handed
// down to every phase (sim/profile/step_profiler.h). After each repeat a bare Bullet chain of that repeat's
// largest active link count (sim/profile/bare_chain.h) is stepped as many times as the run stepped, with the
// scene's h and world settings: the same-run baseline of "body / bare chain".
// Units: SI; times are wall-clock seconds from the monotonic clock. Rates are per wall second of the measured
// steps (the sum of the step totals; the bench's own bookkeeping between steps is not counted). The stepping
// thread's CPU time is also taken around each whole run and bare chain (not per step), for shared machines.
// Ownership: plain values; the scene is only read.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scenes/scene.h"
#include "sim/profile/step_profiler.h"
#include "sim/run/scenario.h"

namespace vine::sim {

struct BenchSettings {
  double duration_s = 0.0;  // simulated time per repeat [s]; <= 0: the scene's duration
  int repeats = 1;          // >= 1
  bool profile = true;      // hand the profiler down (false: step totals only, for the overhead check)
  bool baseline = true;     // step the bare chain after each repeat
};

using PhaseSeconds = std::array<double, kPhaseCount>;  // wall time per phase [s]

// Sums of the phases over some steps, with the sampled phases (the solver's chain solve and PGS iterations,
// step_profiler.h) summed over the sampled steps only, and the solver's time on those steps.
struct PhaseSums {
  PhaseSeconds measured_s{};      // [s]
  double sampled_solver_s = 0.0;  // the solver on the sampled steps [s]
};
void add(PhaseSums& sums, const StepProfiler& profiler);  // the profiler's last step
void add(PhaseSums& sums, const PhaseSums& more);
// Every phase over all the steps: the sampled phases as their share of the solver on the sampled steps times
// the solver on all steps (a ratio estimate: a delay that hits one sampled step shifts the split a little and
// leaves the solver's total as measured; the solver's remainder is never negative).
PhaseSeconds estimatedPhases(const PhaseSums& sums);

// One slice of simulated time; values summed over the repeats.
struct CostBucket {
  double t_start_s = 0.0;     // simulated [s]
  double t_end_s = 0.0;       // simulated [s]
  double wall_s = 0.0;        // measured step totals [s]
  PhaseSums phases;
  int max_active_links = 0;   // links not frozen, largest seen in the slice
  int max_frozen_links = 0;
  std::int64_t steps = 0;
};

struct RepeatResult {
  RunStatus status = RunStatus::Running;  // Running: stopped at the bench's duration while running
  std::string divergence;                 // why, when diverged (or the integrator's error)
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;               // sum of the measured step totals [s]
  double cpu_time_s = 0.0;                // CPU time of the stepping thread over the run's loop [s]
  std::int64_t steps = 0;
  PhaseSums phases;
  double active_link_steps = 0.0;         // sum over steps of the links not frozen
  double frozen_link_steps = 0.0;         // sum over steps of the frozen links
  int max_active_links = 0;
  std::int64_t cvode_steps = 0;           // CVODE internal steps taken in the run
  std::int64_t cvode_rhs_evals = 0;
  std::uint64_t state_hash = 0;           // Twin::stateHash at the end
  int baseline_links = 0;                 // 0: no baseline
  double baseline_wall_time_s = 0.0;      // the bare chain, `steps` steps [s]
  double baseline_cpu_time_s = 0.0;       // the same in CPU time of the thread [s]
};

struct BenchResult {
  std::vector<RepeatResult> repeats;
  double physics_step_s = 0.0;  // h [s]
  double duration_s = 0.0;      // simulated time asked for per repeat [s]
  double bucket_s = 0.0;        // width of the cost buckets [s simulated]
  std::vector<CostBucket> buckets;
};

// Progress: repeat index (0-based), simulated time reached and the duration; `baseline` while the bare
// chain runs. Called every few hundred steps.
using BenchProgress = std::function<void(int repeat, double t_s, double duration_s, bool baseline)>;

// Throws std::invalid_argument when the scene cannot be run (as Scenario does) or repeats < 1. A repeat that
// diverges or whose integrator fails ends the bench after that repeat (its status says which).
BenchResult runBench(const scenes::Scene& scene, const BenchSettings& settings, const BenchProgress& progress = {});

// Width of the cost buckets for a run of `duration_s` at step h: 1 s of simulated time, or a tenth of the
// run when that is shorter than 10 s; a whole number of steps.
double bucketWidth(double duration_s, double h_s);

}  // namespace vine::sim
