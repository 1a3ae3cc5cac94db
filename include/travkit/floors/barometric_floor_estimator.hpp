#pragma once
// Algorithm 1 of paper 001 (EstimateFloor): floors from a barometer, one
// call per pressure sample, O(1) per sample and in fixed memory, with the
// weather drift tracked so floors revisited hours later keep their ids.
// What it adds to the paper (levels, plateaus, vertical speed, the end of
// the data) is listed with its reasons in docs/floors.md.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>

#include "travkit/floors/floor_estimate.hpp"
#include "travkit/floors/floor_estimator_params.hpp"
#include "travkit/floors/floor_mixture.hpp"
#include "travkit/floors/low_pass_filter.hpp"
#include "travkit/floors/pressure_altitude.hpp"
#include "travkit/floors/ramp_response.hpp"
#include "travkit/floors/sample_guard.hpp"
#include "travkit/floors/transition_history.hpp"
#include "travkit/floors/windowed_variance.hpp"

namespace travkit::floors {

/// The barometric Gaussian-mixture floor estimator. Rejected samples leave
/// every number untouched (see SampleGuard); nothing allocates after the
/// constructor. Weather drift: see docs/floors.md, "Drift".
///
/// A transition starts when the 10 s window's variance passes thresh1
/// (Algorithm 1) or when the pressure leaves the floor's level by
/// departure_pa, whichever comes first. It ends on a plateau: the fast
/// pressure held within a band for the stop time (short after a ride, longer
/// after slow stairs). It is an elevator ride when its vertical speed says
/// so, and weather when it was slower than any walker. Its t_departure_s
/// and t_arrival_s undo the filters' lags (the model is FloorTransition's):
/// for that it keeps the low-passed samples of the transition in progress,
/// at most 10 per second over the last 2 * stairs_stop_max_s (802 entries,
/// 19 KB, by default), allocated by the constructor.
class BarometricFloorEstimator {
 public:
  /// \throw travkit::Error when `params` fail validate().
  explicit BarometricFloorEstimator(const FloorEstimatorParams& params = {})
      : params_((params.validate(), params)),
        guard_(params.max_gap_s, params.stuck_after_s, params.min_pressure_pa, params.max_pressure_pa),
        filter_(params.low_pass_cutoff_hz), fast_filter_(params.fast_cutoff_hz),
        window_(params.window_s, params.window_capacity()), mixture_(params.max_floors),
        history_(history_capacity(params), kHistoryRateHz) {}

  /// Forgets everything: floors, drift, filter and counts.
  void reset() noexcept {
    guard_.reset();
    restart_short_term();
    mixture_.clear();
    state_ = FloorState::kUnknown;
    floor_.reset();
    from_floor_.reset();
    drift_pa_ = drift_rate_pa_per_s_ = drift_ref_s_ = anchored_at_s_ = 0.0;
    last_accepted_s_ = arrived_s_ = floor_arrival_s_ = 0.0;
    learning_ = gap_pending_ = drift_uncertain_ = false;
    has_sample_ = false;
    noise_samples_ = noise_outliers_in_row_ = 0;
    raw_noise_pa2_ = mean_dt_s_ = 0.0;
    stats_ = {};
  }

  /// One pressure sample: `t_s` [s] (any epoch, increasing), `pressure_pa` [Pa].
  FloorEstimate update(double t_s, double pressure_pa) noexcept {
    FloorEstimate out;
    double dt_s = 0.0;
    out.status = guard_.check(t_s, pressure_pa, dt_s);
    if (is_accepted(out.status)) {
      ++stats_.accepted;
      if (out.status == SampleStatus::kAcceptedAfterGap) {
        out.transition = close_transition(/*ended_by_gap=*/true);
        restart_after_gap();
      }
      if (!has_sample_) anchored_at_s_ = drift_ref_s_ = t_s;
      has_sample_ = true;
      track_noise(t_s, pressure_pa, dt_s);
      const double filtered = filter_.update(pressure_pa, dt_s);
      last_slow_pa_ = filtered;
      last_fast_pa_ = fast_filter_.update(pressure_pa, dt_s);
      if (window_.empty() || t_s - last_stored_s_ >= 1.0 / params_.max_history_rate_hz) {
        window_.push(t_s, filtered);
        last_stored_s_ = t_s;
      }
      track_speed(t_s, pressure_pa);
      if (state_ == FloorState::kOnStairs) longest_gap_s_ = std::max(longest_gap_s_, dt_s);
      step(t_s, dt_s, filtered, out);
      last_accepted_s_ = t_s;
    } else {
      count_rejected(out.status);
    }
    out.state = state_;
    out.floor = floor_;
    out.filtered_pa = has_sample_ ? filter_.output() : std::nan("");
    out.variance_pa2 = window_.variance();
    return out;
  }

