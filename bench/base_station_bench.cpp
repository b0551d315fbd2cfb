// bench_base_station: cost of one 1 ms physics step of the base station (issue 4): the plant ODE
// integrated by CVODE at the default tolerances (sim/base_station/base_station.cpp), driven by the
// paper's controller at its 10 ms period with zero-order hold, in three phases:
//   growing  - full knob, slider 0.5 (the motor braking, taut tail), steady growth;
//   steering - the same plus the joystick sweeping a 60-degree bend around a full circle every 2 s,
//              so the three actuator set-points change every control period;
//   estop    - the first 2 s after the e-stop (solenoid de-energised: supply cut, all volumes vented).
// Counters per physics step: CVODE internal steps, rhs evaluations, Newton iterations, Jacobian
// evaluations, error-test failures, re-initialisations. BM_CoupledStep runs the base station with
// the Bullet body (competition robot lying on the floor, growing) and reports the station's share
// of the coupled step time (issue target: < 20 %).
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "controller/config.h"
#include "controller/controller.h"
#include "controller/joystick.h"
#include "model/base_station/station_params.h"
#include "sim/base_station/base_station.h"
#include "sim/body/vine_sim.h"
#include "sim/twin/twin.h"

namespace {

namespace bs = vine::model::base_station;
using vine::controller::ControllerInput;
using vine::controller::ControllerOutput;
using vine::controller::VineController;
using vine::sim::BaseStation;

constexpr double kH = 1e-3;            // physics step [s]
constexpr int kStepsPerControl = 10;   // controller period 10 ms (controller/config.cpp)

enum class Phase { kGrowing, kSteering, kEstop };

// The controller + base station pair in the fixed step order: controller at its period (ZOH),
// then the plant.
class StationLoop {
 public:
  StationLoop(const bs::BaseStationParams& params, const vine::controller::ControllerConfig& cc,
              const vine::sim::BaseStationInit& init)
      : controller_(cc), station_(params, init), t_(init.t0_s) {}

  void step(Phase phase, const vine::sim::BodyFeedback& fb) {
    if (steps_ % kStepsPerControl == 0) {
      const auto& c = controller_.config();
      ControllerInput in{};
      in.r_p = c.adc_max_count;
      in.r_m = c.adc_max_count / 2;
      in.direction = -1;
      in.q_w = 1.0;
      if (phase == Phase::kSteering) {
        const double phi = 2.0 * std::numbers::pi * std::fmod(t_, 2.0) / 2.0;
        const auto q = vine::controller::bendQuaternion(std::numbers::pi / 3.0, phi);
        in.q_w = q.w;
        in.q_x = q.x;
        in.q_y = q.y;
        in.q_z = q.z;
      }
      in.estop = phase == Phase::kEstop;
      in.encoder_count = station_.encoderCount();
      const ControllerOutput out = controller_.update(in);
      station_.setCommands({out.p_cmd_body_pa, out.p_cmd_act_pa[0], out.p_cmd_act_pa[1], out.p_cmd_act_pa[2]},
                           out.motor_u_v, !in.estop);
    }
    ++steps_;
    t_ += kH;
    station_.advance(t_, fb);
  }
  BaseStation& station() { return station_; }

