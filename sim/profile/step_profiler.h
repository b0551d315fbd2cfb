// StepProfiler: where the wall time of one physics step goes, phase by phase, measured with the monotonic
// clock (std::chrono::steady_clock) around each phase. `vinesim bench` owns one and hands a pointer down
// (Scenario -> Twin -> VineSim -> PhysicsWorld -> world and solver); every timing site takes a
// StepProfiler* and does nothing but a null test when it is null, so a run without a profiler pays nothing
// measurable (bench/profiler_bench.cpp checks both that and the cost when on).
//
// Phases form a tree (phaseParent): the top-level phases follow each other inside a step and should add up
// to the step total measured around the whole step; a child is measured inside its parent, and what a parent
// spends outside its measured children is reported as that parent's remainder by the caller.
// Two ways to measure: ScopedPhase / timePhase (one clock read at each end), and laps (startLap, then lap(p)
// gives p the time since the previous mark: one clock read per boundary).
// Sampled phases: the split of the solver into its chain solve and its PGS iterations crosses a boundary twice
// per solver iteration (60 clock reads a step at 30 iterations, more than all the other phases together), so it
// is measured on every kSampledEvery-th step only (sampledLap; sampling() tells which). The caller turns the
// sampled steps' split into an estimate for all steps (bench_run.h, estimatedPhases). The solver itself, and
// every other phase, is measured on every step.
//
// State: the current step's accumulators and the step count (which steps are sampled); the caller reads the
// accumulators after endStep() and clears them with beginStep(). Units: nanoseconds (integers, so sums do not
// depend on order). Not thread-safe: one profiler per stepping thread.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>

namespace vine::sim {

enum class Phase : std::uint8_t {
  kTeleop,          // operator input sampled from the teleop script or log
  kController,      // VineController::update and the commands handed to the base station
  kBaseStation,     // base-station ODE over the step (CVODE)
  kBodyPrepare,     // joint moments, implicit stiffness and growth motor set before the Bullet step
  kBullet,          // btDiscreteDynamicsWorld::stepSimulation
  kBroadPhase,      //   AABB update and overlapping-pair search (child of kBullet)
  kNarrowPhase,     //   contact generation for the overlapping pairs (child of kBullet)
  kSolver,          //   constraint solver (child of kBullet)
  kChainSolve,      //     block factorisation and solves of the chain's joint rows and tip contacts (child of
                    //     kSolver; sampled)
  kPgsIterations,   //     Bullet's PGS sweeps over the remaining rows and the friction-cone projection after each,
                    //     split impulse included (child of kSolver; sampled)
  kIntegration,     //   motion prediction and transform integration (child of kBullet)
  kGrowthFreezing,  // growth bookkeeping, link spawning, freezing and waking
  kFeedback,        // body sensors read for the next plant step (turning angle, tip load)
  kSceneChecks,     // obstacle outcomes, goals, stall and divergence checks
  kLogging,         // trajectory rows
};
inline constexpr std::size_t kPhaseCount = 15;

// Stable key (JSON, --compare), label (tables) and parent (kPhaseCount for a top-level phase).
const char* phaseKey(Phase p);
const char* phaseLabel(Phase p);
std::size_t phaseParent(Phase p);
inline constexpr std::size_t index(Phase p) { return static_cast<std::size_t>(p); }

class StepProfiler {
 public:
  using Clock = std::chrono::steady_clock;
  using Nanoseconds = std::array<std::int64_t, kPhaseCount>;

  // Steps of which the sampled phases are measured: 1 in kSampledEvery (prime, so that it does not beat with
  // the control or log periods, which are multiples of 10 steps).
  static constexpr std::int64_t kSampledEvery = 7;

  // Clears the accumulators and starts the step's clock.
  void beginStep() {
    phases_.fill(0);
    sampling_ = steps_ % kSampledEvery == 0;
    ++steps_;
    step_start_ = Clock::now();
  }
  // Stops the step's clock: total() is the step's wall time from beginStep().
  void endStep() { total_ns_ = ns(Clock::now() - step_start_); }
  // True on the steps whose sampled phases are measured.
  bool sampling() const { return sampling_; }

  void add(Phase p, Clock::duration d) { phases_[index(p)] += ns(d); }
  void startLap() { lap_ = Clock::now(); }
  void lap(Phase p) {
    const Clock::time_point now = Clock::now();
    phases_[index(p)] += ns(now - lap_);
    lap_ = now;
  }

  const Nanoseconds& phases() const { return phases_; }
  std::int64_t total() const { return total_ns_; }

 private:
  static std::int64_t ns(Clock::duration d) { return std::chrono::duration_cast<std::chrono::nanoseconds>(d).count(); }

  Nanoseconds phases_{};
  std::int64_t total_ns_ = 0;
  std::int64_t steps_ = 0;
  bool sampling_ = false;
  Clock::time_point step_start_{};
  Clock::time_point lap_{};
};

// Times its own lifetime into `phase` of `profiler` (nothing when profiler is null).
class ScopedPhase {
 public:
  ScopedPhase(StepProfiler* profiler, Phase phase) : profiler_(profiler), phase_(phase) {
    if (profiler_ != nullptr) start_ = StepProfiler::Clock::now();
  }
  ~ScopedPhase() {
    if (profiler_ != nullptr) profiler_->add(phase_, StepProfiler::Clock::now() - start_);
  }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  StepProfiler* profiler_;
  Phase phase_;
  StepProfiler::Clock::time_point start_{};
};

// f() timed into `phase`: one line around an existing call.
template <class F>
void timePhase(StepProfiler* profiler, Phase phase, F&& f) {
  const ScopedPhase timer(profiler, phase);
  f();
}

// Lap marks of the sampled phases through a possibly null profiler: only on the sampled steps.
inline void startSampledLap(StepProfiler* profiler) {
  if (profiler != nullptr && profiler->sampling()) profiler->startLap();
}
inline void sampledLap(StepProfiler* profiler, Phase phase) {
  if (profiler != nullptr && profiler->sampling()) profiler->lap(phase);
}

}  // namespace vine::sim
