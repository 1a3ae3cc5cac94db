#pragma once
// The barometer's side of the elevator detector's cross-check: a lightly
// smoothed pressure that knows how fresh it is, and the verdict on a ride.
// The accelerometer alone sees any vertical push of the right shape (a
// phone lifted and put down slowly) and cannot tell it from a ride; a real
// ride also moves the pressure. Integrating the barometric vertical
// velocity over the ride is the hypsometric height between the smoothed
// pressures at its two ends, so that is what is compared.
#include <cmath>
#include <limits>

#include "travkit/floors/elevator_params.hpp"
#include "travkit/floors/low_pass_filter.hpp"
#include "travkit/floors/pressure_altitude.hpp"
#include "travkit/floors/sample_guard.hpp"

namespace travkit::floors {

class RideBarometer {
 public:
  /// Uses the baro_* fields of `params` (validated by the owner).
  explicit RideBarometer(const ElevatorParams& params) noexcept
      : guard_(params.baro_max_age_s, std::numeric_limits<double>::infinity(), kMinPressurePa, kMaxPressurePa),
        filter_(params.baro_smoothing_cutoff_hz), max_age_s_(params.baro_max_age_s),
        tolerance_m_(params.baro_tolerance_m), tolerance_ratio_(params.baro_tolerance_ratio) {}

  void reset() noexcept {
    guard_.reset();
    filter_.reset();
    last_t_s_ = 0.0;
  }

  /// One sample, `t_s` [s], `pressure_pa` [Pa]; bad ones are rejected as
  /// SampleGuard does, and a silence longer than baro_max_age_s restarts the smoothing.
  SampleStatus update(double t_s, double pressure_pa) noexcept {
    double dt = 0.0;
    const SampleStatus status = guard_.check(t_s, pressure_pa, dt);
    if (!is_accepted(status)) return status;
    if (status == SampleStatus::kAcceptedAfterGap) filter_.reset();
    filter_.update(pressure_pa, dt);
    last_t_s_ = t_s;
    return status;
  }

  /// [Pa] the smoothed pressure if a sample came within baro_max_age_s of
  /// `t_s`, else NaN. Either side counts, so a log fed all at once before
  /// the accelerometer is never fresh and checks nothing.
  [[nodiscard]] double fresh_pa(double t_s) const noexcept {
    const bool fresh = filter_.initialised() && std::abs(t_s - last_t_s_) <= max_age_s_;
    return fresh ? filter_.output() : std::nan("");
  }

  /// Whether the barometric height `barometric_m` [m] and the inertial
  /// `inertial_m` [m] agree within baro_tolerance_m + baro_tolerance_ratio * |inertial_m|.
  [[nodiscard]] bool agrees(double barometric_m, double inertial_m) const noexcept {
    return std::abs(barometric_m - inertial_m) <= tolerance_m_ + tolerance_ratio_ * std::abs(inertial_m);
  }

 private:
  // Plausible readings: 9 km altitude to a deep mine; anything else is a broken sensor.
  static constexpr double kMinPressurePa = 30000.0, kMaxPressurePa = 110000.0;

  SampleGuard guard_;
  LowPassFilter filter_;
  double max_age_s_, tolerance_m_, tolerance_ratio_;
  double last_t_s_ = 0.0;
};

}  // namespace travkit::floors
