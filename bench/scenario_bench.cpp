// Step rate of whole scenarios:
//  * Jitosho et al.'s published scenario (ICRA 2021, Sec. IV-A), rebuilt in
//    3-D: a 30-link body growing at 40 mm/s past a circular obstacle of
//    60 mm radius (a vertical cylinder) for 4 s. They report 3.0 ms of
//    compute per 10 ms step, i.e. 3.3x real time; the counter `x_jitosho` is
//    our real-time factor over theirs. Like their simulator, this is the body
//    with its growth, not the base station or controller.
//  * each shipped scene for a fixed simulated time from its start, and each
//    whole (BM_FullRun*: to its goal or its own duration), with its own
//    teleop (rendering off), the whole twin (controller + base station +
//    body + environment): real-time factor, steps per second, and the mean
//    share of frozen links over the steps.
// The bare body on the floor is in bench_body; this binary measures the
// coupled step.
#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <memory>
#include <string>

#include "model/robot_description.h"
#include "scenes/scene_loader.h"
#include "sim/body/physics_world.h"
#include "sim/body/vine_sim.h"
#include "sim/run/scenario.h"

namespace {

constexpr double kJitoshoRealTimeFactor = 10.0 / 3.0;  // 10 ms step in 3.0 ms (their Sec. IV-A)

// Arguments: physics step [us] (1 ms, the scenes' step, and Jitosho et al.'s 10 ms) and solver iterations.
void BM_JitoshoObstacle(benchmark::State& state) {
  const double h = 1e-6 * static_cast<double>(state.range(0));
  const double duration = 4.0;
  for (auto _ : state) {
    state.PauseTiming();
    vine::sim::VineSimConfig c;
    c.robot = vine::model::competitionRobot();
    // 30 links over the 0.16 m grown in 4 s plus the start length.
    c.robot.link_length_m = 0.02;
    c.initial_length_m = 0.44;
    c.base_position_m = {0.0, 0.0, c.robot.body_radius_m};
    c.solver_iterations = static_cast<int>(state.range(1));
    vine::sim::VineSim sim(c);
    sim.addGroundPlane(0.0, {0.3});
    // The 60 mm-radius cylinder ahead and to the side of the tip's path (its surface 1.5 cm into the body's
    // 2.5 cm radius at x = 0.55 m), so the body grows past it in contact.
    sim.physicsWorld().addStatic(std::make_unique<btCylinderShapeZ>(btVector3(0.06, 0.06, 0.1)),
                                 btTransform(btQuaternion::getIdentity(), btVector3(0.55, 0.07, 0.1)), {0.3});
    vine::sim::BodyInputs in;
    in.growth_speed_mps = 0.04;
    in.body_pressure_pa = 14e3;
    state.ResumeTiming();
    const long n = std::lround(duration / h);
    for (long k = 0; k < n; ++k) sim.step(in, h);
    benchmark::DoNotOptimize(sim.body().tipPosition());
  }
  const double rtf = duration * static_cast<double>(state.iterations());
  state.counters["real_time_factor"] = benchmark::Counter(rtf, benchmark::Counter::kIsRate);
  state.counters["x_jitosho"] = benchmark::Counter(rtf / kJitoshoRealTimeFactor, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_JitoshoObstacle)
    ->Args({1000, 30})
    ->Args({10000, 30})
    ->Args({10000, 20})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// seconds <= 0: the whole run, to the scene's goal or its own duration (what `vinesim run` does).
void runScene(benchmark::State& state, const std::string& file, double seconds) {
  auto loaded = vine::scenes::loadScene(std::string(VINESIM_SOURCE_DIR) + "/scenes/" + file);
  if (!loaded.ok()) {
    state.SkipWithError("scene does not load");
    return;
  }
  double simulated_s = 0.0;
  double steps = 0.0;
  double frozen_share_sum = 0.0;  // sum over steps of frozen links / links
  for (auto _ : state) {
    state.PauseTiming();
    vine::sim::ScenarioSettings settings;
    settings.duration_s = seconds;
    vine::sim::Scenario scenario(*loaded.value, settings);
    state.ResumeTiming();
    while (scenario.step() == vine::sim::RunStatus::Running) {
      const vine::sim::VineBody& body = scenario.twin().body().body();
      steps += 1.0;
      if (body.links() > 0) frozen_share_sum += static_cast<double>(body.frozenLinks()) / body.links();
    }
    simulated_s += scenario.twin().time();
    benchmark::DoNotOptimize(scenario.twin().time());
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  state.counters["steps_per_second"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["frozen_fraction"] = steps > 0.0 ? frozen_share_sum / steps : 0.0;
  state.counters["simulated_s"] = simulated_s / static_cast<double>(state.iterations());
}

void BM_SceneRobosoft(benchmark::State& s) { runScene(s, "robosoft2018.yaml", 20.0); }
void BM_SceneChavinL1(benchmark::State& s) { runScene(s, "chavin_location1.yaml", 20.0); }
void BM_SceneChavinL2(benchmark::State& s) { runScene(s, "chavin_location2.yaml", 20.0); }
void BM_SceneChavinL3(benchmark::State& s) { runScene(s, "chavin_location3.yaml", 20.0); }
BENCHMARK(BM_SceneRobosoft)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SceneChavinL1)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SceneChavinL2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SceneChavinL3)->Unit(benchmark::kMillisecond)->Iterations(1);
// Whole runs (issue 13's targets: >= 20x real time each).
void BM_FullRunRobosoft(benchmark::State& s) { runScene(s, "robosoft2018.yaml", 0.0); }
void BM_FullRunChavinL1(benchmark::State& s) { runScene(s, "chavin_location1.yaml", 0.0); }
void BM_FullRunChavinL2(benchmark::State& s) { runScene(s, "chavin_location2.yaml", 0.0); }
void BM_FullRunChavinL3(benchmark::State& s) { runScene(s, "chavin_location3.yaml", 0.0); }
BENCHMARK(BM_FullRunRobosoft)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_FullRunChavinL1)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_FullRunChavinL2)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_FullRunChavinL3)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
