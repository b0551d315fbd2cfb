// ControllerState: what a VineController carries from one control period to
// the next, as a plain value, so that a run can be captured and restored
// bit-identically: the encoder estimator's reference count and the PI
// integrator. Everything else the controller computes is a function of the
// period's readings and its configuration.
//
// Units: counts [count], integral of the speed error [rad]. Value type.
#pragma once

#include <cstdint>

namespace vine::controller {

struct ControllerState {
  std::int64_t encoder_previous_count = 0;  // count read at the previous period [count]
  bool encoder_has_previous = false;        // false: the next reading only sets the reference
  double pi_integral_rad = 0.0;             // PI integrator of the speed error [rad]
};

}  // namespace vine::controller
