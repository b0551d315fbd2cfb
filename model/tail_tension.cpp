#include "model/tail_tension.h"

#include <algorithm>
#include <cmath>

namespace vine::model {

double tailTensionAt(const TailFriction& friction, TailSlide slide, double base_tension_n, double turning_angle_rad,
                     double arc_length_m) {
  const double base = std::max(0.0, base_tension_n);
  const double capstan = std::exp(friction.capstan_mu * std::max(0.0, turning_angle_rad));
  const double drag = friction.drag_npm * std::max(0.0, arc_length_m);
  switch (slide) {
    case TailSlide::kGrowing:
      return base * capstan + drag;
    case TailSlide::kInverting:
      return std::max(0.0, base - drag) / capstan;
    case TailSlide::kHeld:
      break;
  }
  return base;
}

}  // namespace vine::model
