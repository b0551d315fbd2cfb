// TwinState: the whole twin's state as a value (Twin::capture / restore):
// step counter, body and dynamic environment, base station, controller, the
// command held until the next control period, the body feedback the next
// plant step reads, and the command override in force. Restoring it into a
// twin built from the same configuration and environment continues the run
// bit-identically (same state_hash).
//
// Units: SI (see the member types). Value type.
#pragma once

#include <cstdint>

#include "controller/controller_state.h"
#include "controller/io.h"
#include "sim/base_station/base_station.h"
#include "sim/base_station/base_station_snapshot.h"
#include "sim/body/body_state.h"
#include "sim/twin/command_override.h"

namespace vine::sim {

struct TwinState {
  std::int64_t steps = 0;              // physics steps taken [-]
  double physics_step_s = 0.0;         // h of the twin it came from [s] (checked on restore)
  BodyState body;
  BaseStationSnapshot station;
  controller::ControllerState controller;
  controller::ControllerOutput command{};  // held until the next control period
  BodyFeedback feedback{};                 // sensed at the end of the last step
  CommandOverride command_override;
};

}  // namespace vine::sim