  /// The end of the data: the transition in progress, if any, ends where the
  /// pressure is now and is reported as tentative (the new level has not
  /// held for the stop time, so the user may still have been moving). The
  /// estimator is then on that floor and may be fed more samples. Returns
  /// nothing when no transition is in progress.
  std::optional<FloorTransition> finish() noexcept { return close_transition(/*ended_by_gap=*/false); }

  [[nodiscard]] const FloorEstimatorParams& params() const noexcept { return params_; }
  [[nodiscard]] FloorState state() const noexcept { return state_; }
  [[nodiscard]] std::optional<int> floor() const noexcept { return floor_; }
  /// The floor a transition in progress started from (none when not between floors).
  [[nodiscard]] std::optional<int> from_floor() const noexcept { return from_floor_; }
  [[nodiscard]] const FloorMixture& mixture() const noexcept { return mixture_; }
  [[nodiscard]] const FloorEstimatorStats& stats() const noexcept { return stats_; }
  /// [Pa] RMS white noise of the raw samples, as measured so far (0 before two samples).
  [[nodiscard]] double noise_sigma_pa() const noexcept { return std::sqrt(raw_noise_pa2_); }
  /// [Pa^2] the variance that noise keeps after the LPF: sigma^2 alpha / (2 - alpha)
  /// for a first-order filter stepping alpha = 1 - exp(-dt / tau) at the mean dt.
  [[nodiscard]] double filtered_noise_pa2() const noexcept { return noise_after(filter_); }
  /// [Pa] half-width of a plateau of the low-passed pressure now:
  /// level_band_pa, or level_band_sigmas times its noise when that is more.
  [[nodiscard]] double level_band_pa() const noexcept { return band_of(filter_); }
  /// [Pa] the same for the fast low-pass, on which rides stop.
  [[nodiscard]] double fast_band_pa() const noexcept { return band_of(fast_filter_); }
  /// [Pa] the weather offset now: a floor's pressure is its mean_pa + drift_pa().
  [[nodiscard]] double drift_pa() const noexcept { return drift_at(last_accepted_s_); }
  /// [Pa/s] how fast the weather offset is moving, as tracked.
  [[nodiscard]] double drift_rate_pa_per_s() const noexcept { return drift_rate_pa_per_s_; }
  /// [m/s] vertical speed, up positive, between the means of the last two
  /// speed_span_s blocks of samples (0 before two blocks).
  [[nodiscard]] double vertical_speed_mps() const noexcept { return -speed_pa_per_s_ / gradient_pa_per_m(); }
  /// [m] height of floor `id` above floor 0 (the first found); NaN for an unknown id.
  [[nodiscard]] double height_above_first_m(int id) const noexcept {
    if (id < 0 || std::size_t(id) >= mixture_.floors().size()) return std::nan("");
    const double drift = drift_pa();
    return height_difference_m(mixture_[0].mean_pa + drift, mixture_[id].mean_pa + drift, params_.temperature_k);
  }

 private:
  /// Samples that all fit in twice the band: the user stands still. The
  /// sums give the least-squares slope, so a slow ramp that fits the band
  /// for a while is not taken for a stop.
  struct Plateau {
    double t0_s = 0.0, t_last_s = 0.0, sum_pa = 0.0, min_pa = 0.0, max_pa = 0.0;
    double sum_t = 0.0, sum_tt = 0.0, sum_tp = 0.0;  ///< times relative to t0_s, pressures relative to min_pa at the start
    double p0_pa = 0.0;
    std::size_t count = 0;
    [[nodiscard]] double mean_pa() const noexcept { return sum_pa / double(count); }
    [[nodiscard]] double held_s() const noexcept { return t_last_s - t0_s; }
    /// [Pa/s] least-squares slope of the samples (0 for fewer than two).
    [[nodiscard]] double slope_pa_per_s() const noexcept {
      const double n = double(count);
      const double den = n * sum_tt - sum_t * sum_t;
      return count >= 2 && den > 0.0 ? (n * sum_tp - sum_t * (sum_pa - n * p0_pa)) / den : 0.0;
    }
  };

  /// The first sample of the latest run of samples beyond a band around a
  /// level (none while inside), with the band then.
  struct BandExit {
    std::optional<double> t_s;
    double band_pa = 0.0;
  };
  static void track_exit(BandExit& exit, double t_s, double offset_pa, double band_pa) noexcept {
    if (std::abs(offset_pa) <= band_pa) {
      exit.t_s.reset();
    } else if (!exit.t_s) {
      exit.t_s = t_s;
      exit.band_pa = band_pa;
    }
  }

  /// What ended a transition: the plateau of the low-pass, the fast low-pass's (a ride), or a turn.
  enum class Ending { kSlowPlateau, kFastPlateau, kTurn };

