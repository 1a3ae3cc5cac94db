#pragma once
#include <cmath>
#include <cstddef>

#include "travkit/core/error.hpp"
#include "travkit/floors/pressure_altitude.hpp"

namespace travkit::floors {

/// Parameters of the barometric floor estimator (paper 001, Sec. V-C,
/// Algorithm 1). Defaults come from physics, not from one data set:
/// pressure drops by ~11.8 Pa per metre indoors, storeys are 3-4 m (35-47
/// Pa), people climb stairs at 0.15-0.35 m/s of height, and common
/// barometers have 1-10 Pa RMS noise at 1-50 Hz.
struct FloorEstimatorParams {
  // Algorithm 1 as published.
  double low_pass_cutoff_hz = 0.1;  ///< LPF cut-off [Hz] (paper: 0.1 Hz), in (0, 10]
  double window_s = 10.0;           ///< p_hist length [s] by time, not count (paper: 10 s), in [1, 120]
  /// thresh1 [Pa^2]: window variance above which the user is on stairs,
  /// over and above noise_margin times the noise variance left after the
  /// LPF. A 10 s window over a climb at v m/s holds a ramp of 118 v Pa, of
  /// variance (118 v)^2 / 12: 26 Pa^2 at 0.15 m/s, 145 Pa^2 at 0.35 m/s.
  double stairs_variance_pa2 = 10.0;
  /// [Pa^2] the stairs end when the variance falls below this (plus the same
  /// noise term). Hysteresis: a window near thresh1 cannot flip the state
  /// back and forth. In (0, stairs_variance_pa2].
  double floor_variance_pa2 = 5.0;
  /// [s] the variance must stay below floor_variance_pa2 this long before
  /// the stairs end: with 10 Pa of noise one flight of a two-storey climb
  /// can look flat for a second. In [0, window_s].
  double floor_hold_s = 3.0;
  /// [s] after arriving on a floor the stairs cannot start again for this
  /// long: the window still holds the end of the climb and its variance
  /// hovers near the thresholds. In [0, window_s].
  double min_floor_dwell_s = 5.0;
  /// Both thresholds are raised by this many times the variance the sensor
  /// noise keeps after the LPF (measured, see noise_time_constant_s): 10 Pa
  /// RMS at 10 Hz keeps ~3 Pa^2, at 1 Hz ~30 Pa^2, so one default serves
  /// both. The windowed variance of pure noise stays below ~4 times that over
  /// hours. In [0, 100].
  double noise_margin = 3.0;
  /// [s] time constant of the noise estimate (half the mean squared
  /// difference of consecutive raw samples, off the stairs), in [1, 3600].
  double noise_time_constant_s = 60.0;
  /// thresh2: Mahalanobis distance beyond which the floor reached is new.
  /// With min_floor_sigma_pa it sets the match radius, 3 * 6 = 18 Pa (1.5 m):
  /// half the smallest storey height.
  double new_floor_mahalanobis = 3.0;

  // The floors' Gaussians.
  /// [Pa] lower bound on a floor's sigma: a floor's own spread is only the
  /// filtered noise (~1 Pa), far tighter than how well a 10 s mean after a
  /// climb and a drift correction repeat. 6 Pa is half a metre.
  double min_floor_sigma_pa = 6.0;
  /// [s] a new floor's mean is the average of its first this many steady
  /// seconds; after that it is fixed and the drift absorbs every slow change.
  double floor_learning_s = 30.0;
  std::size_t max_floors = 64;  ///< floors kept; once full the nearest floor is reported, in [1, 4096]

  // Weather drift (see docs/floors.md).
  /// [s] time constant of the drift offset, learned while steady on a known
  /// floor: long against noise and a user sitting down, short against
  /// weather (1 hPa/h moves 1.7 Pa in 60 s), in [1, 3600].
  double drift_time_constant_s = 60.0;
  /// [Pa/s] the fastest drift assumed (2 hPa/h, a passing front): a floor
  /// match after t seconds without a drift fix widens sigma by rate * t.
  double max_drift_rate_pa_per_s = 200.0 / 3600.0;

  // Heights and input checks.
  double temperature_k = kIndoorTemperatureK;  ///< air column for the hypsometric heights [K], in [200, 350]
  double max_history_rate_hz = 20.0;  ///< p_hist stores at most this many samples per second [Hz], in [1, 1000]
  double max_gap_s = 5.0;      ///< [s] a longer silence restarts the filter and window, in (0, inf)
  double stuck_after_s = 60.0; ///< [s] an unchanged raw value this long means a stuck sensor; may be +inf
  double min_pressure_pa = 30000.0;   ///< [Pa] lower bound of a plausible reading (9 km altitude)
  double max_pressure_pa = 110000.0;  ///< [Pa] upper bound of a plausible reading

