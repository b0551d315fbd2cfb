#include "model/squeeze.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vine::model {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

SquareSection squareSection(double radius_m, double side_m) {
  SquareSection s;
  const double perimeter = 2.0 * kPi * radius_m;
  if (side_m >= 2.0 * radius_m) {
    s.corner_radius_m = radius_m;
    s.area_m2 = kPi * radius_m * radius_m;
    return s;
  }
  const double r = (4.0 * side_m - perimeter) / (8.0 - 2.0 * kPi);
  s.fits_without_folds = r >= 0.0;
  s.corner_radius_m = std::max(0.0, r);
  s.contact_width_m = side_m - 2.0 * s.corner_radius_m;
  s.area_m2 = side_m * side_m - (4.0 - kPi) * s.corner_radius_m * s.corner_radius_m;
  return s;
}

double minimumSquareSide(double radius_m) { return 0.5 * kPi * radius_m; }

double maximumIndentation(double radius_m) { return radius_m * (1.0 - 0.25 * kPi); }

double sideForcePerLength(double pressure_pa, double radius_m, double indentation_m) {
  const double side = 2.0 * (radius_m - std::clamp(indentation_m, 0.0, maximumIndentation(radius_m)));
  return pressure_pa * squareSection(radius_m, side).contact_width_m;
}

double squeezeStiffnessPerLength(double pressure_pa, double radius_m) {
  return pressure_pa * minimumSquareSide(radius_m) / maximumIndentation(radius_m);
}

double linkContactStiffness(double pressure_pa, double radius_m, double link_length_m) {
  return squeezeStiffnessPerLength(pressure_pa, radius_m) * link_length_m;
}

double tipEndContactStiffness(double pressure_pa, double radius_m) {
  return squeezeStiffnessPerLength(pressure_pa, radius_m) * radius_m;
}

double tipEntryResistance(double stiffness_npm, double radius_m, double side_m) {
  const double c = 0.5 * side_m;
  if (c >= radius_m) return 0.0;
  auto reaction = [&](double u) {
    const double d = std::hypot(u, c);
    return 4.0 * stiffness_npm * (radius_m - d) * u / d;
  };
  // The reaction is 0 at u = 0 (the edge presses radially on the equator) and at u = sqrt(R^2 - c^2) (first
  // touch), positive and single-peaked between: golden-section search for the peak.
  double lo = 0.0;
  double hi = std::sqrt(radius_m * radius_m - c * c);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 200; ++i) {
    const double u1 = hi - g * (hi - lo);
    const double u2 = lo + g * (hi - lo);
    if (reaction(u1) < reaction(u2)) {
      lo = u1;
    } else {
      hi = u2;
    }
  }
  return reaction(0.5 * (lo + hi));
}

double smallestPassableSide(double stiffness_npm, double radius_m, double thrust_n) {
  double lo = 0.0;              // impassable unless the thrust beats even a closed hole
  double hi = 2.0 * radius_m;  // always passable
  if (tipEntryResistance(stiffness_npm, radius_m, lo) < thrust_n) return lo;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (tipEntryResistance(stiffness_npm, radius_m, mid) < thrust_n) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

}  // namespace vine::model
