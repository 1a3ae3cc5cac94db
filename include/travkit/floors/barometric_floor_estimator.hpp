#pragma once
// Algorithm 1 of paper 001 (EstimateFloor): floors from a barometer, one
// call per pressure sample, O(1) per sample and in fixed memory, with the
// weather drift tracked so floors revisited hours later keep their ids.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>

#include "travkit/floors/floor_estimate.hpp"
#include "travkit/floors/floor_estimator_params.hpp"
#include "travkit/floors/floor_mixture.hpp"
#include "travkit/floors/low_pass_filter.hpp"
#include "travkit/floors/pressure_altitude.hpp"
#include "travkit/floors/sample_guard.hpp"
#include "travkit/floors/windowed_variance.hpp"

namespace travkit::floors {

/// The barometric Gaussian-mixture floor estimator. Rejected samples leave
/// every number untouched (see SampleGuard); nothing allocates after the
/// constructor. Weather drift: see docs/floors.md, "Drift".
class BarometricFloorEstimator {
 public:
  /// \throw travkit::Error when `params` fail validate().
  explicit BarometricFloorEstimator(const FloorEstimatorParams& params = {})
      : params_((params.validate(), params)),
        guard_(params.max_gap_s, params.stuck_after_s, params.min_pressure_pa, params.max_pressure_pa),
        filter_(params.low_pass_cutoff_hz), window_(params.window_s, params.window_capacity()),
        mixture_(params.max_floors) {}

  /// Forgets everything: floors, drift, filter and counts.
  void reset() noexcept {
    guard_.reset();
    filter_.reset();
    window_.clear();
    mixture_.clear();
    state_ = FloorState::kUnknown;
    floor_.reset();
    from_floor_.reset();
    quiet_since_s_.reset();
    drift_pa_ = drift_rate_pa_per_s_ = drift_ref_s_ = anchored_at_s_ = 0.0;
    stairs_start_s_ = last_stored_s_ = last_accepted_s_ = arrived_s_ = 0.0;
    learning_ = gap_pending_ = false;
    has_sample_ = has_raw_ = false;
    noise_samples_ = 0;
    last_raw_pa_ = raw_noise_pa2_ = mean_dt_s_ = 0.0;
    stats_ = {};
  }

