// `vinesim bench` measurements (sim/run/bench_run.h, sim/run/bench_report.h):
//  * the phases measured around each part of a step add up to the step measured around the whole of it;
//  * every timed phase is reached (a hook that never fires would read 0), children fit inside their parent;
//  * handing the profiler down does not change the run: the state hash is the plain Scenario's;
//  * --compare gives the ratios of two fixed report files (tests/sim/data/bench_{a,b}.json), checked
//    against the ratios worked out by hand from the numbers in those files.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "scenes/scene_loader.h"
#include "sim/run/bench_report.h"
#include "sim/run/bench_run.h"
#include "sim/run/scenario.h"

namespace {

using vine::sim::Phase;

const std::string kCourse = std::string(VINESIM_SOURCE_DIR) + "/scenes/robosoft2018.yaml";
const std::string kData = std::string(VINESIM_SOURCE_DIR) + "/tests/sim/data/";

vine::scenes::Scene course() {
  auto loaded = vine::scenes::loadScene(kCourse);
  EXPECT_TRUE(loaded.ok());
  return std::move(*loaded.value);
}

// 2 s of the course: growth starts and links are spawned, the body lies on the floor.
vine::sim::BenchResult benchCourse(bool profile, int repeats) {
  vine::sim::BenchSettings settings;
  settings.duration_s = 2.0;
  settings.repeats = repeats;
  settings.profile = profile;
  settings.baseline = false;
  return vine::sim::runBench(course(), settings);
}

TEST(Bench, PhasesAddUpToTheMeasuredStep) {
  const vine::sim::BenchResult result = benchCourse(true, 1);
  ASSERT_EQ(result.repeats.size(), 1U);
  EXPECT_EQ(result.repeats[0].steps, 2000);
  const vine::sim::BenchSummary s = vine::sim::summarize(result);
  ASSERT_GT(s.step_s, 0.0);
  EXPECT_NEAR(s.phases_sum_s / s.step_s, 1.0, 0.05) << "sum " << s.phases_sum_s << " s, step " << s.step_s << " s";
  std::map<std::string, double> per_step;
  for (const auto& row : s.phases) per_step[row.key] = row.per_step_s;
  // Every measured phase fired (logging: 1 step in 10 at 100 Hz; the controller: 1 in 10).
  for (std::size_t p = 0; p < vine::sim::kPhaseCount; ++p) {
    const char* key = vine::sim::phaseKey(static_cast<Phase>(p));
    EXPECT_GT(per_step[key], 0.0) << key;
  }
  // A parent holds its children: the remainders are not negative beyond the clock's resolution.
  for (const auto& row : s.phases) {
    if (row.remainder) {
      EXPECT_GT(row.per_step_s, -0.01 * per_step[row.parent]) << row.key;
    }
  }
  EXPECT_GT(s.cvode_steps_per_step, 0.0);
  EXPECT_GE(s.cvode_rhs_evals_per_step, s.cvode_steps_per_step);
}

TEST(Bench, ProfilerDoesNotChangeTheRun) {
  vine::scenes::Scene scene = course();
  vine::sim::ScenarioSettings settings;
  settings.duration_s = 2.0;
  vine::sim::Scenario plain(scene, settings);
  while (plain.step() == vine::sim::RunStatus::Running) {
  }
  const std::uint64_t plain_hash = plain.twin().stateHash();

  const vine::sim::BenchResult on = benchCourse(true, 2);
  const vine::sim::BenchResult off = benchCourse(false, 1);
  ASSERT_EQ(on.repeats.size(), 2U);
  EXPECT_EQ(on.repeats[0].state_hash, plain_hash);
  EXPECT_EQ(on.repeats[1].state_hash, plain_hash);
  EXPECT_EQ(off.repeats[0].state_hash, plain_hash);
  EXPECT_TRUE(vine::sim::summarize(on).state_hash_consistent);
  // The profiled run was really profiled, the other not.
  EXPECT_GT(on.repeats[0].phases.measured_s[vine::sim::index(Phase::kChainSolve)], 0.0);
  EXPECT_EQ(off.repeats[0].phases.measured_s[vine::sim::index(Phase::kChainSolve)], 0.0);
}

TEST(Bench, BaselineIsTheLargestActiveChainSteppedAsOften) {
  vine::sim::BenchSettings settings;
  settings.duration_s = 0.5;
  const vine::sim::BenchResult r = vine::sim::runBench(course(), settings);
  ASSERT_EQ(r.repeats.size(), 1U);
  EXPECT_GT(r.repeats[0].max_active_links, 0);
  EXPECT_EQ(r.repeats[0].baseline_links, r.repeats[0].max_active_links);
  EXPECT_GT(r.repeats[0].baseline_wall_time_s, 0.0);
  const vine::sim::BenchSummary s = vine::sim::summarize(r);
  EXPECT_EQ(s.baseline_steps, 500);
  EXPECT_GT(s.body_over_bare_chain.median, 0.0);
}

const vine::sim::CompareRow* find(const vine::sim::BenchComparison& c, const std::string& metric) {
  for (const auto& r : c.rows) {
    if (r.metric == metric) return &r;
  }
  return nullptr;
}

TEST(BenchCompare, RatiosOfTwoFixedReports) {
  const auto c = vine::sim::compareBenchReports(kData + "bench_a.json", kData + "bench_b.json");
  ASSERT_TRUE(c.ok()) << (c.diagnostics.empty() ? "" : c.diagnostics[0].message);
  // Rates: B / A, and B faster when > 1. A's median real-time factor 2.0, B's 2.5.
  const auto* rtf = find(*c.value, "real-time factor (median)");
  ASSERT_NE(rtf, nullptr);
  EXPECT_DOUBLE_EQ(rtf->ratio, 1.25);
  EXPECT_DOUBLE_EQ(rtf->speedup, 1.25);
  // Times: the step 500 us in A, 400 us in B: ratio 0.8, speed-up 1.25.
  const auto* step = find(*c.value, "step [s]");
  ASSERT_NE(step, nullptr);
  EXPECT_NEAR(step->ratio, 0.8, 1e-12);
  EXPECT_NEAR(step->speedup, 1.25, 1e-12);
  // A phase by key, whatever its place in the list: the solver 300 us in A, 200 us in B.
  const auto* solver = find(*c.value, "  solver [s/step]");
  ASSERT_NE(solver, nullptr);
  EXPECT_NEAR(solver->ratio, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(solver->speedup, 1.5, 1e-12);
  // A phase only A has (B was made without logging) gives no row.
  EXPECT_EQ(find(*c.value, "logging [s/step]"), nullptr);
  // The same-run ratio: body / bare chain 1.2 in A, 0.9 in B.
  const auto* body = find(*c.value, "body / bare chain (median)");
  ASSERT_NE(body, nullptr);
  EXPECT_NEAR(body->ratio, 0.75, 1e-12);
  EXPECT_NEAR(body->speedup, 4.0 / 3.0, 1e-12);
  // The two files differ in their state hash (B is another run), not in their machine.
  bool hash_note = false;
  for (const auto& n : c.value->notes) {
    hash_note = hash_note || n.find("state_hash") != std::string::npos;
    EXPECT_EQ(n.find("different machines"), std::string::npos) << n;
  }
  EXPECT_TRUE(hash_note);
}

TEST(BenchCompare, BadFilesAreDiagnosedWithTheirPlace) {
  const auto not_json = vine::sim::compareBenchReports(kData + "bench_a.json", kData + "bench_not_json.json");
  ASSERT_FALSE(not_json.ok());
  ASSERT_EQ(not_json.diagnostics.size(), 1U);
  EXPECT_EQ(not_json.diagnostics[0].line, 3);
  const auto not_report = vine::sim::compareBenchReports(kData + "bench_a.json", kCourse);
  ASSERT_FALSE(not_report.ok());
  EXPECT_NE(not_report.diagnostics[0].message.find("not JSON"), std::string::npos);
}

}  // namespace
