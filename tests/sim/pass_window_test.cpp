// An obstacle is passed only where it is: the shipped RoboSoft run crosses
// the sand pit's far edge inside the pit and passes it; the same run with the
// base moved 2 m to the side crosses the same gate plane beside the pit and
// does not. The whole robot never passes it: the base stays before the gate.
#include <gtest/gtest.h>

#include "scenes/scene_loader.h"
#include "sim/run/scenario.h"

namespace {

vine::scenes::ObstacleOutcome sandPit(const std::vector<vine::scenes::Override>& overrides, double* tip_x) {
  auto loaded =
      vine::scenes::loadScene(std::string(VINESIM_SOURCE_DIR) + "/scenes/robosoft2018.yaml", overrides);
  EXPECT_TRUE(loaded.ok());
  if (!loaded.ok()) return {};
  vine::sim::ScenarioSettings settings;
  settings.duration_s = 27.0;  // the shipped run passes the pit's far edge at ~24-25 s
  vine::sim::Scenario scenario(*loaded.value, settings);
  while (scenario.step() == vine::sim::RunStatus::Running) {
  }
  *tip_x = scenario.twin().body().body().tipPosition().x();
  for (const auto& o : scenario.outcomes()) {
    if (o.name == "sand_pit") return o;
  }
  ADD_FAILURE() << "no sand_pit obstacle";
  return {};
}

TEST(PassWindow, PassedThroughThePitNotBesideIt) {
  double x_inside = 0.0;
  const vine::scenes::ObstacleOutcome inside = sandPit({}, &x_inside);
  EXPECT_TRUE(inside.passed);
  // The paper's half points: the body trails back to the base, before the pit.
  EXPECT_FALSE(inside.whole_body_passed);
  vine::scenes::Override side;
  side.path = "robot.base.position_m.1";
  side.value = "2.0";
  side.origin = {"test", 1, 1};
  side.value_origin = {"test", 1, 1};
  double x_beside = 0.0;
  EXPECT_FALSE(sandPit({side}, &x_beside).passed);
  // Both tips went past the gate plane: only the place differs.
  EXPECT_NEAR(x_beside, x_inside, 0.2);
}

}  // namespace