 private:
  VineController controller_;
  BaseStation station_;
  double t_;
  long steps_ = 0;
};

vine::sim::BaseStationInit pressurised(const vine::controller::ControllerConfig& cc, double length_m) {
  vine::sim::BaseStationInit init;
  init.length_m = length_m;
  init.p_tank_pa = 3.5e5;
  init.p_volumes_pa = {cc.p_max_body_pa, 0.0, 0.0, 0.0};
  return init;
}

void reportPerStep(benchmark::State& state, const vine::sim::CvodeStats& before, const vine::sim::CvodeStats& after,
                   double physics_steps) {
  auto per = [&](long a, long b) { return static_cast<double>(a - b) / physics_steps; };
  state.counters["cv_steps_per_step"] = per(after.steps, before.steps);
  state.counters["rhs_per_step"] = per(after.rhs_evals, before.rhs_evals);
  state.counters["newton_per_step"] = per(after.nonlin_iters, before.nonlin_iters);
  state.counters["jac_per_step"] = per(after.jac_evals, before.jac_evals);
  state.counters["errfail_per_step"] = per(after.err_test_fails, before.err_test_fails);
  state.counters["reinit_per_step"] = per(after.reinits, before.reinits);
}

void runningPhase(benchmark::State& state, Phase phase) {
  const auto cc = vine::controller::competitionConfig();
  StationLoop loop(bs::competitionStation(), cc, pressurised(cc, 0.5));
  for (int i = 0; i < 2000; ++i) loop.step(phase, {});  // settle 2 s, untimed
  const auto before = loop.station().stats();
  for (auto _ : state) loop.step(phase, {});
  reportPerStep(state, before, loop.station().stats(), static_cast<double>(state.iterations()));
}

void BM_StationGrowing(benchmark::State& state) { runningPhase(state, Phase::kGrowing); }
void BM_StationSteering(benchmark::State& state) { runningPhase(state, Phase::kSteering); }

// One benchmark iteration = the first 2000 steps (2 s) after an e-stop from steady growth; the
// construction and the 1 s of growth before it are not timed.
void BM_StationEstop(benchmark::State& state) {
  const auto cc = vine::controller::competitionConfig();
  constexpr int kEstopSteps = 2000;
  vine::sim::CvodeStats sum_before{}, sum_after{};
  for (auto _ : state) {
    state.PauseTiming();
    StationLoop loop(bs::competitionStation(), cc, pressurised(cc, 0.5));
    for (int i = 0; i < 1000; ++i) loop.step(Phase::kGrowing, {});
    const auto before = loop.station().stats();
    state.ResumeTiming();
    for (int i = 0; i < kEstopSteps; ++i) loop.step(Phase::kEstop, {});
    state.PauseTiming();
    const auto after = loop.station().stats();
    sum_before.steps += before.steps;
    sum_before.rhs_evals += before.rhs_evals;
    sum_before.nonlin_iters += before.nonlin_iters;
    sum_before.jac_evals += before.jac_evals;
    sum_before.err_test_fails += before.err_test_fails;
    sum_before.reinits += before.reinits;
    sum_after.steps += after.steps;
    sum_after.rhs_evals += after.rhs_evals;
    sum_after.nonlin_iters += after.nonlin_iters;
    sum_after.jac_evals += after.jac_evals;
    sum_after.err_test_fails += after.err_test_fails;
    sum_after.reinits += after.reinits;
    state.ResumeTiming();
  }
  const double steps = static_cast<double>(state.iterations()) * kEstopSteps;
  reportPerStep(state, sum_before, sum_after, steps);
  // Wall time per physics step (the Time column is per 2000-step iteration).
  state.counters["time_per_step"] = benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// This thread's CPU time [s] (POSIX): the share is measured in CPU time, so that other processes on
// a loaded machine do not distort it.
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Base station + Bullet body, coupled each 1 ms step: station first (its growth speed, pressures and
// tail tension feed the body), then the body. Argument: grown length [cm]. station_us and body_us
// are thread CPU time per step (each includes one clock read, ~0.1-0.3 us).
void BM_CoupledStep(benchmark::State& state) {
  const double length_m = static_cast<double>(state.range(0)) * 0.01;
  const auto cc = vine::controller::competitionConfig();
  StationLoop loop(bs::competitionStation(), cc, pressurised(cc, length_m));
  vine::sim::VineSimConfig c;
  c.robot = vine::model::competitionRobot();
  c.initial_length_m = length_m;
  c.base_position_m = Eigen::Vector3d(0, 0, c.robot.body_radius_m);
  vine::sim::VineSim sim(c);
  sim.addGroundPlane(0.0, vine::sim::SurfaceProperties{0.5});
  const vine::model::TailFriction friction{bs::competitionStation().growth.capstan_mu,
                                           bs::competitionStation().growth.tail_drag_npm};
  auto coupled = [&](double& station_s, double& body_s) {
    const double t0 = threadCpuSeconds();
    loop.step(Phase::kSteering, {});
    const double t1 = threadCpuSeconds();
    sim.step(vine::sim::bodyInputsFrom(loop.station().state(), friction), kH);
    const double t2 = threadCpuSeconds();
    station_s += t1 - t0;
    body_s += t2 - t1;
  };
  double station_s = 0.0, body_s = 0.0;
  for (int i = 0; i < 500; ++i) coupled(station_s, body_s);  // settle, untimed
  station_s = body_s = 0.0;
  for (auto _ : state) coupled(station_s, body_s);
  const double n = static_cast<double>(state.iterations());
  state.counters["station_us"] = 1e6 * station_s / n;
  state.counters["body_us"] = 1e6 * body_s / n;
  state.counters["station_share"] = station_s / (station_s + body_s);
  state.counters["links"] = static_cast<double>(sim.body().links());
}

}  // namespace

BENCHMARK(BM_StationGrowing);
BENCHMARK(BM_StationSteering);
BENCHMARK(BM_StationEstop)->Iterations(20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CoupledStep)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
