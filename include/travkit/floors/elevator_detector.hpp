#pragma once
// Elevator rides from the vertical acceleration (paper 001, Sec. V-D): a
// stationary user feels one acceleration pulse, a quiet cruise, and an
// opposite deceleration pulse; integrating twice between them gives the
// height. O(1) per sample except the pulse that starts a ride, which
// integrates the bounded pretrigger buffer once. Optionally the barometer
// cross-checks each ride.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "travkit/floors/elevator_params.hpp"
#include "travkit/floors/elevator_ride.hpp"
#include "travkit/floors/low_pass_filter.hpp"
#include "travkit/floors/pressure_altitude.hpp"
#include "travkit/floors/ride_barometer.hpp"
#include "travkit/floors/sample_guard.hpp"

namespace travkit::floors {

/// Barometric cross-check (optional, see RideBarometer): a ride whose
/// barometric height disagrees with the inertial one is dropped. Feed
/// pressure with update_pressure(), interleaved with update() in time order
/// on the same clock; without it, or when either end of a ride has no
/// pressure within baro_max_age_s, rides are reported unchecked.
class ElevatorDetector {
 public:
  /// \throw travkit::Error when `params` fail validate().
  explicit ElevatorDetector(const ElevatorParams& params = {})
      : params_((params.validate(), params)),
        guard_(params.max_gap_s, params.stuck_after_s, -params.max_abs_acceleration_mps2,
               params.max_abs_acceleration_mps2),
        smooth1_(params.smoothing_cutoff_hz), smooth2_(params.smoothing_cutoff_hz), fast_(params.activity_cutoff_hz),
        pretrigger_(static_cast<std::size_t>(std::ceil(params.pretrigger_s * params.max_sample_rate_hz)) + 2),
        barometer_(params) {}

  /// Forgets every sample, both streams, and the counts.
  void reset() noexcept {
    guard_.reset();
    restart_filters();
    has_sample_ = false;
    barometer_.reset();
    stats_ = {};
  }

  /// Optional barometer sample for the cross-check: `t_s` [s] on update()'s
  /// clock, `pressure_pa` [Pa] (see RideBarometer::update).
  SampleStatus update_pressure(double t_s, double pressure_pa) noexcept { return barometer_.update(t_s, pressure_pa); }

  /// One sample: `t_s` [s], vertical acceleration `acc_z_mps2` [m/s^2] (up positive, gravity in or out).
  ElevatorEstimate update(double t_s, double acc_z_mps2) noexcept {
    ElevatorEstimate out;
    double dt = 0.0;
    out.status = guard_.check(t_s, acc_z_mps2, dt);
    if (!is_accepted(out.status)) {
      ++stats_.rejected;
    } else {
      ++stats_.accepted;
      if (out.status == SampleStatus::kAcceptedAfterGap) {
        ++stats_.gaps;
        restart_filters();
        warm_from_s_ = t_s;
      }
      if (!has_sample_) {
        has_sample_ = true;
        baseline_ = acc_z_mps2;
        start_s_ = warm_from_s_ = t_s;
      }
      step(t_s, dt, acc_z_mps2, out);
    }
    out.phase = phase_;
    out.smoothed_mps2 = smooth2_.output();
    out.activity_mps2 = std::sqrt(activity2_);
    return out;
  }

  [[nodiscard]] const ElevatorParams& params() const noexcept { return params_; }
  [[nodiscard]] RidePhase phase() const noexcept { return phase_; }
  [[nodiscard]] double baseline_mps2() const noexcept { return baseline_; }
  [[nodiscard]] const ElevatorStats& stats() const noexcept { return stats_; }

 private:
  struct Held {
    double t_s, dt_s, raw, baseline;
    double pressure_pa;  // the smoothed pressure at t_s, NaN when none is fresh
  };


  void step(double t, double dt, double raw, ElevatorEstimate& out) noexcept {
    if (phase_ == RidePhase::kIdle) {
      // The resting value: a plain mean over the first time constant, then exponential.
      const double weight = std::max(-std::expm1(-dt / params_.baseline_time_constant_s), dt / std::max(t - start_s_, dt));
      if (dt > 0.0) baseline_ += weight * (raw - baseline_);
    }
    const double a = raw - baseline_;
    const double s = smooth2_.update(smooth1_.update(a, dt), dt);
    const double fast = a - fast_.update(a, dt);
    activity2_ += -std::expm1(-dt / params_.activity_time_constant_s) * (fast * fast - activity2_);
    const bool moving = activity2_ > params_.max_activity_mps2 * params_.max_activity_mps2;
    hold({t, dt, raw, baseline_, barometer_.fresh_pa(t)});

    if (phase_ == RidePhase::kIdle) {
      if (!moving && t - warm_from_s_ >= params_.pretrigger_s && std::abs(s) > params_.pulse_threshold_mps2) start_ride(t, s);
      return;
    }
    integrate(dt, raw - baseline_);
    if (moving) return drop(stats_.dropped_moving);
    if (t - ride_from_s_ > params_.max_ride_s) return drop(stats_.dropped_shape);
    const double along = s * sign_, thr = params_.pulse_threshold_mps2;
    switch (phase_) {
      case RidePhase::kAccelerating:
        if (along > thr) {
          if (t - pulse_from_s_ > params_.max_pulse_s) drop(stats_.dropped_shape);
        } else if (t - pulse_from_s_ < params_.min_pulse_s) {
          drop(stats_.dropped_shape);
        } else {
          enter(along < -thr ? RidePhase::kDecelerating : RidePhase::kCruising, t);
        }
        return;
      case RidePhase::kCruising:
        if (along < -thr) enter(RidePhase::kDecelerating, t);
        if (along > thr) enter(RidePhase::kAccelerating, t);  // a second push: still accelerating
        return;
      case RidePhase::kDecelerating:
        if (along >= -thr) {
          enter(t - pulse_from_s_ < params_.min_pulse_s ? RidePhase::kCruising : RidePhase::kSettling, t);
          decel_end_s_ = t;
        } else if (t - pulse_from_s_ > params_.max_pulse_s) {
          drop(stats_.dropped_shape);
        }
        return;
      case RidePhase::kSettling:
        if (along < -thr) {
          enter(RidePhase::kDecelerating, t);
        } else if (along > thr || t - pulse_from_s_ >= params_.settle_s) {
          out.ride = finish(t);
        }
        return;
      case RidePhase::kIdle: return;
    }
  }

