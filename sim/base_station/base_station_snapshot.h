// BaseStationSnapshot: the base station's complete state as a value, for
// capture and restore of a run (BaseStation::capture / restore): the plant's
// continuous state and discrete mode, the inputs held over the current step,
// the time, and the integrator's counters so far. CVODE's own history (step
// size, order, Nordsieck array) is not kept: capture() restarts the live
// integrator at the captured point and restore() restarts it there too, so
// both continue through the same restart and bit-identically.
//
// Units: SI, pressures gauge [Pa] (model/base_station/plant.h). Value type.
#pragma once

#include "model/base_station/plant.h"
#include "sim/base_station/base_station.h"

namespace vine::sim {

struct BaseStationSnapshot {
  model::base_station::StateVector x{};    // plant state (plant.h StateIndex order, SI)
  double t_s = 0.0;                        // time of x [s]
  model::base_station::PlantInputs inputs;  // set-points, motor voltage, solenoid, body feedback
  model::base_station::PlantMode mode;
  CvodeStats stats;                        // integrator counters up to the capture
};

}  // namespace vine::sim
