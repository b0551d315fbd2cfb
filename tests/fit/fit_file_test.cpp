// The fit file (scenes/fit_file.h): a good file compiles with its starts
// read from the robot file; each bad input is reported at its line, before
// any run, with nothing else done.
#include <gtest/gtest.h>

#include "scenes/fit_file.h"
#include "../scenes/test_util.h"

namespace vine::scenes {
namespace {

using test::sourcePath;

struct FitFixture {
  test::TempDir dir;
  std::string log;
  FitFixture() {
    log = dir.write("log.csv", "t_s,p_body_kpa,length_m\n0,5,0.1\n0.5,5,0.12\n1.0,5,0.15\n");
  }
  std::string fit(const std::string& params, const std::string& logs = "  - {file: log.csv, observe: length}\n") {
    return dir.write("fit.yaml", "kind: fit\nscene: " + sourcePath("examples/plain_tube/floor.yaml") +
                                     "\nrobot: " + sourcePath("examples/plain_tube/plain_tube.yaml") +
                                     "\nparameters:\n" + params + "logs:\n" + logs);
  }
};

TEST(FitFile, StartsComeFromTheRobotFile) {
  FitFixture f;
  const auto r = loadFitFile(f.fit("  - {path: base_station.growth.yield_kpa, min: 0.5, max: 8}\n"
                                   "  - {path: base_station.reel.coulomb_nm, min: 0, max: 0.1, start: 0.01,"
                                   " prior: {mean: 0.004, sigma: 0.002}}\n"));
  ASSERT_TRUE(r.ok()) << test::formatAll(r.diagnostics);
  ASSERT_EQ(r.value->parameters.size(), 2u);
  EXPECT_DOUBLE_EQ(r.value->parameters[0].start, 2.0);  // plain_tube.yaml: yield_kpa: 2.0
  EXPECT_DOUBLE_EQ(r.value->parameters[1].start, 0.01);
  ASSERT_TRUE(r.value->parameters[1].prior);
  EXPECT_DOUBLE_EQ(r.value->parameters[1].prior->sigma, 0.002);
  ASSERT_EQ(r.value->logs.size(), 1u);
  EXPECT_EQ(r.value->logs[0].name, "log");
  EXPECT_EQ(r.value->logs[0].log.t_s.size(), 3u);
}

TEST(FitFile, AnUnknownParameterPathIsReportedAtItsLine) {
  FitFixture f;
  const auto r = loadFitFile(f.fit("  - {path: base_station.growth.yield_kpa, min: 0.5, max: 8}\n"
                                   "  - {path: base_station.growth.no_such_npm, min: 0, max: 1, start: 0.5}\n"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].line, 6) << test::formatAll(r.diagnostics);
  EXPECT_NE(r.diagnostics[0].message.find("no_such_npm"), std::string::npos) << test::formatAll(r.diagnostics);
}

TEST(FitFile, BoundsThatExcludeTheStartAreAnError) {
  FitFixture f;
  const auto r = loadFitFile(f.fit("  - {path: base_station.growth.yield_kpa, min: 3, max: 8}\n"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].line, 5);
  EXPECT_NE(r.diagnostics[0].message.find("outside the bounds [3, 8]"), std::string::npos)
      << test::formatAll(r.diagnostics);
}

TEST(FitFile, ALogMustHoldTheChannelItIsMatchedOn) {
  FitFixture f;
  const auto r = loadFitFile(f.fit("  - {path: base_station.growth.yield_kpa, min: 0.5, max: 8}\n",
                                   "  - {file: log.csv, observe: tip}\n"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].line, 7);
  EXPECT_NE(r.diagnostics[0].message.find("tip_x, tip_y and tip_z"), std::string::npos);
}

TEST(FitFile, BadLogDataIsReportedInTheLog) {
  FitFixture f;
  f.dir.write("log.csv", "t_s,p_body_kpa,length_m\n0,5,0.1\n0.5,,0.12\n");
  const auto r = loadFitFile(f.fit("  - {path: base_station.growth.yield_kpa, min: 0.5, max: 8}\n"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(formatDiagnostic(r.diagnostics[0]),
            f.log + ":3:5: error: empty cell (every row gives every column)");
}

}  // namespace
}  // namespace vine::scenes