  void hold(const Held& sample) noexcept {
    while (held_ > 0 &&
           (held_ == pretrigger_.size() || pretrigger_[first_].t_s < sample.t_s - params_.pretrigger_s)) {
      first_ = (first_ + 1) % pretrigger_.size();
      --held_;
    }
    pretrigger_[(first_ + held_) % pretrigger_.size()] = sample;
    ++held_;
  }

  /// Integrates the pretrigger buffer, so the ride starts at rest before the
  /// pulse rather than where the smoothed signal crossed the threshold. The
  /// resting value goes back to what it was then: the pulse's onset has
  /// leaked into it since, and the bias correction of finish() needs one
  /// constant bias over the whole integration.
  void start_ride(double t, double s) noexcept {
    sign_ = s > 0.0 ? 1.0 : -1.0;
    velocity_ = height_ = duration_ = 0.0;
    const Held& oldest = pretrigger_[first_];
    ride_from_s_ = oldest.t_s;
    ride_from_pa_ = oldest.pressure_pa;
    baseline_ = oldest.baseline;
    previous_a_ = oldest.raw - baseline_;
    for (std::size_t k = 1; k < held_; ++k) {
      const Held& h = pretrigger_[(first_ + k) % pretrigger_.size()];
      integrate(h.dt_s, h.raw - baseline_);
    }
    trigger_s_ = t;
    enter(RidePhase::kAccelerating, t);
  }

  void integrate(double dt, double a) noexcept {  // trapezoids, twice
    const double v = velocity_ + 0.5 * (previous_a_ + a) * dt;
    height_ += 0.5 * (velocity_ + v) * dt;
    velocity_ = v;
    duration_ += dt;
    previous_a_ = a;
  }

  void enter(RidePhase phase, double t) noexcept {
    phase_ = phase;
    pulse_from_s_ = t;
  }

  void drop(std::size_t& counter) noexcept {
    ++counter;
    phase_ = RidePhase::kIdle;
  }

  /// A constant bias b adds b T to the final speed and b T^2 / 2 to the
  /// height; the car is at rest at both ends, so the final speed measures b.
  /// At `t` the settle time has passed, so the pressure has stopped moving.
  std::optional<ElevatorRide> finish(double t) noexcept {
    phase_ = RidePhase::kIdle;
    const double height = height_ - 0.5 * velocity_ * duration_;
    if (std::abs(height) < params_.min_ride_height_m) {
      ++stats_.dropped_low;
      return std::nullopt;
    }
    const double delay = 2.0 * smooth1_.time_constant_s();
    ElevatorRide ride{std::max(ride_from_s_, trigger_s_ - delay), decel_end_s_ - delay, height, std::nullopt};
    const double end_pa = barometer_.fresh_pa(t);
    if (std::isfinite(ride_from_pa_) && std::isfinite(end_pa)) {
      const double baro_m = height_difference_m(ride_from_pa_, end_pa);
      ride.barometric_height_m = baro_m;
      if (!barometer_.agrees(baro_m, height)) {
        ++stats_.dropped_barometer;
        return std::nullopt;
      }
    }
    ++stats_.rides;
    return ride;
  }

  void restart_filters() noexcept {
    smooth1_.reset();
    smooth2_.reset();
    fast_.reset();
    activity2_ = 0.0;
    first_ = held_ = 0;
    phase_ = RidePhase::kIdle;
  }

  ElevatorParams params_;
  SampleGuard guard_;
  LowPassFilter smooth1_, smooth2_, fast_;
  std::vector<Held> pretrigger_;
  std::size_t first_ = 0, held_ = 0;
  RidePhase phase_ = RidePhase::kIdle;
  double baseline_ = 0.0, activity2_ = 0.0, sign_ = 1.0;
  double velocity_ = 0.0, height_ = 0.0, duration_ = 0.0, previous_a_ = 0.0;
  double start_s_ = 0.0, warm_from_s_ = 0.0, ride_from_s_ = 0.0, trigger_s_ = 0.0, pulse_from_s_ = 0.0,
         decel_end_s_ = 0.0;
  bool has_sample_ = false;
  RideBarometer barometer_;
  double ride_from_pa_ = std::nan("");  // [Pa] smoothed pressure where the ride's integration began
  ElevatorStats stats_;
};

}  // namespace travkit::floors
