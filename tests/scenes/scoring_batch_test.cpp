// Scoring (the competition's half-points rule, worked by hand) and the
// regression-case and sweep file formats.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "scenes/batch.h"
#include "scenes/scene_loader.h"
#include "scenes/scoring.h"
#include "scenes/validate.h"
#include "test_util.h"

namespace vine::scenes {
namespace {

using test::formatAll;
using test::sourcePath;
using test::TempDir;

TEST(Scoring, HalfPointsRuleByHand) {
  const LoadResult<Scene> r = loadScene(sourcePath("scenes/robosoft2018.yaml"));
  ASSERT_TRUE(r.ok()) << formatAll(r.diagnostics);
  // The vine robot's run as the paper tells it: every obstacle passed, the
  // body never wholly through (it stays attached to the base), no cylinder
  // knocked over, one displaced.
  std::vector<ObstacleOutcome> run{{"sand_pit", true, false, 20.0, 0, 0},
                                   {"aperture", true, false, 45.0, 0, 0},
                                   {"stairs", true, false, 80.0, 0, 0},
                                   {"cylinders", true, false, 130.0, 0, 1}};
  // sand 10 * 0.5 = 5; aperture (10 + 10 * (1 - 0.045 / 0.05)) * 0.5 = 5.5
  // (competition preset body 5 cm across, Table 2); stairs 5; cylinders have
  // no whole-body rule: 10. Total 25.5.
  ScoreResult s = computeScore(*r.value, run);
  ASSERT_EQ(s.lines.size(), 4u);
  EXPECT_NEAR(s.lines[1].points, 5.5, 1e-12);
  EXPECT_TRUE(s.lines[0].partial);
  EXPECT_FALSE(s.lines[3].partial);
  EXPECT_NEAR(s.total, 25.5, 1e-12);
  // A robot that moves its whole body through gets full points: 10+11+10+10.
  for (auto& o : run) o.whole_body_passed = true;
  EXPECT_NEAR(computeScore(*r.value, run).total, 41.0, 1e-12);
  // Past the time limit (900 s) an obstacle scores nothing; one knocked-over
  // cylinder costs 5 of its 10 points.
  run[0].time_s = 901.0;
  run[3].knocked_over = 1;
  EXPECT_NEAR(computeScore(*r.value, run).total, 11.0 + 10.0 + 5.0, 1e-12);
}

TEST(CaseFiles, LoadAndCheckEveryCase) {
  TempDir dir;
  const std::string scene = sourcePath("scenes/robosoft2018.yaml");
  const std::string good = dir.write("cases.yaml",
                                     "kind: cases\n"
                                     "cases:\n"
                                     "  - name: shipped\n"
                                     "    scene: " + scene + "\n"
                                     "    overrides: {obstacles.aperture.side_cm: 4.0, duration_s: 200}\n"
                                     "    metrics:\n"
                                     "      - {name: grown_length_m, golden: 9.6, tolerance: 0.2}\n"
                                     "      - {name: obstacles.aperture.passed, golden: true, tolerance: 0}\n");
  const LoadResult<CaseFile> c = loadCaseFile(good);
  ASSERT_TRUE(c.ok()) << formatAll(c.diagnostics);
  ASSERT_EQ(c.value->cases.size(), 1u);
  EXPECT_EQ(c.value->cases[0].run.overrides.size(), 2u);
  EXPECT_DOUBLE_EQ(c.value->cases[0].metrics[1].golden, 1.0);
  EXPECT_EQ(validateFile(good).kind, FileKind::Cases);

  const std::string bad = dir.write("bad.yaml",
                                    "kind: cases\n"
                                    "cases:\n"
                                    "  - name: broken\n"
                                    "    scene: " + scene + "\n"
                                    "    overrides: {obstacles.aperture.side_m: -1}\n"     // 5:44
                                    "    metrics:\n"
                                    "      - {name: grown_length_m, golden: 1, tolerance: 0.1}\n");
  EXPECT_EQ(formatAll(loadCaseFile(bad).diagnostics),
            bad + ":5:44: error: obstacle 'aperture': 'side_m' must be > 0 m, got -1\n");
  const std::string bad_metric = dir.write("m.yaml",
                                           "kind: cases\ncases:\n  - name: m\n    scene: " + scene + "\n"
                                           "    metrics:\n      - {name: speed, golden: 1, tolerance: -1}\n");
  EXPECT_EQ(formatAll(loadCaseFile(bad_metric).diagnostics),
            bad_metric + ":6:16: error: case 'm' metric: unknown metric 'speed'\n" + bad_metric +
                ":6:45: error: case 'm' metric: 'tolerance' must be >= 0, got -1\n");
}

TEST(SweepFiles, GridExpandsRowMajorAndChecksEveryValue) {
  TempDir dir;
  const std::string scene = sourcePath("scenes/robosoft2018.yaml");
  const std::string path = dir.write("sweep.yaml",
                                     "kind: sweep\nname: aperture\n"
                                     "base: {scene: " + scene + ", overrides: {duration_s: 60}}\n"
                                     "grid:\n"
                                     "  obstacles.aperture.side_cm: [3.0, 4.0, 4.5]\n"
                                     "  robot.body.pressure_max_kpa: [10, 14]\n"
                                     "metrics: [obstacles.aperture.passed, buckled]\n");
  const LoadResult<SweepFile> s = loadSweepFile(path);
  ASSERT_TRUE(s.ok()) << formatAll(s.diagnostics);
  ASSERT_EQ(s.value->runs.size(), 6u);
  // Row-major: the last axis varies fastest.
  const auto& r1 = s.value->runs[1].run.overrides;
  ASSERT_EQ(r1.size(), 3u);  // base duration + two axes
  EXPECT_EQ(r1[1].value, "3.0");
  EXPECT_EQ(r1[2].value, "14");
  EXPECT_EQ(s.value->runs[5].run.overrides[1].value, "4.5");
  EXPECT_EQ(s.value->runs[5].name, "aperture/5");

  const std::string bad = dir.write("bad.yaml",
                                    "kind: sweep\nname: b\nbase: {scene: " + scene + "}\n"
                                    "grid:\n  duration_s: [10, -5]\n");  // 5:20
  EXPECT_EQ(formatAll(loadSweepFile(bad).diagnostics), bad + ":5:20: error: scene: 'duration_s' must be > 0 s, got -5\n");
  const std::string both = dir.write("both.yaml", "kind: sweep\nname: b\nbase: {scene: " + scene + "}\n");
  EXPECT_EQ(formatAll(loadSweepFile(both).diagnostics), both + ":1:1: error: sweep: give exactly one of 'grid', 'runs' or 'random'\n");
}

// Seeded random samples from continuous (and integer) ranges. The draw is
// checked against the one value the C++ standard fixes for std::mt19937_64:
// the 10000th output of a generator seeded 5489 is 9981545732273789042. Over
// [0, 2^64) the mapping u = top 53 bits / 2^53 gives exactly that output with
// its low 11 bits cleared, and the draw that takes it is pinned below.
TEST(SweepFiles, RandomRangesDrawFromTheStandardGenerator) {
  TempDir dir;
  const std::string scene = sourcePath("scenes/robosoft2018.yaml");
  const std::string path = dir.write("random.yaml",
                                     "kind: sweep\nname: mc\n"
                                     "base: {scene: " + scene + "}\n"
                                     "random:\n  count: 10000\n  seed: 5489\n  ranges:\n"
                                     "    robot.base.position_m.0: [0, 1.8446744073709552e19]\n"
                                     "    robot.base.position_m.1: [2.0, 4.0]\n"
                                     "    duration_s: [1, 3]\n");
  const LoadResult<SweepFile> s = loadSweepFile(path);
  ASSERT_TRUE(s.ok()) << formatAll(s.diagnostics);
  ASSERT_EQ(s.value->runs.size(), 10000u);
  EXPECT_EQ(s.value->runs[9999].name, "mc/9999");
  // The three axes draw in file order within a run: run k takes outputs
  // 3k+1 .. 3k+3 (1-based), so output 10000 is axis 0 of run 3333.
  const double expected = static_cast<double>((9981545732273789042ULL >> 11) << 11);
  EXPECT_EQ(std::stod(s.value->runs[3333].run.overrides[0].value), expected);
  double sum = 0.0;
  std::set<std::string> ints;
  for (const SweepRun& r : s.value->runs) {
    const double y = std::stod(r.run.overrides[1].value);
    EXPECT_GE(y, 2.0);
    EXPECT_LT(y, 4.0);
    sum += y;
    ints.insert(r.run.overrides[2].value);
  }
  // Mean of U(2, 4) over 10000 draws: 3, standard error 0.577 / 100 = 0.006; 5 sigma.
  EXPECT_NEAR(sum / 10000.0, 3.0, 0.03);
  // Integer ends give integers, both ends included.
  EXPECT_EQ(ints, (std::set<std::string>{"1", "2", "3"}));

  const std::string bad = dir.write("badr.yaml",
                                    "kind: sweep\nname: b\nbase: {scene: " + scene + "}\n"
                                    "random: {count: 2, seed: 1, ranges: {duration_s: [5, 5]}}\n");
  EXPECT_EQ(formatAll(loadSweepFile(bad).diagnostics), bad + ":4:50: error: sweep random: 'duration_s' needs lo < hi\n");
}

// A sweep is bounded before anything is expanded: 10 values on each of 7
// axes would be 10^7 runs; and an integer range must stay where doubles
// hold every integer (beyond 2^53 the draw could not be converted exactly,
// beyond 2^63 not at all).
TEST(SweepFiles, SizeAndIntegerRangesAreBounded) {
  TempDir dir;
  const std::string scene = sourcePath("scenes/robosoft2018.yaml");
  std::string grid = "kind: sweep\nname: big\nbase: {scene: " + scene + "}\ngrid:\n";  // grid's first key: 5:3
  for (int a = 0; a < 7; ++a) grid += "  axis" + std::to_string(a) + ": [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]\n";
  const std::string big = dir.write("big.yaml", grid);
  EXPECT_EQ(formatAll(loadSweepFile(big).diagnostics),
            big + ":5:3: error: sweep grid: its axes make 1e+07 runs, more than the limit of 1e+06\n");
  const std::string wide = dir.write("wide.yaml",
                                     "kind: sweep\nname: w\nbase: {scene: " + scene + "}\n"
                                     "random: {count: 2, seed: 1, ranges: {obstacles.cylinders.rows: [1, 10000000000000000000]}}\n");
  EXPECT_EQ(formatAll(loadSweepFile(wide).diagnostics),
            wide + ":4:64: error: sweep random: 'obstacles.cylinders.rows' is an integer range; its ends must be "
                   "within +-2^53\n");
}

}  // namespace
}  // namespace vine::scenes