  /// p_hist entries needed for window_s at max_history_rate_hz.
  [[nodiscard]] std::size_t window_capacity() const noexcept {
    return static_cast<std::size_t>(std::ceil(window_s * max_history_rate_hz)) + 2;
  }

  /// \throw travkit::Error naming the first field out of its range.
  void validate() const {
    using detail::throw_error;
    const auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
    if (!(low_pass_cutoff_hz > 0.0 && low_pass_cutoff_hz <= 10.0))
      throw_error("FloorEstimatorParams: low_pass_cutoff_hz = ", low_pass_cutoff_hz, " must be in (0, 10]");
    if (!in(window_s, 1.0, 120.0))
      throw_error("FloorEstimatorParams: window_s = ", window_s, " must be in [1, 120] s");
    if (!(stairs_variance_pa2 > 0.0) || !std::isfinite(stairs_variance_pa2))
      throw_error("FloorEstimatorParams: stairs_variance_pa2 = ", stairs_variance_pa2, " must be finite and > 0");
    if (!(floor_variance_pa2 > 0.0 && floor_variance_pa2 <= stairs_variance_pa2))
      throw_error("FloorEstimatorParams: floor_variance_pa2 = ", floor_variance_pa2,
                  " must be in (0, stairs_variance_pa2 = ", stairs_variance_pa2, "]");
    if (!in(floor_hold_s, 0.0, window_s))
      throw_error("FloorEstimatorParams: floor_hold_s = ", floor_hold_s, " must be in [0, window_s = ", window_s, "]");
    if (!in(min_floor_dwell_s, 0.0, window_s))
      throw_error("FloorEstimatorParams: min_floor_dwell_s = ", min_floor_dwell_s, " must be in [0, window_s = ",
                  window_s, "]");
    if (!in(noise_margin, 0.0, 100.0))
      throw_error("FloorEstimatorParams: noise_margin = ", noise_margin, " must be in [0, 100]");
    if (!in(noise_time_constant_s, 1.0, 3600.0))
      throw_error("FloorEstimatorParams: noise_time_constant_s = ", noise_time_constant_s, " must be in [1, 3600] s");
    if (!in(new_floor_mahalanobis, 0.1, 100.0))
      throw_error("FloorEstimatorParams: new_floor_mahalanobis = ", new_floor_mahalanobis, " must be in [0.1, 100]");
    if (!in(min_floor_sigma_pa, 0.01, 1000.0))
      throw_error("FloorEstimatorParams: min_floor_sigma_pa = ", min_floor_sigma_pa, " must be in [0.01, 1000] Pa");
    if (!in(floor_learning_s, 0.0, 3600.0))
      throw_error("FloorEstimatorParams: floor_learning_s = ", floor_learning_s, " must be in [0, 3600] s");
    if (!(max_floors >= 1 && max_floors <= 4096))
      throw_error("FloorEstimatorParams: max_floors = ", max_floors, " must be in [1, 4096]");
    if (!in(drift_time_constant_s, 1.0, 3600.0))
      throw_error("FloorEstimatorParams: drift_time_constant_s = ", drift_time_constant_s, " must be in [1, 3600] s");
    if (!in(max_drift_rate_pa_per_s, 0.0, 10.0))
      throw_error("FloorEstimatorParams: max_drift_rate_pa_per_s = ", max_drift_rate_pa_per_s, " must be in [0, 10]");
    if (!in(temperature_k, 200.0, 350.0))
      throw_error("FloorEstimatorParams: temperature_k = ", temperature_k, " must be in [200, 350] K");
    if (!in(max_history_rate_hz, 1.0, 1000.0))
      throw_error("FloorEstimatorParams: max_history_rate_hz = ", max_history_rate_hz, " must be in [1, 1000] Hz");
    if (!(max_gap_s > 0.0) || !std::isfinite(max_gap_s))
      throw_error("FloorEstimatorParams: max_gap_s = ", max_gap_s, " must be finite and > 0");
    if (!(stuck_after_s > 0.0))
      throw_error("FloorEstimatorParams: stuck_after_s = ", stuck_after_s, " must be > 0 (+inf disables it)");
    if (!(min_pressure_pa > 0.0 && min_pressure_pa < max_pressure_pa) || !std::isfinite(max_pressure_pa))
      throw_error("FloorEstimatorParams: min_pressure_pa = ", min_pressure_pa, " and max_pressure_pa = ",
                  max_pressure_pa, " must satisfy 0 < min < max < inf");
  }
};

}  // namespace travkit::floors
