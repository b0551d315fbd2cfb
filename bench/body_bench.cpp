// bench_body: cost of one physics step of the vine body lying on flat ground while it grows, against link count
// (competition robot, l = 2.5 cm: 400 links = 10 m), with and without freezing; and the same number of bare Bullet
// capsules joined by btPoint2PointConstraint on the same plane with the same solver settings (sim/profile/bare_chain.h).
// Arguments: link count, physics step h [us] (1 ms: the scenes' step; 5 and 10 ms: stable since the chain's joint
// rows are solved as one block, warm_start_solver.h). VineSimConfig's default 30 solver iterations throughout.
// Counters: link_steps_per_s, real_time_factor (simulated time / CPU time), frozen (links frozen at the end).
// Compare CPU time, not wall time, on a shared machine.
#include <benchmark/benchmark.h>

#include <cmath>

#include "model/robot_description.h"
#include "sim/body/vine_sim.h"
#include "sim/profile/bare_chain.h"

namespace {

void report(benchmark::State& state, int links, double h_s) {
  state.counters["link_steps_per_s"] =
      benchmark::Counter(static_cast<double>(links) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] =
      benchmark::Counter(h_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void vineOnFloor(benchmark::State& state, bool freeze) {
  const int links = static_cast<int>(state.range(0));
  const double h = 1e-6 * static_cast<double>(state.range(1));
  vine::sim::VineSimConfig c;
  c.robot = vine::model::competitionRobot();
  c.initial_length_m = links * c.robot.link_length_m;
  c.base_position_m = Eigen::Vector3d(0, 0, c.robot.body_radius_m);
  c.freeze.enabled = freeze;
  c.solver_iterations = static_cast<int>(state.range(2));
  vine::sim::VineSim sim(c);
  sim.addGroundPlane(0.0, vine::sim::SurfaceProperties{0.5});
  vine::sim::BodyInputs settle;
  settle.body_pressure_pa = 10e3;
  // Settle long enough for freezing to reach its steady state (the body freezes from the base outward within
  // ~2.5 s, measured); the run without freezing gets the same history.
  const long settle_steps = std::lround(3.0 / h);
  for (long i = 0; i < settle_steps; ++i) sim.step(settle, h);
  vine::sim::BodyInputs grow = settle;
  grow.growth_speed_mps = 0.02;
  for (auto _ : state) sim.step(grow, h);
  report(state, links, h);
  state.counters["frozen"] = sim.body().frozenLinks();
}

void BM_VineOnFloor(benchmark::State& state) { vineOnFloor(state, false); }
void BM_VineOnFloorFrozen(benchmark::State& state) { vineOnFloor(state, true); }

// Bare baseline: capsules of the same size and mass, ball joints, no laws, no growth (sim/profile/bare_chain.h).
void BM_BareRigidChain(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  const double h = 1e-6 * static_cast<double>(state.range(1));
  vine::sim::WorldSettings ws;
  ws.solver_iterations = 30;
  vine::sim::BareChain chain(vine::model::competitionRobot(), links, ws);
  for (int i = 0; i < 500; ++i) chain.step(h);
  for (auto _ : state) chain.step(h);
  report(state, links, h);
}

}  // namespace

// Arguments: links, step [us], solver iterations (the bare chain always uses 30).
void linkCounts(benchmark::internal::Benchmark* b) {
  for (int links : {50, 80, 100, 200, 400, 500}) b->Args({links, 1000, 30});
}
// The 2 m and 10 m robot at the larger steps; at 10 ms also with 20 iterations, which passes every body test
// at 1 ms and keeps the flat-ground results (the block solve converges the joints in each iteration).
void largeSteps(benchmark::internal::Benchmark* b) {
  for (int h_us : {5000, 10000}) {
    for (int links : {80, 400}) b->Args({links, h_us, 30});
  }
  for (int links : {80, 400}) b->Args({links, 10000, 20});
}

BENCHMARK(BM_VineOnFloor)->Apply(linkCounts)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_VineOnFloorFrozen)->Apply(linkCounts)->Apply(largeSteps)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BareRigidChain)->Apply(linkCounts)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
