#pragma once
#include <cmath>

#include "travkit/core/error.hpp"

namespace travkit::floors {

/// Parameters of the elevator detector (paper 001, Sec. V-D). Input is the
/// vertical acceleration [m/s^2] with or without gravity: the detector
/// learns the resting value (gravity plus bias) itself. Elevators accelerate
/// at 0.5-1.5 m/s^2 for 1-4 s; walking shakes the vertical axis by 1-3
/// m/s^2 at ~2 Hz, which the smoothing removes and the activity test vetoes.
struct ElevatorParams {
  double smoothing_cutoff_hz = 0.3;  ///< [Hz] cut-off of the two cascaded low-passes that show the pulses, in (0, 5]
  double baseline_time_constant_s = 10.0;  ///< [s] how fast the resting value is learned between rides, in [1, 600]
  /// [Hz] activity is the RMS of the acceleration above this cut-off: it
  /// keeps the 1.5-2.5 Hz of footsteps, not the slower flanks of a car's
  /// pulse, in (0, 20].
  double activity_cutoff_hz = 1.0;
  double activity_time_constant_s = 1.0;   ///< [s] averaging time of the activity's square, in [0.1, 10]
  /// [m/s^2] RMS activity above which the user is moving, not standing in a
  /// car: walking gives 1-2, a standing user with a 0.02-0.05 sensor noise 0.05.
  double max_activity_mps2 = 0.35;
  double pulse_threshold_mps2 = 0.15;  ///< [m/s^2] smoothed |a| above this is an acceleration pulse, > 0
  double min_pulse_s = 0.8;   ///< [s] a pulse must stay above the threshold this long (sitting down is shorter)
  double max_pulse_s = 10.0;  ///< [s] a longer one is a tilt or a bias step, not a car
  double settle_s = 1.0;      ///< [s] quiet time after the deceleration pulse that ends a ride
  double max_ride_s = 240.0;  ///< [s] a candidate longer than this is dropped
  double min_ride_height_m = 1.5;  ///< [m] shorter displacements are not rides (standing up, a step)
  double pretrigger_s = 4.0;  ///< [s] acceleration kept before a pulse is seen, integrated once it is, in [1, 20]
  double max_sample_rate_hz = 1000.0;  ///< [Hz] sizes the pretrigger buffer; faster input shortens it, in [10, 10000]
  double max_gap_s = 0.5;      ///< [s] a longer silence drops any ride in progress and restarts the filters
  double stuck_after_s = 5.0;  ///< [s] an unchanged reading this long means a stuck sensor; may be +inf
  double max_abs_acceleration_mps2 = 80.0;  ///< [m/s^2] readings beyond +-this (8 g) are rejected

  // Barometric cross-check (ElevatorDetector::update_pressure). With 10 Pa
  // RMS at 10 Hz the smoothed pressure keeps ~4 Pa (0.33 m) of noise at
  // each end, ~0.5 m on the height; a one-storey ride of 3-4 m then gets
  // 1.8-2 m of tolerance, and any candidate of min_ride_height_m or more
  // with no pressure change is refused.
  double baro_smoothing_cutoff_hz = 0.5;  ///< [Hz] low-pass of the pressure compared at a ride's ends, in (0, 10]
  double baro_tolerance_m = 1.0;          ///< [m] allowed barometric minus inertial height, plus the ratio below, >= 0
  double baro_tolerance_ratio = 0.25;     ///< share of |height| added to baro_tolerance_m, in [0, 10]
  double baro_max_age_s = 3.0;            ///< [s] pressure further than this from a ride's end is not used, in (0, 60]

