// bench_profiler: what the step profiler of `vinesim bench` (sim/profile/step_profiler.h) costs.
//  * Off: a timing site with a null profiler is a null test. BM_ScopedPhaseOff and BM_LapOff time one site
//    (the pointer is hidden from the optimiser, so the test is really made); a step passes ~2 x solver iterations
//    + ~30 sites (about 90 at 30 iterations), so their sum per step is the whole cost of the hooks when off.
//  * On: BM_ScopedPhaseOn (two clock reads) and BM_LapOn (one) per site; and BM_ProfilerOnOverOff, the first
//    seconds of the RoboSoft course stepped with the profiler and without, in lockstep (below).
//    Counters: on_over_off (thread CPU time with / without; target < 1.02), off_us_per_step,
//    overhead_us_per_step.
#include <benchmark/benchmark.h>
#include <time.h>

#include <string>

#include "scenes/scene_loader.h"
#include "sim/profile/step_profiler.h"
#include "sim/run/scenario.h"

namespace {

using vine::sim::Phase;
using vine::sim::StepProfiler;

StepProfiler* hidden(StepProfiler* p) {
  benchmark::DoNotOptimize(p);
  return p;
}

void BM_ScopedPhaseOff(benchmark::State& state) {
  StepProfiler* p = hidden(nullptr);
  for (auto _ : state) {
    const vine::sim::ScopedPhase timer(p, Phase::kSolver);
    benchmark::ClobberMemory();
  }
}

void BM_LapOff(benchmark::State& state) {
  StepProfiler* p = hidden(nullptr);
  for (auto _ : state) {
    vine::sim::sampledLap(p, Phase::kPgsIterations);
    benchmark::ClobberMemory();
  }
}

void BM_ScopedPhaseOn(benchmark::State& state) {
  StepProfiler profiler;
  StepProfiler* p = hidden(&profiler);
  for (auto _ : state) {
    const vine::sim::ScopedPhase timer(p, Phase::kSolver);
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(profiler.phases());
}

void BM_LapOn(benchmark::State& state) {
  StepProfiler profiler;
  StepProfiler* p = hidden(&profiler);
  p->beginStep();  // the first step is sampled
  p->startLap();
  for (auto _ : state) vine::sim::sampledLap(p, Phase::kPgsIterations);
  benchmark::DoNotOptimize(profiler.phases());
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Argument: simulated seconds of the course. Two scenarios of the course step in lockstep, in alternating chunks
// of kChunk steps, each chunk timed in thread CPU time: one with the profiler handed down and its step clock
// around every step (as runBench does), one stepped bare (as `vinesim run` does). Both do the same work (the
// same deterministic run), and the machine's load falls on both alike.
void BM_ProfilerOnOverOff(benchmark::State& state) {
  constexpr int kChunk = 50;
  auto loaded = vine::scenes::loadScene(std::string(VINESIM_SOURCE_DIR) + "/scenes/robosoft2018.yaml");
  if (!loaded.ok()) {
    state.SkipWithError("cannot load scenes/robosoft2018.yaml");
    return;
  }
  vine::sim::ScenarioSettings settings;
  settings.duration_s = static_cast<double>(state.range(0));
  double on_s = 0.0;
  double off_s = 0.0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    vine::sim::Scenario on(*loaded.value, settings);
    vine::sim::Scenario off(*loaded.value, settings);
    StepProfiler profiler;
    on.setProfiler(&profiler);
    bool running = true;
    while (running) {
      double start = threadCpuSeconds();
      for (int i = 0; i < kChunk && running; ++i) {
        profiler.beginStep();
        running = on.step() == vine::sim::RunStatus::Running;
        profiler.endStep();
      }
      on_s += threadCpuSeconds() - start;
      start = threadCpuSeconds();
      for (int i = 0; i < kChunk && off.status() == vine::sim::RunStatus::Running; ++i) off.step();
      off_s += threadCpuSeconds() - start;
    }
    steps += on.twin().steps();
    if (on.twin().stateHash() != off.twin().stateHash()) state.SkipWithError("the profiler changed the state hash");
  }
  state.counters["on_over_off"] = on_s / off_s;
  state.counters["off_us_per_step"] = 1e6 * off_s / static_cast<double>(steps);
  state.counters["overhead_us_per_step"] = 1e6 * (on_s - off_s) / static_cast<double>(steps);
}

}  // namespace

BENCHMARK(BM_ScopedPhaseOff);
BENCHMARK(BM_LapOff);
BENCHMARK(BM_ScopedPhaseOn);
BENCHMARK(BM_LapOn);
BENCHMARK(BM_ProfilerOnOverOff)->Arg(5)->Iterations(3)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
