// Cost of `vinesim fit` (the target: 3 growth parameters on three 10 s logs in
// under 2 minutes on 2 cores), with 2 threads, against its own unit of cost
// measured in the same run, one 10 s twin run of one log:
//  * BM_ExampleFit: the worked example (examples/plain_tube/fit.yaml: yield,
//    fluidity, reel friction; three 10 s logs fitted, one held out);
//  * BM_ThreeGrowthParameters: the same logs, the three growth-law
//    parameters yield, fluidity and tail drag, each started 33-40 % off the
//    values the logs were made with.
// Counters: twin runs, iterations, `runs_per_s` (throughput on 2 threads).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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

void fitOnce(benchmark::State& state, const vine::scenes::FitSpec& spec) {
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

void BM_ExampleFit(benchmark::State& state) { fitOnce(state, exampleSpec()); }
BENCHMARK(BM_ExampleFit)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_ThreeGrowthParameters(benchmark::State& state) {
  vine::scenes::FitSpec spec = exampleSpec();
  // The logs' values (scripts/make_plain_tube_logs.py; tail drag: plain_tube.yaml's 0.1 N/m).
  const auto param = [](const char* path, double start, double lo, double hi) {
    vine::scenes::FitParameter p;
    p.path = path;
    p.start = start;
    p.min = lo;
    p.max = hi;
    return p;
  };
  spec.parameters = {param("base_station.growth.yield_kpa", 2.0, 0.2, 10.0),
                     param("base_station.growth.fluidity_mpspa", 1.0e-5, 1.0e-6, 1.0e-4),
                     param("base_station.growth.tail_drag_npm", 0.06, 0.0, 2.0)};
  // The robot with the reel friction the logs were made with, so that only the growth law is unknown.
  std::ifstream in(spec.robot);
  std::stringstream text;
  text << in.rdbuf();
  std::string robot = text.str();
  const std::string from = "coulomb_nm: 0.004";
  robot.replace(robot.find(from), from.size(), "coulomb_nm: 0.0065");
  const auto path = std::filesystem::temp_directory_path() / "vinesim_bench_fit_robot.yaml";
  std::ofstream(path) << robot;
  spec.robot = path.string();
  fitOnce(state, spec);
  std::filesystem::remove(path);
}
BENCHMARK(BM_ThreeGrowthParameters)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