  /// \throw travkit::Error naming the first field out of its range.
  void validate() const {
    using detail::throw_error;
    const auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
    if (!(smoothing_cutoff_hz > 0.0 && smoothing_cutoff_hz <= 5.0))
      throw_error("ElevatorParams: smoothing_cutoff_hz = ", smoothing_cutoff_hz, " must be in (0, 5]");
    if (!in(baseline_time_constant_s, 1.0, 600.0))
      throw_error("ElevatorParams: baseline_time_constant_s = ", baseline_time_constant_s, " must be in [1, 600] s");
    if (!(activity_cutoff_hz > 0.0 && activity_cutoff_hz <= 20.0))
      throw_error("ElevatorParams: activity_cutoff_hz = ", activity_cutoff_hz, " must be in (0, 20]");
    if (!in(activity_time_constant_s, 0.1, 10.0))
      throw_error("ElevatorParams: activity_time_constant_s = ", activity_time_constant_s, " must be in [0.1, 10] s");
    if (!(max_activity_mps2 > 0.0) || !std::isfinite(max_activity_mps2))
      throw_error("ElevatorParams: max_activity_mps2 = ", max_activity_mps2, " must be finite and > 0");
    if (!(pulse_threshold_mps2 > 0.0 && pulse_threshold_mps2 < 10.0))
      throw_error("ElevatorParams: pulse_threshold_mps2 = ", pulse_threshold_mps2, " must be in (0, 10)");
    if (!(min_pulse_s > 0.0 && min_pulse_s < max_pulse_s) || !std::isfinite(max_pulse_s))
      throw_error("ElevatorParams: min_pulse_s = ", min_pulse_s, " and max_pulse_s = ", max_pulse_s,
                  " must satisfy 0 < min < max < inf");
    if (!in(settle_s, 0.0, 60.0)) throw_error("ElevatorParams: settle_s = ", settle_s, " must be in [0, 60] s");
    if (!(max_ride_s > 2.0 * min_pulse_s) || !std::isfinite(max_ride_s))
      throw_error("ElevatorParams: max_ride_s = ", max_ride_s, " must be finite and > 2 min_pulse_s");
    if (!in(min_ride_height_m, 0.0, 1000.0))
      throw_error("ElevatorParams: min_ride_height_m = ", min_ride_height_m, " must be in [0, 1000] m");
    if (!in(pretrigger_s, 1.0, 20.0))
      throw_error("ElevatorParams: pretrigger_s = ", pretrigger_s, " must be in [1, 20] s");
    if (!in(max_sample_rate_hz, 10.0, 10000.0))
      throw_error("ElevatorParams: max_sample_rate_hz = ", max_sample_rate_hz, " must be in [10, 10000] Hz");
    if (!(max_gap_s > 0.0) || !std::isfinite(max_gap_s))
      throw_error("ElevatorParams: max_gap_s = ", max_gap_s, " must be finite and > 0");
    if (!(stuck_after_s > 0.0))
      throw_error("ElevatorParams: stuck_after_s = ", stuck_after_s, " must be > 0 (+inf disables it)");
    if (!(max_abs_acceleration_mps2 > 0.0) || !std::isfinite(max_abs_acceleration_mps2))
      throw_error("ElevatorParams: max_abs_acceleration_mps2 = ", max_abs_acceleration_mps2, " must be finite and > 0");
    if (!(baro_smoothing_cutoff_hz > 0.0 && baro_smoothing_cutoff_hz <= 10.0))
      throw_error("ElevatorParams: baro_smoothing_cutoff_hz = ", baro_smoothing_cutoff_hz, " must be in (0, 10]");
    if (!(baro_tolerance_m >= 0.0) || !std::isfinite(baro_tolerance_m))
      throw_error("ElevatorParams: baro_tolerance_m = ", baro_tolerance_m, " must be finite and >= 0");
    if (!in(baro_tolerance_ratio, 0.0, 10.0))
      throw_error("ElevatorParams: baro_tolerance_ratio = ", baro_tolerance_ratio, " must be in [0, 10]");
    if (!(baro_max_age_s > 0.0 && baro_max_age_s <= 60.0))
      throw_error("ElevatorParams: baro_max_age_s = ", baro_max_age_s, " must be in (0, 60] s");
  }
};

}  // namespace travkit::floors
