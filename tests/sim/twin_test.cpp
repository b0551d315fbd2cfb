// The closed loop of controller, base station and body, stepped by Twin:
// growth on flat ground follows the plant, the body's grown length agrees
// with the plant's, runs are bit-identical, and the e-stop stops growth.
#include "sim/twin/twin.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controller/config.h"
#include "model/base_station/station_params.h"
#include "model/robot_description.h"
#include "tests/sim/twin_fixture.h"

namespace {

using vine::sim::Twin;
using vine::sim::TwinConfig;

using vine::sim::testing::competitionOnFloor;

vine::controller::ControllerInput fullGrowth(int adc) {
  vine::controller::ControllerInput in{};
  in.r_p = adc;
  in.r_m = adc / 2;
  in.direction = -1;
  in.q_w = 1.0;
  return in;
}

void runFor(Twin& twin, double seconds, const vine::controller::ControllerInput& in) {
  const long n = std::lround(seconds / twin.physicsStep());
  for (long i = 0; i < n; ++i) twin.step(in);
}

TEST(Twin, GrowsOnTheFloorAndBodyTracksPlantLength) {
  Twin twin(competitionOnFloor());
  twin.body().addGroundPlane(0.0, {0.5});
  const int adc = twin.controllerConfig().adc_max_count;
  runFor(twin, 3.0, fullGrowth(adc));
  const double plant_length = twin.station().length_m;
  const double body_length = twin.body().body().grownLength();
  // Growing at all: half slider is ~5 cm/s, so at least 5 cm in 3 s after
  // the pressure rise (a loose bound; speed tracking is tested on the plant).
  EXPECT_GT(plant_length, 0.35);
  // The body is driven by the plant's speed each step; one step of lag at
  // <= 0.1 m/s is 0.1 mm, so the two lengths agree to within 1 mm.
  EXPECT_NEAR(body_length, plant_length, 1e-3);
  // Straight growth along +x on the floor: the tip stays on the axis.
  const auto tip = twin.body().body().tipPosition();
  EXPECT_NEAR(tip.y(), 0.0, 0.01);
  EXPECT_GT(tip.x(), 0.3);
}

TEST(Twin, RepeatedRunsAreBitIdentical) {
  const auto run = [] {
    Twin twin(competitionOnFloor());
    twin.body().addGroundPlane(0.0, {0.5});
    auto in = fullGrowth(twin.controllerConfig().adc_max_count);
    runFor(twin, 0.5, in);
    in.q_w = std::cos(0.4);
    in.q_x = std::sin(0.4);  // a joystick bend: steering pressures rise
    runFor(twin, 0.5, in);
    return twin.stateHash();
  };
  const auto a = run();
  EXPECT_EQ(a, run());
}

TEST(Twin, EstopStopsGrowth) {
  Twin twin(competitionOnFloor());
  twin.body().addGroundPlane(0.0, {0.5});
  auto in = fullGrowth(twin.controllerConfig().adc_max_count);
  runFor(twin, 2.0, in);
  in.estop = true;
  runFor(twin, 3.0, in);
  const double l1 = twin.station().length_m;
  runFor(twin, 1.0, in);
  // Vented body: no pressure, no growth.
  EXPECT_LT(twin.station().p_body_pa, 0.05 * 14e3);
  EXPECT_NEAR(twin.station().length_m, l1, 1e-4);
  EXPECT_EQ(twin.command().p_cmd_body_pa, 0.0);
}

TEST(Twin, RejectsControlPeriodNotAMultipleOfTheStep) {
  auto c = competitionOnFloor();
  c.physics_step_s = 3e-3;  // 10 ms / 3 ms is not whole
  EXPECT_THROW(Twin{c}, std::invalid_argument);
}

}  // namespace
