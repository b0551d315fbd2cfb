// The competition robot on flat ground, as the twin tests build it: coarse
// links and a pre-grown 0.3 m body so that short runs stay fast.
#pragma once

#include "controller/config.h"
#include "model/base_station/station_params.h"
#include "model/robot_description.h"
#include "sim/twin/twin.h"

namespace vine::sim::testing {

inline TwinConfig competitionOnFloor() {
  TwinConfig c;
  c.body.robot = vine::model::competitionRobot();
  c.body.robot.link_length_m = 0.05;  // short runs: coarse links keep the test fast
  c.body.initial_length_m = 0.3;
  c.body.base_position_m = {0.0, 0.0, c.body.robot.body_radius_m};
  c.controller = vine::controller::competitionConfig();
  c.station = vine::model::base_station::competitionStation();
  c.physics_step_s = 1e-3;
  return c;
}

}  // namespace vine::sim::testing