  static constexpr double kHistoryRateHz = 10.0;  ///< [Hz] TransitionHistory's most entries per second
  /// Entries for 2 * stairs_stop_max_s: the longest plateau that ends a
  /// climb and as long again before it in which the settling may begin.
  [[nodiscard]] static std::size_t history_capacity(const FloorEstimatorParams& p) noexcept {
    return static_cast<std::size_t>(std::ceil(2.0 * p.stairs_stop_max_s * kHistoryRateHz)) + 2;
  }

  /// The white-noise variance from each sample's distance to the line
  /// through its two neighbours: a climb or a weather ramp is a line, so
  /// only noise (and changes of speed) are left, even for a logger that
  /// samples every 20 s. Residuals beyond 5 sigma of the estimate so far
  /// are changes of speed (a ride starting, a step), not noise, and are
  /// left out; transitions are left out too.
  void track_noise(double t_s, double pressure_pa, double dt_s) noexcept {
    if (raw_count_ >= 2 && dt_s > 0.0 && state_ != FloorState::kOnStairs) {
      const double w = (prev_t_s_ - prev2_t_s_) / (t_s - prev2_t_s_);  // the middle sample's place between its neighbours
      const double line = prev2_pa_ + w * (pressure_pa - prev2_pa_);
      const double r = prev_pa_ - line;
      const double var = r * r / (1.0 + w * w + (1.0 - w) * (1.0 - w));
      // Until measured, the noise is taken as a third of the smallest band
      // (1 Pa): the first residuals of a log that starts on the stairs must
      // not set it. Five outliers in a row mean a noisier sensor, not motion.
      const double sigma0 = params_.level_band_pa / std::max(params_.level_band_sigmas, 1.0);
      const bool inlier = var <= 25.0 * std::max(raw_noise_pa2_, sigma0 * sigma0);
      noise_outliers_in_row_ = inlier ? 0 : noise_outliers_in_row_ + 1;
      if (inlier || noise_outliers_in_row_ >= 5) {
        noise_outliers_in_row_ = 0;
        // A plain mean until it has seen a time constant's worth, then exponential.
        ++noise_samples_;
        const double gain = std::max(-std::expm1(-dt_s / params_.noise_time_constant_s), 1.0 / double(noise_samples_));
        raw_noise_pa2_ += gain * (var - raw_noise_pa2_);
        mean_dt_s_ += gain * (dt_s - mean_dt_s_);
      }
    }
    prev2_t_s_ = prev_t_s_;
    prev2_pa_ = prev_pa_;
    prev_t_s_ = t_s;
    prev_pa_ = pressure_pa;
    raw_count_ = std::min<std::size_t>(raw_count_ + 1, 2);
  }

  [[nodiscard]] double noise_after(const LowPassFilter& f) const noexcept {
    const double alpha = -std::expm1(-mean_dt_s_ / f.time_constant_s());
    return raw_noise_pa2_ * alpha / (2.0 - alpha);
  }

  [[nodiscard]] double gradient_pa_per_m() const noexcept {
    const double p = has_sample_ ? last_fast_pa_ : kSeaLevelPressurePa;
    return pressure_gradient_pa_per_m(p, params_.temperature_k);
  }

  /// The speed between the means of consecutive blocks of samples, each
  /// block speed_span_s long: O(1), the block means keep a noisy 50 Hz
  /// sensor's speed steady, and for a logger slower than the span each block
  /// is one sample, so it is the speed between consecutive samples.
  void track_speed(double t_s, double pressure_pa) noexcept {
    if (block_count_ > 0 && t_s - block_t0_s_ >= params_.speed_span_s) {
      const double mean_t = block_t0_s_ + block_t_sum_ / double(block_count_);
      const double mean_pa = block_pa_sum_ / double(block_count_);
      if (has_block_) {
        speed_pa_per_s_ = (mean_pa - block_mean_pa_) / (mean_t - block_mean_t_s_);
        if (state_ == FloorState::kOnStairs && pa_per_s_to_mps(speed_pa_per_s_) >= params_.ride_speed_mps)
          ride_pa_ += std::abs(mean_pa - block_mean_pa_);
      }
      block_mean_t_s_ = mean_t;
      block_mean_pa_ = mean_pa;
      has_block_ = true;
      block_count_ = 0;
    }
    if (block_count_ == 0) {
      block_t0_s_ = t_s;
      block_t_sum_ = block_pa_sum_ = 0.0;
    }
    // Times relative to the block's start keep the sums exact for Unix-epoch stamps.
    block_t_sum_ += t_s - block_t0_s_;
    block_pa_sum_ += pressure_pa;
    ++block_count_;
  }

  [[nodiscard]] double band_of(const LowPassFilter& f) const noexcept {
    return std::max(params_.level_band_pa, params_.level_band_sigmas * std::sqrt(noise_after(f)));
  }

