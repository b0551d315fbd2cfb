// ScenarioState: one run's whole state as a value (Scenario::capture /
// restore): the twin's (twin_state.h) plus what the scenario keeps while it
// judges the run (obstacle outcomes and gate crossings, knocked-over and
// displaced parts, stall window, e-stop timer, peaks) and the operator input
// in force. The scene itself is not part of it: restore into a scenario of
// the same scene.
//
// Units: SI. Value type.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "controller/io.h"
#include "scenes/scoring.h"
#include "scenes/teleop.h"
#include "sim/run/scenario.h"
#include "sim/twin/twin_state.h"

namespace vine::sim {

struct ScenarioPartState {  // one dynamic obstacle part
  bool knocked_over = false;
  bool displaced = false;
  // Bullet's sleep bookkeeping of the part (parts at rest fall asleep): not
  // in the body's kinematics, yet it decides whether the part moves.
  int activation_state = 0;        // Bullet's ACTIVE_TAG, ISLAND_SLEEPING, ...
  double deactivation_time_s = 0.0;  // time spent below the sleep thresholds [s]
};

struct ScenarioState {
  TwinState twin;
  controller::ControllerInput readings{};                // fed to the controller at the last step
  std::optional<scenes::OperatorState> operator_input;   // set: replaces the teleop
  std::vector<scenes::ObstacleOutcome> outcomes;         // per obstacle, scene order
  std::vector<bool> gate_was_past;                       // per obstacle: tip past its gate after the last step
  std::vector<ScenarioPartState> parts;                  // per dynamic part, scene order
  RunStatus status = RunStatus::Running;
  double max_growth_speed_mps = 0.0;
  double max_slack_m = 0.0;
  bool buckled = false;
  std::string divergence;
  double stall_window_start_s = 0.0;         // [s]
  double stall_window_start_length_m = 0.0;  // grown length at the window's start [m]
  std::int64_t estop_steps = 0;              // consecutive steps with the e-stop held [-]
};

}  // namespace vine::sim
