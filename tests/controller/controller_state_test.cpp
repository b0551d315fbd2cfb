// VineController::state / restore (controller/controller_state.h): a
// controller restored from another's state gives the same outputs, bit for
// bit, as the original; one that is not restored does not (the encoder's
// reference and the PI integrator are real state).
#include <gtest/gtest.h>

#include <vector>

#include "controller/config.h"
#include "controller/controller.h"

namespace {

using vine::controller::ControllerInput;
using vine::controller::ControllerOutput;
using vine::controller::VineController;

ControllerInput growing(std::int64_t encoder_count) {
  ControllerInput in{};
  in.r_p = 900;
  in.r_m = 700;
  in.direction = -1;
  in.q_w = 1.0;
  in.encoder_count = encoder_count;
  return in;
}

// The spool paying out at 10.5 rad/s, faster than the slider asks (the body outruns it) but within what
// the supply can brake: the PI brakes and integrates.
std::vector<ControllerOutput> drive(VineController& c, int from, int periods) {
  std::vector<ControllerOutput> out;
  for (int k = from; k < from + periods; ++k) out.push_back(c.update(growing(-10 * k)));
  return out;
}

TEST(ControllerState, RestoredControllerGivesTheSameOutputs) {
  const auto config = vine::controller::competitionConfig();
  VineController live(config);
  drive(live, 0, 40);
  const vine::controller::ControllerState state = live.state();
  EXPECT_TRUE(state.encoder_has_previous);
  EXPECT_EQ(state.encoder_previous_count, -10 * 39);
  EXPECT_NE(state.pi_integral_rad, 0.0);
  const auto expected = drive(live, 40, 20);

  VineController restored(config);
  restored.restore(state);
  const auto got = drive(restored, 40, 20);
  VineController fresh(config);
  const auto unrestored = drive(fresh, 40, 20);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(got[i].motor_u_v, expected[i].motor_u_v) << i;
    EXPECT_EQ(got[i].omega_est_radps, expected[i].omega_est_radps) << i;
    EXPECT_EQ(got[i].pi_integral_rad, expected[i].pi_integral_rad) << i;
  }
  // Without the state: no encoder reference (omega 0 at first) and an empty integrator.
  EXPECT_EQ(unrestored.front().omega_est_radps, 0.0);
  EXPECT_NE(unrestored.front().omega_est_radps, expected.front().omega_est_radps);
  EXPECT_NE(unrestored.back().pi_integral_rad, expected.back().pi_integral_rad);
}

}  // namespace