  /// Adds a sample to `plateau`, or starts a new one at it when the samples
  /// would no longer fit in twice the band (a range, not a distance to the
  /// mean, which a slow ramp can creep along).
  static void track_plateau(Plateau& plateau, double t_s, double pa, double band) noexcept {
    if (plateau.count == 0 || std::max(plateau.max_pa, pa) - std::min(plateau.min_pa, pa) > 2.0 * band) {
      plateau = single_sample(t_s, pa);
    } else {
      const double t = t_s - plateau.t0_s;
      plateau.sum_pa += pa;
      plateau.sum_t += t;
      plateau.sum_tt += t * t;
      plateau.sum_tp += t * (pa - plateau.p0_pa);
      plateau.min_pa = std::min(plateau.min_pa, pa);
      plateau.max_pa = std::max(plateau.max_pa, pa);
      ++plateau.count;
      plateau.t_last_s = t_s;
    }
  }

  static Plateau single_sample(double t_s, double pa) noexcept {
    Plateau p;
    p.t0_s = p.t_last_s = t_s;
    p.sum_pa = p.min_pa = p.max_pa = p.p0_pa = pa;
    p.count = 1;
    return p;
  }

  /// The plateau has held `hold_s` and its trend over that time stays within the band.
  [[nodiscard]] static bool holds(const Plateau& plateau, double hold_s, double band) noexcept {
    return plateau.count >= 2 && plateau.held_s() >= hold_s &&
           std::abs(plateau.slope_pa_per_s()) * plateau.held_s() <= band;
  }

  [[nodiscard]] double pa_per_s_to_mps(double pa_per_s) const noexcept { return std::abs(pa_per_s) / gradient_pa_per_m(); }

  /// [m/s] height over time from the last sample on the old level to `t_s` at `pressure_pa`.
  [[nodiscard]] double average_speed_mps(double t_s, double pressure_pa) const noexcept {
    const double duration = t_s - depart_t_s_;
    return duration > 0.0 ? pa_per_s_to_mps((pressure_pa - depart_pa_) / duration) : 0.0;
  }

  /// An elevator ride: high enough, and most of the height covered at ride
  /// speed (a pressure step during a climb has the speed, not the height; a
  /// walk to the lift before the ride has the height, not the speed).
  [[nodiscard]] bool is_ride(double level_pa) const noexcept {
    const double moved_pa = std::abs(level_pa - depart_pa_);
    return moved_pa / gradient_pa_per_m() >= params_.ride_min_height_m && ride_pa_ >= params_.ride_share * moved_pa;
  }

  /// [s] how long a plateau of the low-passed pressure must hold to end the
  /// transition in progress (a ride also ends on the fast plateau, sooner).
  [[nodiscard]] double stop_time_s(const Plateau& plateau) const noexcept {
    const double band = level_band_pa();
    // Long enough that the slowest walker would have left the band: with a
    // noisy sensor a slow climb fits a wide band for a while.
    const double slowest_pa_per_s = params_.min_transition_speed_mps * gradient_pa_per_m();
    const double shortest = std::max(params_.stairs_stop_min_s, slowest_pa_per_s > 0.0 ? band / slowest_pa_per_s : 0.0);
    const double moved = std::abs(plateau.mean_pa() - depart_pa_);
    // Back at the old level (a pressure pulse, a phone lifted and put down):
    // nothing more to wait for.
    if (moved <= 2.0 * band || is_ride(plateau.mean_pa())) return std::min(shortest, params_.stairs_stop_max_s);
    const double speed = moved / std::max(plateau.t0_s - depart_t_s_, 1e-9);
    return std::clamp(4.0 * band / speed, std::min(shortest, params_.stairs_stop_max_s), params_.stairs_stop_max_s);
  }

  /// [Pa] how far a signal whose plateau band is `band` must leave a level to start a transition.
  [[nodiscard]] double departure_threshold_pa(double band) const noexcept {
    return std::max(params_.departure_pa, 2.0 * band);
  }

  /// The level a departure is judged from: where the pressure settled on
  /// this arrival, not the floor's mean plus drift, which a revisit matched
  /// only within 3 sigma (up to 1.5 m). A running mean for the first
  /// floor_learning_s, then it follows no faster than weather could.
  void track_local_level(double t_s, double dt_s) noexcept {
    if (!(dt_s > 0.0)) return;
    if (t_s - arrived_s_ < params_.floor_learning_s) {
      local_level_weight_s_ += dt_s;
      local_level_pa_ += (last_slow_pa_ - local_level_pa_) * dt_s / local_level_weight_s_;
    } else {
      const double gain = -std::expm1(-dt_s / params_.drift_time_constant_s);
      const double max_step = params_.max_drift_rate_pa_per_s * dt_s;
      local_level_pa_ += std::clamp(2.0 * gain * (last_slow_pa_ - local_level_pa_), -max_step, max_step);
    }
  }

