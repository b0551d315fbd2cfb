// The cost of stepping from Python: the vinesim module (python/), driven from
// an embedded interpreter, against the CLI's own loop in C++ (`while
// (scenario.step() == Running)`, as sim/cli/run_command.cpp steps, without its
// trajectory and progress output, so the baseline is the bare stepping cost),
// for the same run: the first 5 s of the RoboSoft course with its shipped
// operator script.
//
// Each iteration runs the C++ baseline and the Python variant on the same
// thread, in alternating order, and takes the thread CPU time of each (the
// machines are shared: CPU time, the two measured back to back under the
// same load). Interference from other processes only ever adds time, so the
// ratio of the fastest runs, python_over_cli_min, is the robust estimate;
// python_over_cli_mean (ratio of the totals) is reported beside it, and
// cli_cpu_s / python_cpu_s are the fastest runs [s]. The target is < 1.05.
// Because that difference is within the noise of a shared machine, the cost
// Python adds is also measured apart: call_overhead is the CPU time of the
// variant's calls (the same number of them) on a run that has ended, so each
// returns at once, over the CLI's time for the run: what the Python side costs
// on top of the same C++ stepping.
// Both runs must end with the same state_hash, or the benchmark reports an
// error. Setting up a run (building the scenario) is not timed on either
// side. Variants:
//   0  sim.run(): one call for the whole run;
//   1  a policy loop: sim.step(10) per control period, reading sim.tip();
//   2  sim.step() once per 1 ms physics step, the finest a caller can go.
#include <benchmark/benchmark.h>
#include <pybind11/embed.h>

#include <algorithm>
#include <ctime>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "scenes/scene_loader.h"
#include "sim/run/scenario.h"

namespace py = pybind11;

namespace {

constexpr double kDurationS = 5.0;
const char* const kCourse = VINESIM_SOURCE_DIR "/scenes/robosoft2018.yaml";

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The Python side: make() builds a Simulation (untimed), drive[variant](sim) steps it to its end.
constexpr const char* kPython = R"(
import sys
sys.path.insert(0, PYTHON_DIR)
import vinesim

scene = vinesim.load_scene(COURSE)

def make():
    return vinesim.Simulation(scene, duration_s=DURATION)

def whole(sim):
    sim.run()

def policy(sim):
    while sim.step(10) == "running":
        sim.tip()

def every_step(sim):
    step = sim.step
    while step() == "running":
        pass

drive = [whole, policy, every_step]

# The calls of one run, on a run that has ended (each returns at once).
STEPS = round(DURATION / scene.physics_step_s)

def whole_calls(sim):
    sim.run()

def policy_calls(sim):
    for _ in range(STEPS // 10):
        sim.step(10)
        sim.tip()

def every_step_calls(sim):
    step = sim.step
    for _ in range(STEPS):
        step()

calls = [whole_calls, policy_calls, every_step_calls]
)";

void BM_PythonOverCli(benchmark::State& state) {
  py::dict ns;
  ns["PYTHON_DIR"] = VINESIM_PYTHON_DIR;
  ns["COURSE"] = kCourse;
  ns["DURATION"] = kDurationS;
  py::exec(kPython, ns);
  const py::object make = ns["make"];
  const py::object drive = ns["drive"][py::int_(state.range(0))];
  const py::object calls = ns["calls"][py::int_(state.range(0))];

  auto loaded = vine::scenes::loadScene(kCourse);
  if (!loaded.ok()) {
    state.SkipWithError("the course does not load");
    return;
  }
  vine::sim::ScenarioSettings settings;
  settings.duration_s = kDurationS;
  double cli_total_s = 0.0;
  double python_total_s = 0.0;
  double cli_min_s = std::numeric_limits<double>::infinity();
  double python_min_s = std::numeric_limits<double>::infinity();
  bool python_first = false;
  py::object ended;
  for (auto _ : state) {
    vine::sim::Scenario scenario(*loaded.value, settings);
    const py::object sim = make();
    const auto cli = [&] {
      const double t0 = threadCpuSeconds();
      while (scenario.step() == vine::sim::RunStatus::Running) {
      }
      return threadCpuSeconds() - t0;
    };
    const auto python = [&] {
      const double t0 = threadCpuSeconds();
      drive(sim);
      return threadCpuSeconds() - t0;
    };
    double cli_s = 0.0;
    double python_s = 0.0;
    if (python_first) {
      python_s = python();
      cli_s = cli();
    } else {
      cli_s = cli();
      python_s = python();
    }
    python_first = !python_first;
    ended = sim;
    state.SetIterationTime(python_s);
    cli_total_s += cli_s;
    python_total_s += python_s;
    cli_min_s = std::min(cli_min_s, cli_s);
    python_min_s = std::min(python_min_s, python_s);
    if (sim.attr("state_hash")().cast<std::string>() != fmt::format("{:016x}", scenario.twin().stateHash())) {
      state.SkipWithError("the Python run and the C++ run differ");
      return;
    }
  }
  double t0 = threadCpuSeconds();
  calls(ended);
  state.counters["call_overhead"] = (threadCpuSeconds() - t0) / cli_min_s;
  state.counters["cli_cpu_s"] = cli_min_s;
  state.counters["python_cpu_s"] = python_min_s;
  state.counters["python_over_cli_min"] = python_min_s / cli_min_s;
  state.counters["python_over_cli_mean"] = python_total_s / cli_total_s;
}
BENCHMARK(BM_PythonOverCli)->ArgName("variant")->Arg(0)->Arg(1)->Arg(2)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(8);

}  // namespace

int main(int argc, char** argv) {
  py::scoped_interpreter python;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
