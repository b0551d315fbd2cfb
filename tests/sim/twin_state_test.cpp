// Twin::capture / restore and the command override (sim/twin/twin_state.h,
// command_override.h): a twin restored from a capture, in itself or in a new
// twin, continues bit-identically with the live one, controller and CVODE
// included; overridden channels reach the base station in place of the
// controller's while the others stay the controller's.
#include "sim/twin/twin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "controller/config.h"
#include "model/base_station/station_params.h"
#include "model/robot_description.h"
#include "tests/sim/twin_fixture.h"
#include "sim/twin/twin_state.h"

namespace {

using vine::sim::CommandOverride;
using vine::sim::Twin;
using vine::sim::TwinConfig;

using vine::sim::testing::competitionOnFloor;

std::unique_ptr<Twin> twinOnFloor() {
  auto twin = std::make_unique<Twin>(competitionOnFloor());
  twin->body().addGroundPlane(0.0, {0.5});
  twin->body().addBox({0.05, 0.05, 0.05}, {0.6, 0.12, 0.05}, Eigen::Quaterniond::Identity(), 0.2, {0.5});
  return twin;
}

// Growing and steering, with the joystick moving: the controller's PI and the plant's modes change.
vine::controller::ControllerInput operatorAt(const Twin& twin, int k) {
  const int adc = twin.controllerConfig().adc_max_count;
  vine::controller::ControllerInput in{};
  in.r_p = adc;
  in.r_m = (k / 300) % 2 == 0 ? adc / 2 : adc;
  in.direction = -1;
  const double bend = 0.2 * std::sin(1e-3 * k);
  in.q_w = std::cos(0.5 * bend);
  in.q_x = std::sin(0.5 * bend);
  return in;
}

void run(Twin& twin, int from, int steps) {
  for (int k = from; k < from + steps; ++k) twin.step(operatorAt(twin, k));
}

TEST(TwinState, RestoredTwinContinuesBitIdentically) {
  auto live = twinOnFloor();
  run(*live, 0, 1500);
  const vine::sim::TwinState state = live->capture();
  EXPECT_EQ(state.steps, 1500);
  const std::uint64_t at_capture = live->stateHash();
  run(*live, 1500, 1500);
  const std::uint64_t live_end = live->stateHash();
  ASSERT_NE(live_end, at_capture);

  auto fresh = twinOnFloor();
  fresh->restore(state);
  EXPECT_EQ(fresh->stateHash(), at_capture);
  EXPECT_EQ(fresh->steps(), 1500);
  run(*fresh, 1500, 1500);
  EXPECT_EQ(fresh->stateHash(), live_end);
  // Beyond the hash: the controller's integrator and the plant's counters continue too.
  EXPECT_EQ(fresh->command().pi_integral_rad, live->command().pi_integral_rad);
  EXPECT_EQ(fresh->baseStation().stats().steps, live->baseStation().stats().steps);
  EXPECT_EQ(fresh->baseStation().encoderCount(), live->baseStation().encoderCount());

  live->restore(state);  // back in the same twin
  run(*live, 1500, 1500);
  EXPECT_EQ(live->stateHash(), live_end);
}

TEST(TwinState, RestoreRefusesAnotherConfiguration) {
  auto live = twinOnFloor();
  run(*live, 0, 50);
  const vine::sim::TwinState state = live->capture();
  Twin bare(competitionOnFloor());  // no dynamic box
  EXPECT_THROW(bare.restore(state), std::invalid_argument);
  TwinConfig other = competitionOnFloor();
  other.physics_step_s = 2e-3;
  other.controller.dt_s = 1e-2;
  Twin coarse(other);
  EXPECT_THROW(coarse.restore(state), std::invalid_argument);
}

TEST(TwinState, OverriddenChannelsBypassTheController) {
  auto twin = twinOnFloor();
  run(*twin, 0, 500);
  const vine::controller::ControllerOutput controller_says = twin->command();
  CommandOverride o;
  o.p_body_pa = 5000.0;
  o.p_act_pa[2] = 7000.0;
  twin->setCommandOverride(o);
  run(*twin, 500, 2000);
  const vine::controller::ControllerOutput held = twin->command();
  EXPECT_EQ(held.p_cmd_body_pa, 5000.0);
  EXPECT_EQ(held.p_cmd_act_pa[2], 7000.0);
  // The channels left alone are the controller's: full knob = 14 kPa is not 5 kPa, the motor is its PI's.
  EXPECT_GT(controller_says.p_cmd_body_pa, 10000.0);
  EXPECT_NEAR(twin->station().p_body_pa, 5000.0, 250.0);
  EXPECT_NEAR(twin->station().p_act_pa[2], 7000.0, 350.0);

  twin->setCommandOverride({});
  run(*twin, 2500, 20);
  EXPECT_EQ(twin->command().p_cmd_body_pa, controller_says.p_cmd_body_pa);
}

TEST(TwinState, OverrideValuesAreChecked) {
  CommandOverride o;
  EXPECT_TRUE(o.empty());
  EXPECT_EQ(vine::sim::validateOverride(o, 12.0), "");
  o.p_body_pa = -1.0;
  EXPECT_NE(vine::sim::validateOverride(o, 12.0), "");
  o.p_body_pa = 1000.0;
  o.motor_u_v = 12.5;
  EXPECT_NE(vine::sim::validateOverride(o, 12.0), "");
  o.motor_u_v = -12.0;
  EXPECT_EQ(vine::sim::validateOverride(o, 12.0), "");
  o.p_act_pa[1] = std::nan("");
  EXPECT_NE(vine::sim::validateOverride(o, 12.0), "");
  EXPECT_FALSE(o.empty());
}

}  // namespace