  void step(double t_s, double dt_s, double filtered, FloorEstimate& out) noexcept {
    const double band = level_band_pa(), fast_band = fast_band_pa();
    switch (state_) {
      case FloorState::kUnknown:
        // The first level (or the first after a gap) must hold for a window.
        track_plateau(plateau_, t_s, last_slow_pa_, band);
        if (holds(plateau_, params_.window_s, band)) out.transition = arrive(plateau_, false, Ending::kSlowPlateau);
        return;
      case FloorState::kOnFloor: {
        const double level = local_level_pa_;
        const double offset = last_slow_pa_ - level;
        if (std::abs(offset) <= band) last_on_level_s_ = t_s;
        track_exit(slow_exit_, t_s, offset, band);
        track_exit(fast_exit_, t_s, last_fast_pa_ - level, fast_band);
        const double variance = window_.variance() - params_.noise_margin * filtered_noise_pa2();
        const bool stairs_by_variance = variance > params_.stairs_variance_pa2 && t_s - arrived_s_ >= params_.min_floor_dwell_s &&
                                        window_.span_s() >= 0.8 * params_.window_s;
        // The fast signal sees a ride leave seconds before the low-pass does.
        const bool left_level = std::abs(offset) > departure_threshold_pa(band) ||
                                std::abs(last_fast_pa_ - level) > departure_threshold_pa(fast_band);
        if (stairs_by_variance || left_level) {
          start_transition(t_s, level);
        } else {
          update_floor(t_s, dt_s, filtered);
          track_local_level(t_s, dt_s);
        }
        return;
      }
      case FloorState::kOnStairs: {
        history_.push(t_s, last_slow_pa_, last_fast_pa_);
        peak_speed_pa_per_s_ = std::max(peak_speed_pa_per_s_, std::abs(speed_pa_per_s_));
        // A change of direction is an arrival at the turning point, however
        // short the stay: a logger that samples every 20 s may catch the
        // bottom of a ride down once before the climb back up starts.
        const double threshold = departure_threshold_pa(band);
        const double reached = extreme_pa_ - depart_pa_, back = last_slow_pa_ - extreme_pa_;
        const double turn_pa = std::max(threshold, params_.min_turn_height_m * gradient_pa_per_m());
        if (std::abs(reached) > turn_pa && reached * back < 0.0 && std::abs(back) > threshold) {
          const Plateau turn = single_sample(extreme_t_s_, extreme_pa_);
          out.transition = arrive(turn, false, Ending::kTurn);
          start_transition(t_s, local_level_pa_);
        }
        track_exit(slow_exit_, t_s, last_slow_pa_ - depart_pa_, band);
        track_exit(fast_exit_, t_s, last_fast_pa_ - depart_pa_, fast_band);
        if (std::abs(last_slow_pa_ - depart_pa_) > std::abs(extreme_pa_ - depart_pa_)) {
          extreme_pa_ = last_slow_pa_;
          extreme_t_s_ = t_s;
        }
        track_plateau(plateau_, t_s, last_slow_pa_, band);
        track_plateau(fast_plateau_, t_s, last_fast_pa_, fast_band);
        // A car has stopped once the pressure moves at a tenth of ride speed:
        // a phone's own smoothing leaves a tail that a band would wait out.
        const double stopped_pa_per_s = 0.1 * params_.ride_speed_mps * gradient_pa_per_m();
        if (fast_plateau_.count >= 2 && fast_plateau_.held_s() >= params_.ride_stop_s &&
            std::abs(fast_plateau_.slope_pa_per_s()) <= stopped_pa_per_s &&
            is_ride(fast_plateau_.mean_pa())) {
          out.transition = arrive(fast_plateau_, false, Ending::kFastPlateau);
        } else if (holds(plateau_, stop_time_s(plateau_), band)) {
          out.transition = arrive(plateau_, false, Ending::kSlowPlateau);
        }
        return;
      }
    }
  }

  /// From the floor's `level` [Pa], on the sample at `t_s`.
  void start_transition(double t_s, double level) noexcept {
    state_ = FloorState::kOnStairs;
    from_floor_ = floor_;
    floor_.reset();
    depart_t_s_ = last_on_level_s_;
    depart_pa_ = level;
    peak_speed_pa_per_s_ = std::abs(speed_pa_per_s_);
    ride_pa_ = 0.0;
    extreme_t_s_ = depart_t_s_;
    extreme_pa_ = level;
    longest_gap_s_ = 0.0;
    plateau_ = fast_plateau_ = {};
    learning_ = false;
    history_.clear();
    history_.push(t_s, last_slow_pa_, last_fast_pa_);
  }

  /// [Pa] the drift offset extrapolated to `t_s` with the tracked rate.
  /// The rate is trusted for an hour at most: beyond that (a long gap, a
  /// clock jump) the offset stays where it was, and the floor match's sigma,
  /// which keeps growing, decides.
  [[nodiscard]] double drift_at(double t_s) const noexcept {
    return drift_pa_ + drift_rate_pa_per_s_ * std::clamp(t_s - drift_ref_s_, 0.0, 3600.0);
  }

