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
  /// [s] after arriving on a floor the variance rule cannot start a
  /// transition again for this long: the window still holds the end of the
  /// climb. In [0, window_s].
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
  /// The pressure difference between two floors is p g h / (R T): it
  /// changes with the air column's temperature (1 % per 3 K), the stack
  /// effect of a tall building, and a cheap sensor's own temperature drift
  /// (a body-warmed board after a climb). So a floor reached by a transition
  /// of dp is known to this fraction of dp (one sigma), added to its match
  /// sigma: 1.5 % (a column 4-5 K off the assumed temperature) is nothing
  /// for one storey (0.5 Pa of 36 Pa) and 2 m after a 137 m climb, where a
  /// fixed radius split one top landing into two floors 4.9 m apart (the
  /// everest log of tests/data/baro: its rides span 1,528 to 1,563 Pa over
  /// ten hours). In [0, 0.2].
  double height_scale_sigma = 0.015;

  // Beyond Algorithm 1: levels, plateaus and vertical speed (docs/floors.md,
  // "Departures from Algorithm 1"). Algorithm 1 knows only the 10 s window's
  // variance, which a slow walker never raises, a logger sampling every 20 s
  // never fills, and which needs 10 s of quiet to end a ride.
  /// [Hz] cut-off of a second, fast low-pass on which levels, plateaus and
  /// speeds are judged: 1 Hz lets a 3 s stop between two rides show, which
  /// the 0.1 Hz filter smears over 5 s. In [low_pass_cutoff_hz, 50].
  double fast_cutoff_hz = 1.0;
  /// [Pa] half-width of a plateau, at least: while the fast pressure stays
  /// this close to its running mean the user is standing still. Raised to
  /// level_band_sigmas times the fast pressure's measured noise. 3 Pa is
  /// 0.25 m. In (0, 100].
  double level_band_pa = 3.0;
  double level_band_sigmas = 3.0;  ///< see level_band_pa, in [0, 20]
  /// [Pa] leaving the floor's level by this much starts a transition even
  /// while the window variance stays below thresh1 (a slow walker, a sparse
  /// logger); raised to twice the plateau band. 12 Pa is 1 m, a third of a
  /// storey. In (0, 1000].
  double departure_pa = 12.0;
  /// [m/s] the slowest a change of floor goes, as height over the time from
  /// the last sample on one level to the first on the next. A slower change
  /// is weather or the building's own pressure and moves the drift offset
  /// instead; the floor stays. People climb at 0.15-0.35 m/s and slow
  /// walkers at 0.05 m/s and more. Indoor pressure can swing much faster
  /// than weather (about 100 Pa/h at most): a phone lying on a shelf saw
  /// 59 Pa in 150 s, 0.04 m/s by this measure. The line sits between the
  /// two, and the margin is thin: see docs/floors.md, "Limits". In [0, 1].
  double min_transition_speed_mps = 0.045;
  /// [m] a change of direction between floors counts as a stop at the
  /// turning point once it is this far from where the transition began: a
  /// sparse logger may catch the bottom of a ride once before the climb back
  /// up; smaller turns are gusts and half-landings. In [0, 100].
  double min_turn_height_m = 2.0;
  /// [m/s] a transition is an elevator ride when it is at least
  /// ride_min_height_m high and at least ride_share of its height was
  /// covered at this speed or more (over speed_span_s). People rarely pass
  /// 0.5 m/s of height on stairs even racing; the slowest elevators of a
  /// building run at 1 m/s, and a one-floor ride peaks at about 1 m/s. The
  /// share keeps a pressure step (a stairwell door, pressurised against
  /// smoke) from making a climb a ride, and a slow walk to the lift before
  /// the ride from making the ride stairs. In (0, 20].
  double ride_speed_mps = 0.7;
  double ride_share = 0.5;  ///< see ride_speed_mps, in (0, 1]
  double ride_min_height_m = 2.0;           ///< [m] see ride_speed_mps, in [0, 100]
  /// [s] the vertical speed is measured between the means of consecutive
  /// blocks of samples this long (one sample each for a slower logger):
  /// long against noise and door pulses, short against a one-floor ride
  /// (about 5 s from door to door). In (0, 60].
  double speed_span_s = 2.0;
  /// [s] a plateau this long ends a ride: two rides with a stop of 3 s or
  /// more between them are two events. In (0, 60].
  double ride_stop_s = 1.5;
  /// [s] shortest and longest plateau that ends a stair transition. In
  /// between it is 4 plateau bands over the transition's average speed, the
  /// time a slow continuation would take to leave the plateau. A landing
  /// shows as a plateau of its own length plus the low-pass's smear of the
  /// flights on either side (3 s of landing at 0.25 m/s look like 6-8 s with
  /// a noisy sensor), so 10 s, the paper's window, bridges the landings of a
  /// normal climb. In (0, stairs_stop_max_s], and up to 600 s.
  double stairs_stop_min_s = 10.0;
  double stairs_stop_max_s = 40.0;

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
  /// floor: long against noise, short against weather (1 hPa/h moves 1.7 Pa
  /// in 60 s); the tracker follows the rate as well, so weather's ramps
  /// leave no lag. In [1, 3600].
  double drift_time_constant_s = 60.0;
  /// [Pa/s] the fastest drift assumed (2 hPa/h, a passing front): a floor
  /// match after t seconds without a drift fix widens sigma by rate * t.
  double max_drift_rate_pa_per_s = 200.0 / 3600.0;

  // Heights and input checks.
  double temperature_k = kIndoorTemperatureK;  ///< air column for the hypsometric heights [K], in [200, 350]
  double max_history_rate_hz = 20.0;  ///< p_hist stores at most this many samples per second [Hz], in [1, 1000]
  /// [s] a silence (missing or rejected samples) up to this long is bridged:
  /// a transition in progress goes on. A longer one ends it (reported as
  /// tentative, ended_by_gap) and restarts filters and window, as the user
  /// may have moved unseen. Loggers that sample every 20-60 s need 120 s.
  /// In (0, inf).
  double max_gap_s = 120.0;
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
    if (!in(min_floor_dwell_s, 0.0, window_s))
      throw_error("FloorEstimatorParams: min_floor_dwell_s = ", min_floor_dwell_s, " must be in [0, window_s = ",
                  window_s, "]");
    if (!in(noise_margin, 0.0, 100.0))
      throw_error("FloorEstimatorParams: noise_margin = ", noise_margin, " must be in [0, 100]");
    if (!in(noise_time_constant_s, 1.0, 3600.0))
      throw_error("FloorEstimatorParams: noise_time_constant_s = ", noise_time_constant_s, " must be in [1, 3600] s");
    if (!in(new_floor_mahalanobis, 0.1, 100.0))
      throw_error("FloorEstimatorParams: new_floor_mahalanobis = ", new_floor_mahalanobis, " must be in [0.1, 100]");
    if (!in(height_scale_sigma, 0.0, 0.2))
      throw_error("FloorEstimatorParams: height_scale_sigma = ", height_scale_sigma, " must be in [0, 0.2]");
    if (!(fast_cutoff_hz >= low_pass_cutoff_hz && fast_cutoff_hz <= 50.0))
      throw_error("FloorEstimatorParams: fast_cutoff_hz = ", fast_cutoff_hz, " must be in [low_pass_cutoff_hz = ",
                  low_pass_cutoff_hz, ", 50]");
    if (!(level_band_pa > 0.0 && level_band_pa <= 100.0))
      throw_error("FloorEstimatorParams: level_band_pa = ", level_band_pa, " must be in (0, 100] Pa");
    if (!in(level_band_sigmas, 0.0, 20.0))
      throw_error("FloorEstimatorParams: level_band_sigmas = ", level_band_sigmas, " must be in [0, 20]");
    if (!(departure_pa > 0.0 && departure_pa <= 1000.0))
      throw_error("FloorEstimatorParams: departure_pa = ", departure_pa, " must be in (0, 1000] Pa");
    if (!in(min_transition_speed_mps, 0.0, 1.0))
      throw_error("FloorEstimatorParams: min_transition_speed_mps = ", min_transition_speed_mps,
                  " must be in [0, 1] m/s");
    if (!(ride_speed_mps > 0.0 && ride_speed_mps <= 20.0))
      throw_error("FloorEstimatorParams: ride_speed_mps = ", ride_speed_mps, " must be in (0, 20] m/s");
    if (!in(min_turn_height_m, 0.0, 100.0))
      throw_error("FloorEstimatorParams: min_turn_height_m = ", min_turn_height_m, " must be in [0, 100] m");
    if (!(ride_share > 0.0 && ride_share <= 1.0))
      throw_error("FloorEstimatorParams: ride_share = ", ride_share, " must be in (0, 1]");
    if (!in(ride_min_height_m, 0.0, 100.0))
      throw_error("FloorEstimatorParams: ride_min_height_m = ", ride_min_height_m, " must be in [0, 100] m");
    if (!(speed_span_s > 0.0 && speed_span_s <= 60.0))
      throw_error("FloorEstimatorParams: speed_span_s = ", speed_span_s, " must be in (0, 60] s");
    if (!(ride_stop_s > 0.0 && ride_stop_s <= 60.0))
      throw_error("FloorEstimatorParams: ride_stop_s = ", ride_stop_s, " must be in (0, 60] s");
    if (!(stairs_stop_max_s > 0.0 && stairs_stop_max_s <= 600.0))
      throw_error("FloorEstimatorParams: stairs_stop_max_s = ", stairs_stop_max_s, " must be in (0, 600] s");
    if (!(stairs_stop_min_s > 0.0 && stairs_stop_min_s <= stairs_stop_max_s))
      throw_error("FloorEstimatorParams: stairs_stop_min_s = ", stairs_stop_min_s, " must be in (0, stairs_stop_max_s = ",
                  stairs_stop_max_s, "] s");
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