  /// One pressure sample: `t_s` [s] (any epoch, increasing), `pressure_pa` [Pa].
  FloorEstimate update(double t_s, double pressure_pa) noexcept {
    FloorEstimate out;
    double dt_s = 0.0;
    out.status = guard_.check(t_s, pressure_pa, dt_s);
    if (is_accepted(out.status)) {
      ++stats_.accepted;
      if (out.status == SampleStatus::kAcceptedAfterGap) restart_after_gap();
      if (!has_sample_) anchored_at_s_ = drift_ref_s_ = t_s;
      has_sample_ = true;
      track_noise(pressure_pa, dt_s);
      const double filtered = filter_.update(pressure_pa, dt_s);
      if (window_.empty() || t_s - last_stored_s_ >= 1.0 / params_.max_history_rate_hz) {
        window_.push(t_s, filtered);
        last_stored_s_ = t_s;
      }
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

  [[nodiscard]] const FloorEstimatorParams& params() const noexcept { return params_; }
  [[nodiscard]] FloorState state() const noexcept { return state_; }
  [[nodiscard]] std::optional<int> floor() const noexcept { return floor_; }
  [[nodiscard]] const FloorMixture& mixture() const noexcept { return mixture_; }
  [[nodiscard]] const FloorEstimatorStats& stats() const noexcept { return stats_; }
  /// [Pa] RMS white noise of the raw samples, as measured so far (0 before two samples).
  [[nodiscard]] double noise_sigma_pa() const noexcept { return std::sqrt(raw_noise_pa2_); }
  /// [Pa^2] the variance that noise keeps after the LPF: sigma^2 alpha / (2 - alpha)
  /// for a first-order filter stepping alpha = 1 - exp(-dt / tau) at the mean dt.
  [[nodiscard]] double filtered_noise_pa2() const noexcept {
    const double alpha = -std::expm1(-mean_dt_s_ / filter_.time_constant_s());
    return raw_noise_pa2_ * alpha / (2.0 - alpha);
  }
  /// [Pa] the weather offset now: a floor's pressure is its mean_pa + drift_pa().
  [[nodiscard]] double drift_pa() const noexcept { return drift_at(last_accepted_s_); }
  /// [Pa/s] how fast the weather offset is moving, as tracked.
  [[nodiscard]] double drift_rate_pa_per_s() const noexcept { return drift_rate_pa_per_s_; }
  /// [m] height of floor `id` above floor 0 (the first found); NaN for an unknown id.
  [[nodiscard]] double height_above_first_m(int id) const noexcept {
    if (id < 0 || std::size_t(id) >= mixture_.floors().size()) return std::nan("");
    const double drift = drift_pa();
    return height_difference_m(mixture_[0].mean_pa + drift, mixture_[id].mean_pa + drift, params_.temperature_k);
  }

 private:
  /// Half the mean square of consecutive differences is the white-noise
  /// variance whatever the pressure does slowly; stairs are left out, where
  /// the climb itself adds (rate dt)^2 at low sample rates.
  void track_noise(double pressure_pa, double dt_s) noexcept {
    if (has_raw_ && dt_s > 0.0 && state_ != FloorState::kOnStairs) {
      // A plain mean until it has seen a time constant's worth, then exponential.
      ++noise_samples_;
      const double gain = std::max(-std::expm1(-dt_s / params_.noise_time_constant_s), 1.0 / double(noise_samples_));
      const double d = pressure_pa - last_raw_pa_;
      raw_noise_pa2_ += gain * (0.5 * d * d - raw_noise_pa2_);
      mean_dt_s_ += gain * (dt_s - mean_dt_s_);
    }
    last_raw_pa_ = pressure_pa;
    has_raw_ = true;
  }

  void step(double t_s, double dt_s, double filtered, FloorEstimate& out) noexcept {
    const double variance = window_.variance() - params_.noise_margin * filtered_noise_pa2();
    switch (state_) {
      case FloorState::kUnknown:
        if (window_.size() < 3 || window_.span_s() < 0.8 * params_.window_s) return;
        if (variance > params_.stairs_variance_pa2) {
          state_ = FloorState::kOnStairs;
          if (!from_floor_) stairs_start_s_ = t_s;
        } else {
          out.transition = arrive_on_floor(t_s);
        }
        return;
      case FloorState::kOnFloor:
        if (variance > params_.stairs_variance_pa2 && t_s - arrived_s_ >= params_.min_floor_dwell_s) {
          // walking into a stairwell
          state_ = FloorState::kOnStairs;
          from_floor_ = floor_;
          floor_.reset();
          stairs_start_s_ = t_s;
          learning_ = false;
        } else {
          update_floor(t_s, dt_s, filtered);
        }
        return;
      case FloorState::kOnStairs:
        if (!(variance < params_.floor_variance_pa2)) {
          quiet_since_s_.reset();
        } else if (!quiet_since_s_) {
          quiet_since_s_ = t_s;
        }
        if (quiet_since_s_ && t_s - *quiet_since_s_ >= params_.floor_hold_s) out.transition = arrive_on_floor(t_s);
        return;
    }
  }

  /// [Pa] the drift offset extrapolated to `t_s` with the tracked rate.
  [[nodiscard]] double drift_at(double t_s) const noexcept {
    return drift_pa_ + drift_rate_pa_per_s_ * (t_s - drift_ref_s_);
  }

  /// UpdateGM while steady; after the first visit's learning, the drift
  /// offset follows the current floor (the re-anchoring of docs/floors.md)
  /// through a critically damped tracker of offset and rate: weather drifts
  /// as a ramp for hours, and a tracker of the offset alone would lag it by
  /// rate * time constant, an error every new floor's mean would inherit.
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
    const double gain = -std::expm1(-dt_s / params_.drift_time_constant_s);  // ~ dt / T
    const double residual = relative - mixture_[id].mean_pa;
    const double max_rate = params_.max_drift_rate_pa_per_s;
    drift_pa_ = predicted + 2.0 * gain * residual;
    drift_rate_pa_per_s_ =
        std::clamp(drift_rate_pa_per_s_ + gain * residual / params_.drift_time_constant_s, -max_rate, max_rate);
    drift_ref_s_ = anchored_at_s_ = t_s;
  }

  /// The end of a transition (or of the warm-up): BestFloor, else NewGM.
  std::optional<FloorTransition> arrive_on_floor(double t_s) noexcept {
    const double drift_now = drift_at(t_s);
    const double mean = window_.mean() - drift_now;
    const double unanchored_s = t_s - anchored_at_s_;
    const double drift_sigma = params_.max_drift_rate_pa_per_s * unanchored_s;
    const FloorMatch match = mixture_.best_floor(mean, params_.min_floor_sigma_pa, drift_sigma * drift_sigma);
    const bool beyond = match.id < 0 || match.mahalanobis > params_.new_floor_mahalanobis;
    if (beyond && mixture_.full()) ++stats_.floors_refused;
    const bool is_new = beyond && !mixture_.full();
    int id = match.id;
    if (is_new) {
      id = mixture_.add_floor(mean, t_s);
      learning_ = params_.floor_learning_s > 0.0;
    } else {
      // A revisit measures the drift: a Kalman step whose prior sigma is
      // the drift possible since the last fix, whose measurement sigma is the floor's.
      const double prior = drift_sigma * drift_sigma;
      const double measured = std::max(mixture_[id].variance_pa2(), params_.min_floor_sigma_pa * params_.min_floor_sigma_pa);
      const double gain = prior / (prior + measured);
      drift_pa_ = drift_now + gain * (mean - mixture_[id].mean_pa);
      drift_ref_s_ = t_s;
      anchored_at_s_ = t_s - std::sqrt(1.0 - gain) * unanchored_s;
      learning_ = false;
    }
    state_ = FloorState::kOnFloor;
    floor_ = id;
    arrived_s_ = t_s;
    std::optional<FloorTransition> event;
    if (from_floor_ && *from_floor_ != id) {
      event = FloorTransition{stairs_start_s_, t_s, *from_floor_, id, is_new, gap_pending_,
                              height_difference_m(mixture_[*from_floor_].mean_pa + drift_now,
                                                  mixture_[id].mean_pa + drift_now, params_.temperature_k)};
      ++stats_.transitions;
    } else if (from_floor_) {
      ++stats_.returns_to_same_floor;
    }
    from_floor_.reset();
    quiet_since_s_.reset();
    gap_pending_ = false;
    return event;
  }

  /// After a gap nothing short-term is trusted: filter and window restart,
  /// the floor is unknown until the window is full again; floors and drift
  /// stay, and the drift's uncertainty has grown with the gap.
  void restart_after_gap() noexcept {
    ++stats_.gaps;
    filter_.reset();
    window_.clear();
    has_raw_ = false;  // the noise estimate stays; a difference across the gap is not noise
    if (state_ == FloorState::kOnFloor) {
      from_floor_ = floor_;
      stairs_start_s_ = last_accepted_s_;
    }
    state_ = FloorState::kUnknown;
    floor_.reset();
    quiet_since_s_.reset();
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
  LowPassFilter filter_;
  WindowedVariance window_;
  FloorMixture mixture_;
  FloorState state_ = FloorState::kUnknown;
  std::optional<int> floor_, from_floor_;
  std::optional<double> quiet_since_s_;  ///< [s] since when the variance is below the exit threshold on stairs
  double drift_pa_ = 0.0, drift_rate_pa_per_s_ = 0.0, drift_ref_s_ = 0.0, anchored_at_s_ = 0.0;
  double stairs_start_s_ = 0.0, last_stored_s_ = 0.0, last_accepted_s_ = 0.0, arrived_s_ = 0.0;
  double last_raw_pa_ = 0.0, raw_noise_pa2_ = 0.0, mean_dt_s_ = 0.0;
  std::size_t noise_samples_ = 0;
  bool learning_ = false, gap_pending_ = false, has_sample_ = false, has_raw_ = false;
  FloorEstimatorStats stats_;
};

}  // namespace travkit::floors
