// Motor speed estimate from encoder counts, the way the Arduino firmware
// would: the count difference over one control period,
//     omega = 2 pi (n_k - n_{k-1}) / (counts_per_rev dt).
// It is the mean speed over the last period (half a period of delay) and is
// quantised to 2 pi / (counts_per_rev dt).
//
// Units: counts [count], dt [s], omega [rad/s] of the spool, positive =
// retraction (counts increase while winding in). Value type; no allocation.
// The first reading after construction or reset() only sets the reference
// and reports omega = 0, as firmware without a previous sample must.
#pragma once

#include <cstdint>

namespace vine::controller {

class EncoderSpeedEstimator {
 public:
  EncoderSpeedEstimator(int counts_per_rev, double dt_s);

  // Feed the counter value read this period; returns the speed estimate.
  double update(std::int64_t count);
  void reset();
  // The reference the next update() differences against (capture/restore).
  std::int64_t previousCount() const { return previous_count_; }
  bool hasPrevious() const { return has_previous_; }
  void restore(std::int64_t previous_count, bool has_previous);

 private:
  double rad_per_count_per_period_;  // 2 pi / (counts_per_rev dt) [rad/s per count]
  std::int64_t previous_count_ = 0;
  bool has_previous_ = false;
};

}  // namespace vine::controller
