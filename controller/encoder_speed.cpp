#include "controller/encoder_speed.h"

#include <numbers>

namespace vine::controller {

EncoderSpeedEstimator::EncoderSpeedEstimator(int counts_per_rev, double dt_s)
    : rad_per_count_per_period_(2.0 * std::numbers::pi / (static_cast<double>(counts_per_rev) * dt_s)) {}

double EncoderSpeedEstimator::update(std::int64_t count) {
  const bool had_previous = has_previous_;
  const std::int64_t delta = count - previous_count_;
  previous_count_ = count;
  has_previous_ = true;
  if (!had_previous) return 0.0;
  return rad_per_count_per_period_ * static_cast<double>(delta);
}

void EncoderSpeedEstimator::restore(std::int64_t previous_count, bool has_previous) {
  previous_count_ = previous_count;
  has_previous_ = has_previous;
}

void EncoderSpeedEstimator::reset() {
  previous_count_ = 0;
  has_previous_ = false;
}

}  // namespace vine::controller