  /// UpdateGM while steady; after the first visit's learning, the drift
  /// offset follows the current floor (the re-anchoring of docs/floors.md)
  /// through a critically damped tracker of offset and rate: weather drifts
  /// as a ramp for hours, and a tracker of the offset alone would lag it by
  /// rate * time constant, an error every new floor's mean would inherit.
  /// Only residuals within the plateau band feed it, and each step moves the
  /// offset by no more than the fastest weather could in dt
  /// (max_drift_rate_pa_per_s): a slow walk is left for the departure rule
  /// to see, not absorbed.
  void update_floor(double t_s, double dt_s, double filtered) noexcept {
    const int id = *floor_;
    const double predicted = drift_at(t_s);
    const double relative = filtered - predicted;
    if (learning_) {
      mixture_.update(id, relative, dt_s, t_s, params_.floor_learning_s);
      learning_ = mixture_[id].learned_s < params_.floor_learning_s;
      return;
    }
    mixture_.update(id, relative, dt_s, t_s, 0.0);
    const double residual = relative - mixture_[id].mean_pa;
    if (std::abs(residual) > level_band_pa()) {
      // Beyond the noise band the user is moving on the floor (a step up, a
      // walk towards the stairs), not the weather: hold the offset.
      drift_ref_s_ = t_s;
      drift_pa_ = predicted;
      return;
    }
    const double gain = -std::expm1(-dt_s / params_.drift_time_constant_s);  // ~ dt / T
    const double max_rate = params_.max_drift_rate_pa_per_s;
    const double max_step = max_rate * dt_s;
    drift_pa_ = predicted + std::clamp(2.0 * gain * residual, -max_step, max_step);
    drift_rate_pa_per_s_ =
        std::clamp(drift_rate_pa_per_s_ + gain * residual / params_.drift_time_constant_s, -max_rate, max_rate);
    drift_ref_s_ = t_s;
    // Tracking on a floor measures the offset only when the floor is known
    // for sure; after a slow change it may be a floor we walked to.
    if (!drift_uncertain_) anchored_at_s_ = t_s;
  }

  /// The end of a transition (or of the warm-up) on the current plateau:
  /// BestFloor, else NewGM; too slow a change is drift instead.
  std::optional<FloorTransition> arrive(const Plateau& plateau, bool tentative, Ending ending) noexcept {
    const double t_end = plateau.t0_s, level = plateau.mean_pa(), t_now = plateau.t_last_s;
    // Dated before settle() forgets the transition; the next departure is
    // clamped to this arrival.
    const std::pair<double, double> instants = transition_instants(plateau, level, ending);
    floor_arrival_s_ = from_floor_ ? instants.second : t_end;
    const double drift_now = drift_at(t_now);
    const double mean = level - drift_now;
    const double unanchored_s = t_now - anchored_at_s_;
    // The fastest drift is a bound, taken as two sigmas: as one sigma it let
    // a floor one storey (35 Pa) away pass for a revisit after 4 minutes of
    // slow stairs.
    // Capped at the whole atmosphere, so a clock jump of centuries stays finite.
    const double drift_sigma = std::min(0.5 * params_.max_drift_rate_pa_per_s * unanchored_s, kSeaLevelPressurePa);
    // The transition's own size is known only to a fraction of itself
    // (height_scale_sigma), measured from the floor it left.
    const double reference = from_floor_ ? mixture_[*from_floor_].mean_pa : std::numeric_limits<double>::quiet_NaN();
    const FloorMatch match = mixture_.best_floor(mean, params_.min_floor_sigma_pa, drift_sigma * drift_sigma,
                                                 reference, params_.height_scale_sigma);
    const bool beyond = match.id < 0 || match.mahalanobis > params_.new_floor_mahalanobis;
    const bool timed = from_floor_.has_value() && !gap_pending_ && state_ == FloorState::kOnStairs;
    const bool elsewhere = beyond || (from_floor_ && match.id != *from_floor_);
    if (timed && !tentative && elsewhere && average_speed_mps(t_end, level) < params_.min_transition_speed_mps) {
      // Weather or the building's own pressure: the floor stays, its offset moves.
      // It may also have been a very slow walk: the offset is uncertain by
      // the whole change until the next revisit measures it again.
      ++stats_.slow_changes;
      settle(*from_floor_, t_now, level, plateau.held_s());
      const double change = level - drift_now - mixture_[*floor_].mean_pa;
      drift_pa_ = drift_now + change;
      drift_ref_s_ = t_now;
      const double sigma_rate = 0.5 * params_.max_drift_rate_pa_per_s;
      if (sigma_rate > 0.0) anchored_at_s_ = std::min(anchored_at_s_, t_now - std::abs(change) / sigma_rate);
      drift_uncertain_ = true;
      return std::nullopt;
    }
    if (beyond && mixture_.full()) ++stats_.floors_refused;
    const bool is_new = beyond && !mixture_.full();
    int id = match.id;
    if (is_new) {
      id = mixture_.add_floor(mean, t_now);
    } else {
      // A revisit measures the drift: a Kalman step whose prior sigma is
      // the drift possible since the last fix, whose measurement sigma is the floor's.
      const double prior = drift_sigma * drift_sigma;
      // The scale error is the measurement's, not the drift's: a revisit
      // after a long climb moves the offset by less.
      const double measured =
          FloorMixture::match_variance_pa2(mixture_[id], params_.min_floor_sigma_pa, 0.0, reference,
                                           params_.height_scale_sigma);
      const double gain = prior / (prior + measured);
      drift_pa_ = drift_now + gain * (mean - mixture_[id].mean_pa);
      drift_ref_s_ = t_now;
      anchored_at_s_ = t_now - std::sqrt(1.0 - gain) * unanchored_s;
      drift_uncertain_ = false;
    }
    const bool was_moving = state_ == FloorState::kOnStairs;
    const std::optional<int> from = from_floor_;
    settle(id, t_now, level, plateau.held_s());
    learning_ = is_new && params_.floor_learning_s > 0.0;
    if (!from) return std::nullopt;
    if (*from == id) {
      ++stats_.returns_to_same_floor;
      return std::nullopt;
    }
    FloorTransition event;
    event.t_start_s = depart_t_s_;
    event.t_end_s = t_end;
    event.t_departure_s = instants.first;
    event.t_arrival_s = instants.second;
    event.from_floor = *from;
    event.to_floor = id;
    event.new_floor = is_new;
    event.after_gap = gap_pending_before_settle_;
    event.height_change_m = height_difference_m(mixture_[*from].mean_pa + drift_now, mixture_[id].mean_pa + drift_now,
                                                params_.temperature_k);
    event.peak_speed_mps = pa_per_s_to_mps(peak_speed_pa_per_s_);
    event.average_speed_mps = t_end > depart_t_s_ ? std::abs(event.height_change_m) / (t_end - depart_t_s_) : 0.0;
    event.kind = was_moving && !event.after_gap && is_ride(level) ? TransitionKind::kElevator : TransitionKind::kStairs;
    event.tentative = tentative;
    event.longest_gap_s = longest_gap_s_;
    ++stats_.transitions;
    return event;
  }

