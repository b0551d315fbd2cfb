// Cost of `vinesim fit` (issue: fit 3 growth parameters on three 10 s logs in
// under 2 minutes on 2 cores): the worked example's fit
// (examples/plain_tube/fit.yaml: yield, fluidity, reel friction; three 10 s
// logs fitted, one held out) with 2 threads, against its own unit of cost
// measured in the same run, one 10 s twin run of one log. Counters: twin
// runs, iterations, and `runs_per_s` (the twin runs' throughput on 2 threads).
#include <benchmark/benchmark.h>

#include "scenes/fit_file.h"
#include "scenes/scene_loader.h"
#include "sim/fit/fitter.h"

namespace {

const vine::scenes::FitSpec& exampleSpec() {
  static const vine::scenes::FitSpec spec = [] {
    auto r = vine::scenes::loadFitFile(VINESIM_SOURCE_DIR "/examples/plain_tube/fit.yaml");
    if (!r.ok()) throw std::runtime_error("examples/plain_tube/fit.yaml does not load");
    return *r.value;
  }();
  return spec;
}

void BM_OneLogRun(benchmark::State& state) {
  const auto& spec = exampleSpec();
  vine::scenes::SceneLoadOptions options;
  options.robot = spec.robot;
  const auto scene = vine::scenes::loadScene(spec.scene, {}, options);
  for (auto _ : state) {
    const auto r = vine::sim::runLog(*scene.value, spec.logs.front());
    benchmark::DoNotOptimize(r.final_length_m);
  }
}
BENCHMARK(BM_OneLogRun)->Unit(benchmark::kSecond)->Iterations(1);

void BM_ExampleFit(benchmark::State& state) {
  const auto& spec = exampleSpec();
  vine::sim::FitOptions options;
  options.jobs = 2;
  long runs = 0;
  int iterations = 0;
  for (auto _ : state) {
    const vine::sim::FitResult r = vine::sim::fitParameters(spec, options);
    runs = r.runs;
    iterations = r.iterations;
  }
  state.counters["runs"] = static_cast<double>(runs);
  state.counters["iterations"] = iterations;
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ExampleFit)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
