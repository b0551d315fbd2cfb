// measured_inputs: what a measured-input log (scenes/measured_log.h)
// prescribes to the plant over one physics step, for `vinesim run --inputs`.
//
// Interpolation: each channel is interpolated linearly on the log's own
// timestamps (uneven sampling, a rig's jitter, is followed as logged; no
// filtering), evaluated at the step's two ends; a pressure then ramps
// linearly across the step (its slope is the plant's input), the motor
// voltage and the spool speed hold their value at the step's middle. Before
// the log's first row its first values hold, after its last row its last.
// Channels: body pressure always, each actuator pressure the log gives, and
// the spool: the log's motor voltage, or its spool speed, or, when it gives
// neither, a free reel (no drive torque). Pure function of the log.
#pragma once

#include <optional>
#include <string>

#include "model/base_station/plant.h"
#include "scenes/measured_log.h"

namespace vine::sim {

// The prescription for the step from t0_s to t1_s (> t0_s) [s].
model::base_station::Prescription measuredPrescription(const scenes::MeasuredLog& log, double t0_s, double t1_s);

// A value of the log the robot's base station cannot be given: the row's
// line, the column's header column, and what is wrong.
struct MeasuredLogProblem {
  int line = 0;
  int col = 0;
  std::string message;
};
// Nothing if every channel and value can be given to the robot: no
// pressure for an actuator it does not have (actuator_count), motor voltage
// within +/- supply_v.
std::optional<MeasuredLogProblem> checkMeasuredLog(const scenes::MeasuredLog& log, double supply_v,
                                                   int actuator_count);

}  // namespace vine::sim