  /// t_departure_s and t_arrival_s of the transition ending on `plateau` at
  /// `level` [Pa], by the model of FloorTransition, with the filter and
  /// band of the rule that ended it. The speed starts as the change over
  /// t_end_s - t_start_s and is refined from the dated span: the delays
  /// move the span by a few seconds, against tens for a climb, so the
  /// steps contract and four are plenty.
  [[nodiscard]] std::pair<double, double> transition_instants(const Plateau& plateau, double level,
                                                              Ending ending) const noexcept {
    const double t_start = depart_t_s_, t_end = plateau.t0_s;
    if (gap_pending_ || state_ != FloorState::kOnStairs) return {t_start, t_end};
    const bool fast = ending == Ending::kFastPlateau;
    const LowPassFilter& f = fast ? fast_filter_ : filter_;
    const double tau = f.time_constant_s(), band = band_of(f);
    const BandExit& exit = fast ? fast_exit_ : slow_exit_;
    std::optional<double> settled;
    if (ending != Ending::kTurn) {
      settled = history_.settled_at(fast ? TransitionHistory::Signal::kFast : TransitionHistory::Signal::kSlow, level,
                                    band, plateau.t_last_s);
    }
    const double moved = std::abs(level - depart_pa_);
    const double shortest = std::max(mean_dt_s_, 1e-3);  // no span is resolved below a sample
    const double earliest = std::min(floor_arrival_s_, t_start);
    double speed = moved / std::max(t_end - t_start, shortest);
    double departure = t_start, arrival = t_end;
    for (int k = 0; k < 4; ++k) {
      if (exit.t_s) departure = std::clamp(*exit.t_s - ramp_exit_delay_s(tau, exit.band_pa, speed), earliest, t_start);
      if (ending != Ending::kTurn) {
        arrival = std::clamp(settled.value_or(t_end) - ramp_settle_delay_s(tau, band, speed), t_start, t_end);
      }
      speed = moved / std::max(arrival - departure, shortest);
    }
    return {departure, arrival};
  }

  /// On floor `id` from now on, at `level` [Pa], measured over `held_s`.
  void settle(int id, double t_s, double level, double held_s) noexcept {
    // The low-pass and the window still hold the climb or the ride; from
    // here on they describe the floor.
    filter_.reset_to(level);
    last_slow_pa_ = level;
    window_.clear();
    local_level_pa_ = level;
    local_level_weight_s_ = std::max(held_s, 1e-3);
    gap_pending_before_settle_ = gap_pending_;
    state_ = FloorState::kOnFloor;
    floor_ = id;
    from_floor_.reset();
    arrived_s_ = last_on_level_s_ = t_s;
    slow_exit_ = fast_exit_ = {};
    plateau_ = fast_plateau_ = {};
    gap_pending_ = false;
    learning_ = false;
  }

