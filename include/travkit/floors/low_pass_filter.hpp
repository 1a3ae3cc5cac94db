#pragma once
// A first-order low-pass filter that stays correct for any sample rate and
// for irregular timestamps.
#include <cmath>

#include "travkit/core/angles.hpp"

namespace travkit::floors {

/// First-order low-pass y' = (x - y) / tau with tau = 1 / (2 pi f_c). Each
/// update is the exact solution over the elapsed dt for an input held
/// constant since the previous sample: y += (1 - exp(-dt / tau)) (x - y).
/// A fixed-alpha filter (alpha = dt / tau) would change its cut-off with the
/// sample rate and overshoot after a long dt; this one does neither, so the
/// paper's 0.1 Hz holds for a 1 Hz logger, a 50 Hz phone and jittered clocks.
class LowPassFilter {
 public:
  /// `cutoff_hz` [Hz] must be finite and > 0 (checked by the owner's params).
  explicit LowPassFilter(double cutoff_hz) noexcept : time_constant_s_(1.0 / (2.0 * kPi<double> * cutoff_hz)) {}

  /// Starts over: the next update() returns its input unchanged.
  void reset() noexcept { initialised_ = false; }

  /// Starts from `value` at once, as if it had been held forever.
  void reset_to(double value) noexcept {
    output_ = value;
    initialised_ = true;
  }

  /// Filters `value` that arrived `dt_s` [s] after the previous one; the
  /// first value after construction or reset() passes through unchanged.
  /// dt_s <= 0 leaves the output where it is (the caller rejects such times).
  double update(double value, double dt_s) noexcept {
    if (!initialised_) {
      reset_to(value);
    } else if (dt_s > 0.0) {
      output_ += -std::expm1(-dt_s / time_constant_s_) * (value - output_);
    }
    return output_;
  }

  [[nodiscard]] double output() const noexcept { return output_; }
  [[nodiscard]] bool initialised() const noexcept { return initialised_; }
  [[nodiscard]] double time_constant_s() const noexcept { return time_constant_s_; }

 private:
  double time_constant_s_;
  double output_ = 0.0;
  bool initialised_ = false;
};

}  // namespace travkit::floors
