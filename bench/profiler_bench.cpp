// bench_profiler: what the step profiler of `vinesim bench` (sim/profile/step_profiler.h) costs.
//  * Off: a timing site with a null profiler is a null test. BM_ScopedPhaseOff and BM_LapOff time one site
//    (the pointer is hidden from the optimiser, so the test is really made); a step passes ~2 x solver iterations
//    + ~30 sites (about 90 at 30 iterations), so their sum per step is the whole cost of the hooks when off.
//  * On: BM_ScopedPhaseOn (two clock reads) and BM_LapOn (one) per site; and BM_ProfilerOnOverOff, the first
//    seconds of the RoboSoft course run by runBench with the profiler handed down and without (the step totals
//    are measured in both), alternated within each iteration so that the machine's load hits both alike.
//    Counter on_over_off: thread CPU time with / without. Target: < 1.02.
#include <benchmark/benchmark.h>
#include <time.h>

#include <string>

#include "scenes/scene_loader.h"
#include "sim/profile/step_profiler.h"
#include "sim/run/bench_run.h"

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
    vine::sim::lap(p, Phase::kPgsIterations);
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
  p->startLap();
  for (auto _ : state) vine::sim::lap(p, Phase::kPgsIterations);
  benchmark::DoNotOptimize(profiler.phases());
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Argument: simulated seconds of the course per run.
void BM_ProfilerOnOverOff(benchmark::State& state) {
  auto loaded = vine::scenes::loadScene(std::string(VINESIM_SOURCE_DIR) + "/scenes/robosoft2018.yaml");
  if (!loaded.ok()) {
    state.SkipWithError("cannot load scenes/robosoft2018.yaml");
    return;
  }
  vine::sim::BenchSettings settings;
  settings.duration_s = static_cast<double>(state.range(0));
  settings.baseline = false;
  double on_s = 0.0;
  double off_s = 0.0;
  std::uint64_t hash_on = 0;
  std::uint64_t hash_off = 0;
  bool on_first = false;
  for (auto _ : state) {
    for (int k = 0; k < 2; ++k) {
      settings.profile = (k == 0) == on_first;
      const double start = threadCpuSeconds();
      const vine::sim::BenchResult r = vine::sim::runBench(*loaded.value, settings);
      (settings.profile ? on_s : off_s) += threadCpuSeconds() - start;
      (settings.profile ? hash_on : hash_off) = r.repeats.front().state_hash;
    }
    on_first = !on_first;
  }
  if (hash_on != hash_off) state.SkipWithError("the profiler changed the state hash");
  state.counters["on_over_off"] = on_s / off_s;
  state.counters["off_cpu_s"] = off_s / static_cast<double>(state.iterations());
  state.counters["on_cpu_s"] = on_s / static_cast<double>(state.iterations());
}

}  // namespace

BENCHMARK(BM_ScopedPhaseOff);
BENCHMARK(BM_LapOff);
BENCHMARK(BM_ScopedPhaseOn);
BENCHMARK(BM_LapOn);
BENCHMARK(BM_ProfilerOnOverOff)->Arg(5)->Iterations(6)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