  /// finish() and a long gap: the transition in progress ends on the last
  /// plateau, or at the last sample when there is none.
  std::optional<FloorTransition> close_transition(bool ended_by_gap) noexcept {
    const bool between = state_ == FloorState::kOnStairs || (state_ == FloorState::kUnknown && from_floor_);
    if (!between || !has_sample_) return std::nullopt;
    const Plateau last = plateau_.count > 0 ? plateau_ : single_sample(last_accepted_s_, last_slow_pa_);
    std::optional<FloorTransition> event = arrive(last, /*tentative=*/true, Ending::kSlowPlateau);
    if (event) event->ended_by_gap = ended_by_gap;
    return event;
  }

  /// Filters, window, speed and plateau start over; floors and drift stay.
  void restart_short_term() noexcept {
    filter_.reset();
    fast_filter_.reset();
    window_.clear();
    plateau_ = fast_plateau_ = {};
    slow_exit_ = fast_exit_ = {};
    history_.clear();
    has_block_ = false;
    block_count_ = 0;
    speed_pa_per_s_ = peak_speed_pa_per_s_ = 0.0;
    raw_count_ = 0;  // the noise estimate stays; a residual across the gap is not noise
    last_stored_s_ = 0.0;
    longest_gap_s_ = 0.0;
  }

  /// After a long gap nothing short-term is trusted: the floor is unknown
  /// until a level holds for a window again; floors and drift stay, and the
  /// drift's uncertainty has grown with the gap.
  void restart_after_gap() noexcept {
    ++stats_.gaps;
    restart_short_term();
    if (state_ == FloorState::kOnFloor) {
      from_floor_ = floor_;
      depart_t_s_ = last_accepted_s_;
    }
    state_ = FloorState::kUnknown;
    floor_.reset();
    learning_ = false;
    gap_pending_ = from_floor_.has_value();
  }

  void count_rejected(SampleStatus status) noexcept {
    switch (status) {
      case SampleStatus::kRejectedNotFinite: ++stats_.rejected_not_finite; break;
      case SampleStatus::kRejectedOutOfRange: ++stats_.rejected_out_of_range; break;
      case SampleStatus::kRejectedTime: ++stats_.rejected_time; break;
      case SampleStatus::kSensorStuck: ++stats_.stuck; break;
      default: break;
    }
  }

  FloorEstimatorParams params_;
  SampleGuard guard_;
  LowPassFilter filter_, fast_filter_;
  WindowedVariance window_;
  FloorMixture mixture_;
  TransitionHistory history_;          ///< the low-passed samples of the transition in progress
  BandExit slow_exit_, fast_exit_;     ///< leaving the level's band, by the slow and the fast pressure
  double floor_arrival_s_ = 0.0;       ///< [s] t_arrival_s of the current floor (its t_end_s when not a transition's)
  FloorState state_ = FloorState::kUnknown;
  std::optional<int> floor_, from_floor_;
  Plateau plateau_, fast_plateau_;  ///< of the low-passed and of the fast pressure
  double drift_pa_ = 0.0, drift_rate_pa_per_s_ = 0.0, drift_ref_s_ = 0.0, anchored_at_s_ = 0.0;
  double last_stored_s_ = 0.0, last_accepted_s_ = 0.0, arrived_s_ = 0.0, last_on_level_s_ = 0.0;
  double local_level_pa_ = 0.0, local_level_weight_s_ = 0.0;
  double depart_t_s_ = 0.0, depart_pa_ = 0.0, last_slow_pa_ = 0.0, last_fast_pa_ = 0.0, longest_gap_s_ = 0.0;
  double block_t0_s_ = 0.0, block_t_sum_ = 0.0, block_pa_sum_ = 0.0, block_mean_t_s_ = 0.0, block_mean_pa_ = 0.0;
  std::size_t block_count_ = 0;
  double ride_pa_ = 0.0;  ///< [Pa] of the transition in progress covered at ride speed
  double speed_pa_per_s_ = 0.0, peak_speed_pa_per_s_ = 0.0, extreme_t_s_ = 0.0, extreme_pa_ = 0.0;
  double prev_t_s_ = 0.0, prev_pa_ = 0.0, prev2_t_s_ = 0.0, prev2_pa_ = 0.0, raw_noise_pa2_ = 0.0, mean_dt_s_ = 0.0;
  std::size_t noise_samples_ = 0, raw_count_ = 0, noise_outliers_in_row_ = 0;
  bool learning_ = false, gap_pending_ = false, gap_pending_before_settle_ = false, drift_uncertain_ = false;
  bool has_sample_ = false, has_block_ = false;
  FloorEstimatorStats stats_;
};

}  // namespace travkit::floors
