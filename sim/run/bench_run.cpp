#include "sim/run/bench_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <ostream>
#include <stdexcept>

#include <time.h>

#include "sim/body/physics_world.h"
#include "sim/profile/bare_chain.h"
#include "sim/twin/trajectory_csv.h"

namespace vine::sim {
namespace {

constexpr std::int64_t kProgressEverySteps = 250;
constexpr int kBaselineWarmupSteps = 500;  // as BM_BareRigidChain: let the chain settle on the plane first

double seconds(std::int64_t ns) { return 1e-9 * static_cast<double>(ns); }

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Timed {
  double wall_s = 0.0;
  double cpu_s = 0.0;
};

// The bare chain of `links` links stepped `steps` times at h, after the warm-up; its wall and CPU time [s].
Timed timeBareChain(const scenes::Scene& scene, const WorldSettings& world, int links, std::int64_t steps,
                     const std::function<void(double)>& progress) {
  BareChain chain(scene.robot.body, links, world);
  const double h = scene.physics_step_s;
  for (int i = 0; i < kBaselineWarmupSteps; ++i) chain.step(h);
  std::chrono::steady_clock::duration elapsed{};
  const double cpu_start = threadCpuSeconds();
  for (std::int64_t done = 0; done < steps;) {
    const std::int64_t chunk = std::min(kProgressEverySteps, steps - done);
    const auto start = std::chrono::steady_clock::now();
    for (std::int64_t i = 0; i < chunk; ++i) chain.step(h);
    elapsed += std::chrono::steady_clock::now() - start;
    done += chunk;
    if (progress) progress(static_cast<double>(done) * h);
  }
  return {std::chrono::duration<double>(elapsed).count(), threadCpuSeconds() - cpu_start};
}

}  // namespace

void add(PhaseSums& sums, const StepProfiler& profiler) {
  for (std::size_t p = 0; p < kPhaseCount; ++p) sums.measured_s[p] += seconds(profiler.phases()[p]);
  if (profiler.sampling()) sums.sampled_solver_s += seconds(profiler.phases()[index(Phase::kSolver)]);
}

void add(PhaseSums& sums, const PhaseSums& more) {
  for (std::size_t p = 0; p < kPhaseCount; ++p) sums.measured_s[p] += more.measured_s[p];
  sums.sampled_solver_s += more.sampled_solver_s;
}

PhaseSeconds estimatedPhases(const PhaseSums& sums) {
  PhaseSeconds out = sums.measured_s;
  const double scale =
      sums.sampled_solver_s > 0.0 ? sums.measured_s[index(Phase::kSolver)] / sums.sampled_solver_s : 0.0;
  for (Phase p : {Phase::kChainSolve, Phase::kPgsIterations}) out[index(p)] *= scale;
  return out;
}

double bucketWidth(double duration_s, double h_s) {
  const double width = duration_s >= 10.0 ? 1.0 : duration_s / 10.0;
  return static_cast<double>(std::max(1L, std::lround(width / h_s))) * h_s;
}

BenchResult runBench(const scenes::Scene& scene, const BenchSettings& settings, const BenchProgress& progress) {
  if (settings.repeats < 1) throw std::invalid_argument("bench: repeats must be >= 1");
  BenchResult result;
  const double h = scene.physics_step_s;
  result.physics_step_s = h;
  result.duration_s = settings.duration_s > 0.0 ? settings.duration_s : scene.duration_s;
  result.bucket_s = bucketWidth(result.duration_s, h);
  const std::int64_t bucket_steps = std::max(1L, std::lround(result.bucket_s / h));
  const long log_every = std::max(1L, std::lround(1.0 / (scene.log_rate_hz * h)));

  ScenarioSettings scenario_settings;
  scenario_settings.duration_s = result.duration_s;
  for (int r = 0; r < settings.repeats; ++r) {
    Scenario scenario(scene, scenario_settings);
    Twin& twin = scenario.twin();
    StepProfiler profiler;
    if (settings.profile) scenario.setProfiler(&profiler);
    // The rows are formatted as `vinesim run` formats them and dropped: the disk is not the simulator's cost.
    std::ostream sink(nullptr);
    TrajectoryCsv csv(sink);
    csv.write(twin);
    RepeatResult rep;
    const double cpu_start = threadCpuSeconds();
    try {
      while (scenario.status() == RunStatus::Running) {
        profiler.beginStep();
        scenario.step();
        if (twin.steps() % log_every == 0) timePhase(&profiler, Phase::kLogging, [&] { csv.write(twin); });
        profiler.endStep();

        const std::int64_t step = twin.steps() - 1;
        const VineBody& body = twin.body().body();
        const int frozen = body.frozenLinks();
        const int active = body.links() - frozen;
        rep.wall_time_s += seconds(profiler.total());
        add(rep.phases, profiler);
        rep.active_link_steps += active;
        rep.frozen_link_steps += frozen;
        rep.max_active_links = std::max(rep.max_active_links, active);
        const auto b = static_cast<std::size_t>(step / bucket_steps);
        if (b >= result.buckets.size()) {
          CostBucket bucket;
          bucket.t_start_s = static_cast<double>(static_cast<std::int64_t>(b) * bucket_steps) * h;
          bucket.t_end_s = bucket.t_start_s + result.bucket_s;
          result.buckets.resize(b + 1, bucket);
        }
        CostBucket& bucket = result.buckets[b];
        bucket.wall_s += seconds(profiler.total());
        add(bucket.phases, profiler);
        bucket.max_active_links = std::max(bucket.max_active_links, active);
        bucket.max_frozen_links = std::max(bucket.max_frozen_links, frozen);
        ++bucket.steps;
        if (progress && twin.steps() % kProgressEverySteps == 0) progress(r, twin.time(), result.duration_s, false);
      }
      rep.status = scenario.status();
      rep.divergence = scenario.divergence();
    } catch (const std::exception& e) {
      // A failed integration (CVODE) is a diverged state, as for `vinesim run`.
      rep.status = RunStatus::Diverged;
      rep.divergence = e.what();
    }
    rep.cpu_time_s = threadCpuSeconds() - cpu_start;
    rep.sim_time_s = twin.time();
    rep.steps = twin.steps();
    const CvodeStats cvode = twin.baseStation().stats();
    rep.cvode_steps = cvode.steps;
    rep.cvode_rhs_evals = cvode.rhs_evals;
    rep.state_hash = twin.stateHash();
    if (settings.baseline && rep.max_active_links > 0) {
      rep.baseline_links = rep.max_active_links;
      const Timed bare =
          timeBareChain(scene, twin.body().physicsWorld().settings(), rep.baseline_links, rep.steps, [&](double t) {
            if (progress) progress(r, t, result.duration_s, true);
          });
      rep.baseline_wall_time_s = bare.wall_s;
      rep.baseline_cpu_time_s = bare.cpu_s;
    }
    const bool stop = rep.status == RunStatus::Diverged;
    result.repeats.push_back(std::move(rep));
    if (stop) break;
  }
  return result;
}

}  // namespace vine::sim
