// soak: a long run of the whole twin on flat ground under an operator who
// grows, retracts and steers at random (seeded), made twice. It checks what
// must hold however long a run lasts:
//  * no NaN: the run never diverges, and every link's velocity stays finite;
//  * bounded energy: the links' translational kinetic energy never exceeds
//    the work the robot's pressures can do at all, p_max pi r^2 L_max for the
//    body plus the same for the three steering actuators (multiple 1: a
//    physical run stays orders of magnitude below it, a blow-up does not);
//  * CVODE never fails (a failed base-station step ends the run as diverged);
//  * the two runs end with the same state_hash.
// It prints the simulated and wall time of each run and the largest energy
// ratio seen; exit status 1 if a check fails.
//
// usage: soak [--duration S] [--seed N] [--length-max M] [--step S]
//   defaults: one simulated hour, seed 1, a 2 m body (the competition
//   preset, shortened so that the hour takes hours rather than days of CPU),
//   2 ms physics step.
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "model/robot_description.h"
#include "scenes/scene_loader.h"
#include "sim/run/scenario.h"

namespace {

using vine::scenes::Scene;

struct Options {
  double duration_s = 3600.0;
  std::uint64_t seed = 1;
  double length_max_m = 2.0;
  double step_s = 0.002;
};

struct Outcome {
  bool ok = true;
  std::string failure;
  std::uint64_t hash = 0;
  double sim_time_s = 0.0;
  double wall_s = 0.0;
  double cpu_s = 0.0;  // this process's CPU time over the run: the machine may be shared
  double max_energy_ratio = 0.0;
  long keyframes = 0;
  long cvode_steps = 0;
};

// The operator: a keyframe every 2-10 s, each setting every control. Grows
// 60 % of the time, bends up to 40 degrees in any plane. Uniform draws from
// the generator's top 53 bits (std::uniform_real_distribution is not the
// same on every standard library).
vine::scenes::TeleopScript randomOperator(std::uint64_t seed, double duration_s) {
  std::mt19937_64 gen(seed);
  const auto u = [&gen](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(gen() >> 11) * 0x1.0p-53; };
  vine::scenes::TeleopScript s;
  s.name = "soak_operator";
  s.interpolation = vine::scenes::Interpolation::Linear;
  for (double t = 0.0; t <= duration_s; t += u(2.0, 10.0)) {
    vine::scenes::Keyframe k;
    k.t_s = t;
    k.pressure_knob = u(0.4, 1.0);
    k.speed_slider = u(0.0, 1.0);
    k.direction = u(0.0, 1.0) < 0.6 ? vine::scenes::Direction::Grow : vine::scenes::Direction::Retract;
    k.joystick = vine::controller::bendQuaternion(u(0.0, 40.0) * std::numbers::pi / 180.0, u(0.0, 2.0 * std::numbers::pi));
    k.estop = false;
    s.keyframes.push_back(k);
  }
  return s;
}

Scene flatGround(const Options& o) {
  const std::string text =
      "kind: scene\nname: soak_flat_ground\n"
      "duration_s: " + std::to_string(o.duration_s) + "\nphysics_step_s: " + std::to_string(o.step_s) + "\n"
      "control_period_s: 0.01\nlog_rate_hz: 10\n"
      "ground: {kind: plane, height_m: 0}\n"
      "robot:\n  preset: competition\n  base: {position_m: [0, 0, 0.04]}\n"
      "  body: {length_max_m: " + std::to_string(o.length_max_m) + "}\n";
  vine::scenes::LoadResult<Scene> r = vine::scenes::loadSceneText("soak_flat_ground.yaml", text);
  if (!r.ok()) {
    for (const auto& d : r.diagnostics) std::fprintf(stderr, "%s\n", vine::scenes::formatDiagnostic(d).c_str());
    std::exit(2);
  }
  Scene scene = std::move(*r.value);
  scene.teleop = vine::scenes::Teleop{"soak_operator", randomOperator(o.seed, o.duration_s)};
  return scene;
}

Outcome soak(const Options& o) {
  const Scene scene = flatGround(o);
  vine::sim::ScenarioSettings settings;
  settings.stall_window_s = std::numeric_limits<double>::infinity();  // a retracting or full-length body is no stall
  vine::sim::Scenario scenario(scene, settings);
  const vine::model::RobotDescription& d = scene.robot.body;
  const double link_mass_kg = vine::model::evertedMassPerLength(d) * d.link_length_m;
  const double work_j = (d.pressure_max_pa * d.body_radius_m * d.body_radius_m +
                         3.0 * d.steering_pressure_max_pa * d.actuator_radius_m * d.actuator_radius_m) *
                        std::numbers::pi * d.body_length_max_m;
  Outcome out;
  out.keyframes = static_cast<long>(std::get<vine::scenes::TeleopScript>(scene.teleop->input).keyframes.size());
  const long check_every = std::max(1L, std::lround(0.1 / o.step_s));  // ten times a simulated second
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  long step = 0;
  while (scenario.step() == vine::sim::RunStatus::Running) {
    if (++step % check_every != 0) continue;
    double energy_j = 0.0;
    for (const auto& piece : scenario.twin().body().body().capture().pieces) {
      const auto& v = piece.kinematics.linear_velocity_mps;
      energy_j += 0.5 * link_mass_kg * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    }
    if (!std::isfinite(energy_j)) {
      out.ok = false;
      out.failure = "a link velocity is not finite at t = " + std::to_string(scenario.twin().time()) + " s";
      break;
    }
    out.max_energy_ratio = std::max(out.max_energy_ratio, energy_j / work_j);
    if (energy_j > work_j) {
      out.ok = false;
      out.failure = "kinetic energy " + std::to_string(energy_j) + " J above the " + std::to_string(work_j) +
                    " J the pressures can do, at t = " + std::to_string(scenario.twin().time()) + " s";
      break;
    }
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  out.sim_time_s = scenario.twin().time();
  out.cvode_steps = scenario.twin().baseStation().stats().steps;
  if (out.ok && scenario.status() == vine::sim::RunStatus::Diverged) {
    out.ok = false;
    out.failure = "diverged at t = " + std::to_string(out.sim_time_s) + " s: " + scenario.divergence();
  }
  out.hash = scenario.twin().stateHash();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--duration") o.duration_s = std::atof(argv[i + 1]);
    else if (a == "--seed") o.seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (a == "--length-max") o.length_max_m = std::atof(argv[i + 1]);
    else if (a == "--step") o.step_s = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: soak [--duration S] [--seed N] [--length-max M] [--step S]\n");
      return 2;
    }
  }
  bool ok = true;
  std::uint64_t first_hash = 0;
  for (int run = 1; run <= 2; ++run) {
    const Outcome r = soak(o);
    std::printf("soak run %d: %.0f s simulated in %.1f s wall, %.1f s CPU (%.2fx real time per CPU second), "
                "%ld keyframes, %ld CVODE steps, largest kinetic energy %.3g of the available work, "
                "state_hash %016llx%s%s\n",
                run, r.sim_time_s, r.wall_s, r.cpu_s, r.sim_time_s / r.cpu_s, r.keyframes, r.cvode_steps,
                r.max_energy_ratio,
                static_cast<unsigned long long>(r.hash), r.ok ? "" : ": FAIL: ", r.failure.c_str());
    std::fflush(stdout);
    ok = ok && r.ok && r.sim_time_s >= o.duration_s - o.step_s;
    if (run == 1) first_hash = r.hash;
    else if (r.hash != first_hash) {
      std::printf("soak: FAIL: the second run ends with another state_hash\n");
      ok = false;
    }
  }
  return ok ? 0 : 1;
}
