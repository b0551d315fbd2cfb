// A plain tube (no actuators) on a passive reel (scenes/robot_loader.cpp,
// model/base_station/plant.cpp): the file is read and checked at file:line,
// and the reel's steady growth speed matches the growth law balanced against
// the reel's Coulomb and viscous friction, derived by hand below.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scenes/robot.h"
#include "sim/base_station/base_station.h"
#include "../scenes/test_util.h"

namespace vine {
namespace {

namespace bs = model::base_station;
using scenes::test::sourcePath;

TEST(PlainTube, RobotFileHasNoActuatorsAndAPassiveReel) {
  const auto r = scenes::loadRobot(sourcePath("examples/plain_tube/plain_tube.yaml"));
  ASSERT_TRUE(r.ok()) << scenes::test::formatAll(r.diagnostics);
  EXPECT_EQ(r.value->body.actuator_count, 0);
  EXPECT_EQ(r.value->station.robot.actuator_count, 0);
  EXPECT_FALSE(r.value->station.motor.present);
  EXPECT_DOUBLE_EQ(r.value->station.motor.coulomb_nm, 0.004);
  EXPECT_DOUBLE_EQ(r.value->body.body_radius_m, 0.02);
  // No actuator mass: two layers of the 2 cm LDPE wall only.
  EXPECT_NEAR(model::evertedMassPerLength(r.value->body), 2.0 * 2.0 * std::numbers::pi * 0.02 * 920.0 * 0.05e-3, 1e-12);
}

TEST(PlainTube, ErrorsAreAtTheirLine) {
  scenes::test::TempDir dir;
  const std::string both = dir.write("both.yaml",
                                     "kind: robot\npreset: competition\nbase_station:\n"
                                     "  motor: {gear_ratio: 10}\n"
                                     "  reel: {inertia_kgm2: 1e-4, coulomb_nm: 0, viscous_nmspr: 0}\n");
  auto r = scenes::loadRobot(both);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].line, 5);
  EXPECT_NE(r.diagnostics[0].message.find("not both"), std::string::npos);
  const std::string count = dir.write("count.yaml", "kind: robot\npreset: competition\nactuators:\n  count: 4\n");
  r = scenes::loadRobot(count);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].line, 4);
  const std::string partial = dir.write("partial.yaml", "kind: robot\npreset: competition\nbase_station:\n  reel: {coulomb_nm: 0}\n");
  r = scenes::loadRobot(partial);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].line, 4);
  EXPECT_NE(r.diagnostics[0].message.find("inertia_kgm2"), std::string::npos);
}

// Steady growth on a free reel at a prescribed body pressure P (straight body):
//   tip:  T_tip = A/2 (P - Y - v/phi),   base: T = T_tip - f_L L   (growth law, Theta = 0)
//   reel: T r = c_C + c_v omega,  omega = 2 v / r  (2 m of tube paid out per metre grown)
//   =>    v = (A/2 (P - Y) - f_L L - c_C / r) / (A / (2 phi) + 2 c_v / r^2).
TEST(PlainTube, FreeReelGrowsAtTheSpeedItsFrictionLeaves) {
  const auto r = scenes::loadRobot(sourcePath("examples/plain_tube/plain_tube.yaml"));
  ASSERT_TRUE(r.ok());
  const bs::BaseStationParams& p = r.value->station;
  sim::BaseStationInit init;
  init.length_m = 0.1;
  sim::BaseStation station(p, init);
  const double pressure = 6e3;
  bs::Prescription pr;
  pr.pressure[0] = true;
  pr.p_start_pa[0] = pressure;
  pr.drive = bs::SpoolDrive::kFree;
  const double h = 2e-3;
  for (int k = 1; k <= 1500; ++k) {
    station.prescribe(pr);
    station.advance(k * h, sim::BodyFeedback{});
  }
  const sim::BaseStationState& s = station.state();
  EXPECT_NEAR(s.p_body_pa, pressure, 1e-6);
  const double a = std::numbers::pi * p.robot.body_radius_m * p.robot.body_radius_m;
  const double rs = s.spool_radius_m;
  const auto& g = p.growth;
  const auto& m = p.motor;
  const double v = (0.5 * a * (pressure - g.yield_pa) - g.tail_drag_npm * s.length_m - m.coulomb_nm / rs) /
                   (0.5 * a / g.fluidity_mpspa + 2.0 * m.viscous_nmspr / (rs * rs));
  ASSERT_GT(v, 0.01);
  EXPECT_NEAR(s.growth_speed_mps, v, 0.01 * v);
  // A motor voltage does nothing on a reel without a motor.
  bs::Prescription driven = pr;
  driven.drive = bs::SpoolDrive::kVoltage;
  driven.motor_u_v = 12.0;
  sim::BaseStation other(p, init);
  for (int k = 1; k <= 1500; ++k) {
    other.prescribe(driven);
    other.advance(k * h, sim::BodyFeedback{});
  }
  EXPECT_DOUBLE_EQ(other.state().length_m, s.length_m);
}

}  // namespace
}  // namespace vine
