#pragma once
// Barometer and vertical-accelerometer traces of a person moving through a
// building (standing, walking a floor, climbing stairs with landings, riding
// elevators), with seeded sensor noise, quantisation, timestamp jitter,
// weather drift, a hand-held phone's jitter, runs of missing samples, logs
// cut off mid-way, and phones that deliver high-passed "linear
// acceleration", and the ground truth of every change of floor.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/floors/pressure_altitude.hpp"
#include "travkit/sim/noise.hpp"

namespace travkit::sim {

enum class MoveKind { kStand, kWalk, kStairs, kElevator };

/// One step of a script: stand or walk for `duration_s`, or take the stairs
/// or an elevator to `to_level`.
struct Move {
  MoveKind kind = MoveKind::kStand;
  double duration_s = 0.0;  ///< [s] kStand and kWalk only, > 0
  int to_level = 0;         ///< kStairs and kElevator only: index into level_heights_m
};

struct FloorsTraceSpec {
  std::vector<double> level_heights_m = {0.0, 3.5, 7.0};  ///< [m] floor of each level above level 0, increasing
  int start_level = 0;
  std::vector<Move> moves;

  // Barometer.
  double pressure_rate_hz = 10.0;     ///< [Hz] mean sample rate, in (0, 1000]
  double timestamp_jitter = 0.1;      ///< each interval is the period times 1 +- this (uniform), in [0, 0.9]
  double pressure_noise_pa = 3.0;     ///< [Pa] white noise sigma, >= 0
  double quantisation_pa = 1.0;       ///< [Pa] output step (0: none), >= 0
  double base_pressure_pa = 101325.0; ///< [Pa] at level 0 at t = 0
  double drift_pa_per_hour = 0.0;     ///< [Pa/h] weather: linear change of the whole building's pressure
  /// [m] RMS height jitter of a hand-held phone (an Ornstein-Uhlenbeck
  /// process with hand_jitter_time_s), added to the barometer's height; 0: none.
  double hand_jitter_m = 0.0;
  double hand_jitter_time_s = 2.0;  ///< [s] correlation time of the hand's jitter, > 0
  /// Runs of missing barometer samples, written as NaN pressure:
  /// {start [s], length [s]} each.
  std::vector<std::pair<double, double>> nan_runs;
  /// [s] the log stops here, even mid-transition (0: at the end of the
  /// script). Truth keeps the transitions that started before it, ending
  /// at the cut (see TruthTransition::cut).
  double end_s = 0.0;
  double temperature_k = floors::kIndoorTemperatureK;  ///< [K] air column

  // Stairs: each storey is climbed in flights with flat landings between.
  double climb_rate_mps = 0.25;    ///< [m/s] vertical speed up a flight, > 0
  double descent_rate_mps = 0.30;  ///< [m/s] vertical speed down a flight, > 0
  int flights_per_storey = 2;      ///< half-landing stairs: 2, in [1, 10]
  double landing_s = 3.0;          ///< [s] walking across each landing, >= 0

  // Elevators: raised-cosine acceleration pulses, cruise at top speed.
  double elevator_accel_mps2 = 0.9;  ///< [m/s^2] peak acceleration, > 0
  double elevator_speed_mps = 1.6;   ///< [m/s] top speed, > 0
  double door_wait_s = 4.0;          ///< [s] standing in the car before and after the ride, >= 0

  // Vertical accelerometer (imu_rate_hz = 0: no IMU trace).
  double imu_rate_hz = 100.0;           ///< [Hz], in [0, 10000]
  double imu_noise_mps2 = 0.03;         ///< [m/s^2] white noise sigma
  double imu_bias_mps2 = 0.02;          ///< [m/s^2] constant bias
  bool imu_includes_gravity = true;     ///< true: readings are ~9.81 at rest
  /// [Hz] > 0: the phone delivers "linear acceleration", gravity removed by
  /// a first-order high-pass at this cut-off (it also takes the bias and,
  /// partly, the ride's pulses); 0: raw acceleration.
  double imu_high_pass_hz = 0.0;
  double step_frequency_hz = 1.8;       ///< [Hz] footsteps while walking or on stairs
  double step_amplitude_mps2 = 2.0;     ///< [m/s^2] vertical bounce of the walking gait

  std::uint64_t seed = 1;

  /// \throw travkit::Error naming the first field out of its range.
  void validate() const {
    using detail::throw_error;
    if (level_heights_m.empty()) throw_error("FloorsTraceSpec: level_heights_m must not be empty");
    for (std::size_t k = 1; k < level_heights_m.size(); ++k)
      if (!(level_heights_m[k] > level_heights_m[k - 1]) || !std::isfinite(level_heights_m[k]))
        throw_error("FloorsTraceSpec: level_heights_m must be finite and increasing (index ", k, ")");
    const int levels = static_cast<int>(level_heights_m.size());
    if (start_level < 0 || start_level >= levels)
      throw_error("FloorsTraceSpec: start_level = ", start_level, " must be in [0, ", levels, ")");
    for (const Move& m : moves) {
      const bool timed = m.kind == MoveKind::kStand || m.kind == MoveKind::kWalk;
      if (timed && !(m.duration_s > 0.0 && std::isfinite(m.duration_s)))
        throw_error("FloorsTraceSpec: a stand or walk move has duration_s = ", m.duration_s, ", must be > 0");
      if (!timed && (m.to_level < 0 || m.to_level >= levels))
        throw_error("FloorsTraceSpec: a move's to_level = ", m.to_level, " must be in [0, ", levels, ")");
    }
    if (!(pressure_rate_hz > 0.0 && pressure_rate_hz <= 1000.0))
      throw_error("FloorsTraceSpec: pressure_rate_hz = ", pressure_rate_hz, " must be in (0, 1000]");
    if (!(timestamp_jitter >= 0.0 && timestamp_jitter <= 0.9))
      throw_error("FloorsTraceSpec: timestamp_jitter = ", timestamp_jitter, " must be in [0, 0.9]");
    for (double v : {pressure_noise_pa, quantisation_pa, landing_s, door_wait_s, imu_noise_mps2, step_amplitude_mps2})
      if (!(v >= 0.0 && std::isfinite(v))) throw_error("FloorsTraceSpec: a noise, step or wait field is ", v, ", must be >= 0");
    for (double v : {climb_rate_mps, descent_rate_mps, elevator_accel_mps2, elevator_speed_mps, step_frequency_hz,
                     base_pressure_pa, temperature_k})
      if (!(v > 0.0 && std::isfinite(v))) throw_error("FloorsTraceSpec: a rate, speed or base field is ", v, ", must be > 0");
    if (!std::isfinite(drift_pa_per_hour) || !std::isfinite(imu_bias_mps2))
      throw_error("FloorsTraceSpec: drift_pa_per_hour and imu_bias_mps2 must be finite");
    if (flights_per_storey < 1 || flights_per_storey > 10)
      throw_error("FloorsTraceSpec: flights_per_storey = ", flights_per_storey, " must be in [1, 10]");
    if (!(hand_jitter_m >= 0.0 && std::isfinite(hand_jitter_m)) || !(hand_jitter_time_s > 0.0 && std::isfinite(hand_jitter_time_s)))
      throw_error("FloorsTraceSpec: hand_jitter_m must be >= 0 and hand_jitter_time_s > 0, both finite");
    for (const auto& run : nan_runs)
      if (!(std::isfinite(run.first) && run.second >= 0.0 && std::isfinite(run.second)))
        throw_error("FloorsTraceSpec: a NaN run {", run.first, ", ", run.second, "} needs a finite start and length >= 0");
    if (!(end_s >= 0.0 && std::isfinite(end_s))) throw_error("FloorsTraceSpec: end_s = ", end_s, " must be finite and >= 0");
    if (!(imu_high_pass_hz >= 0.0 && imu_high_pass_hz <= 100.0))
      throw_error("FloorsTraceSpec: imu_high_pass_hz = ", imu_high_pass_hz, " must be in [0, 100]");
    if (!(imu_rate_hz >= 0.0 && imu_rate_hz <= 10000.0))
      throw_error("FloorsTraceSpec: imu_rate_hz = ", imu_rate_hz, " must be in [0, 10000]");
  }
};

struct TimedValue {
  double t_s = 0.0;
  double value = 0.0;
};

/// A true change of floor: for stairs the first flight's start to the last
/// flight's end, for an elevator the car's motion.
struct TruthTransition {
  double t_start_s = 0.0, t_end_s = 0.0;
  MoveKind kind = MoveKind::kStairs;
  int from_level = 0, to_level = 0;
  double height_m = 0.0;  ///< [m] up positive
  /// The log stopped (FloorsTraceSpec::end_s) before the transition ended:
  /// t_end_s is the cut, height_m how far it had got, to_level the level it
  /// was heading for.
  bool cut = false;
};

/// A piece of the motion: flat (level >= 0), a stair flight, or a ride.
struct MotionSegment {
  double t0_s = 0.0, t1_s = 0.0, z0_m = 0.0, z1_m = 0.0;
  int level = -1;        ///< the level while on a floor, -1 while between floors
  bool walking = false;  ///< footsteps shake the accelerometer
  bool ride = false;     ///< an elevator profile; else z is linear in time
  double ride_speed_mps = 0.0, ride_ramp_s = 0.0;  ///< the ride's peak speed and acceleration time
};

struct FloorsTrace {
  std::vector<TimedValue> pressure;  ///< [s], [Pa]
  std::vector<TimedValue> acc_z;     ///< [s], [m/s^2] up positive
  std::vector<TruthTransition> transitions;
  std::vector<MotionSegment> segments;
  double duration_s = 0.0;

  /// The level at `t_s`, -1 between floors or outside the trace.
  [[nodiscard]] int level_at(double t_s) const noexcept {
    const auto it = std::upper_bound(segments.begin(), segments.end(), t_s,
                                     [](double t, const MotionSegment& s) { return t < s.t1_s; });
    return it == segments.end() || t_s < it->t0_s ? -1 : it->level;
  }
};

namespace detail {

/// Height [m], vertical speed and acceleration at `tau` [s] into a ride
/// segment: raised-cosine acceleration for ramp T, cruise, mirrored braking.
inline void ride_state(const MotionSegment& s, double tau, double& z, double& a) {
  const double total = s.t1_s - s.t0_s, ramp = s.ride_ramp_s, peak = 2.0 * s.ride_speed_mps / ramp;
  const double sign = s.z1_m >= s.z0_m ? 1.0 : -1.0, w = 2.0 * kPi<double> / ramp;
  const auto ramp_z = [&](double u) { return 0.5 * peak * (0.5 * u * u + (std::cos(w * u) - 1.0) / (w * w)); };
  const double distance = std::abs(s.z1_m - s.z0_m);
  if (tau < ramp) {
    z = ramp_z(tau);
    a = 0.5 * peak * (1.0 - std::cos(w * tau));
  } else if (tau <= total - ramp) {
    z = ramp_z(ramp) + s.ride_speed_mps * (tau - ramp);
    a = 0.0;
  } else {
    const double u = std::max(0.0, total - tau);
    z = distance - ramp_z(u);
    a = -0.5 * peak * (1.0 - std::cos(w * u));
  }
  z = s.z0_m + sign * z;
  a *= sign;
}

}  // namespace detail

/// [s] how long the stairs between two levels take under `spec`; 0 for
/// from == to (no flight, so no landing either).
[[nodiscard]] inline double stairs_duration_s(const FloorsTraceSpec& spec, int from, int to) {
  if (from == to) return 0.0;
  const double rate = to > from ? spec.climb_rate_mps : spec.descent_rate_mps;
  const int storeys = std::abs(to - from);
  const double height = std::abs(spec.level_heights_m[std::size_t(to)] - spec.level_heights_m[std::size_t(from)]);
  return height / rate + double(storeys * spec.flights_per_storey - 1) * spec.landing_s;
}

/// Lays the script out in time: the segments and the true transitions.
inline void build_motion(const FloorsTraceSpec& spec, FloorsTrace& trace) {
  double t = 0.0;
  int level = spec.start_level;
  const auto height = [&](int l) { return spec.level_heights_m[std::size_t(l)]; };
  // A flat piece at height z_m: on level `at`, or on a landing (at = -1).
  const auto flat = [&](double duration, bool walking, int at, double z_m) {
    if (duration > 0.0) trace.segments.push_back({t, t + duration, z_m, z_m, at, walking, false, 0.0, 0.0});
    t += duration;
  };
  for (const Move& m : spec.moves) {
    if (m.kind == MoveKind::kStand || m.kind == MoveKind::kWalk) {
      flat(m.duration_s, m.kind == MoveKind::kWalk, level, height(level));
      continue;
    }
    if (m.to_level == level) continue;
    double start = t;
    const double z0 = height(level), z1 = height(m.to_level);
    if (m.kind == MoveKind::kStairs) {
      const int step = m.to_level > level ? 1 : -1;
      const double rate = step > 0 ? spec.climb_rate_mps : spec.descent_rate_mps;
      for (int l = level; l != m.to_level; l += step) {
        const double rise = (height(l + step) - height(l)) / spec.flights_per_storey;
        for (int f = 0; f < spec.flights_per_storey; ++f) {
          const double z = height(l) + rise * f, d = std::abs(rise) / rate;
          if (t > start) flat(spec.landing_s, true, -1, z);
          trace.segments.push_back({t, t + d, z, z + rise, -1, true, false, 0.0, 0.0});
          t += d;
        }
      }
    } else {
      flat(spec.door_wait_s, false, level, height(level));
      const double distance = std::abs(z1 - z0);
      double speed = spec.elevator_speed_mps, ramp = 2.0 * speed / spec.elevator_accel_mps2;
      if (distance < speed * ramp) {  // too short to reach top speed
        speed = std::sqrt(spec.elevator_accel_mps2 * distance / 2.0);
        ramp = 2.0 * speed / spec.elevator_accel_mps2;
      }
      const double d = distance / speed + ramp;
      start = t;
      trace.segments.push_back({t, t + d, z0, z1, -1, false, true, speed, ramp});
      t += d;
    }
    trace.transitions.push_back({start, t, m.kind, level, m.to_level, z1 - z0});
    level = m.to_level;
    if (m.kind == MoveKind::kElevator) flat(spec.door_wait_s, false, level, height(level));
  }
  trace.duration_s = t;
}

/// [m] height at `t_s` on the segment it falls in (the last one after the end).
[[nodiscard]] inline double height_at(const FloorsTrace& trace, double t_s) {
  if (trace.segments.empty()) return 0.0;
  const auto it = std::upper_bound(trace.segments.begin(), trace.segments.end(), t_s,
                                   [](double t, const MotionSegment& seg) { return t < seg.t1_s; });
  const MotionSegment& s = it == trace.segments.end() ? trace.segments.back() : *it;
  double z = s.z0_m, a = 0.0;
  if (s.ride) {
    detail::ride_state(s, std::clamp(t_s - s.t0_s, 0.0, s.t1_s - s.t0_s), z, a);
  } else if (s.t1_s > s.t0_s) {
    z = s.z0_m + (s.z1_m - s.z0_m) * std::clamp((t_s - s.t0_s) / (s.t1_s - s.t0_s), 0.0, 1.0);
  }
  return z;
}

/// The log stops at `end_s`: later transitions go, the one under way is cut.
inline void cut_trace(FloorsTrace& trace, double end_s) {
  if (!(end_s > 0.0 && end_s < trace.duration_s)) return;
  std::vector<TruthTransition> kept;
  for (TruthTransition t : trace.transitions) {
    if (t.t_start_s >= end_s) continue;
    if (t.t_end_s > end_s) {
      t.height_m = height_at(trace, end_s) - height_at(trace, t.t_start_s);
      t.t_end_s = end_s;
      t.cut = true;
    }
    kept.push_back(t);
  }
  trace.transitions = std::move(kept);
  trace.duration_s = end_s;
}

/// Simulates the script of `spec`. \throw travkit::Error when it fails validate().
[[nodiscard]] inline FloorsTrace simulate_floors_trace(const FloorsTraceSpec& spec) {
  spec.validate();
  FloorsTrace trace;
  build_motion(spec, trace);
  if (trace.segments.empty()) return trace;
  cut_trace(trace, spec.end_s);
  const auto sample = [&](double rate, std::uint64_t seed, auto&& value_at, std::vector<TimedValue>& out) {
    NoiseSource noise(RangeNoise::none(), seed);
    out.reserve(static_cast<std::size_t>(trace.duration_s * rate) + 2);
    std::size_t segment = 0;
    for (double t = 0.0; t < trace.duration_s;
         t += (1.0 + spec.timestamp_jitter * (2.0 * noise.uniform() - 1.0)) / rate) {
      while (t >= trace.segments[segment].t1_s && segment + 1 < trace.segments.size()) ++segment;
      const MotionSegment& s = trace.segments[segment];
      double z = s.z0_m, a = 0.0;
      if (s.ride) {
        detail::ride_state(s, t - s.t0_s, z, a);
      } else if (s.t1_s > s.t0_s) {
        z = s.z0_m + (s.z1_m - s.z0_m) * std::clamp((t - s.t0_s) / (s.t1_s - s.t0_s), 0.0, 1.0);
      }
      out.push_back({t, value_at(t, s, z, a, noise)});
    }
  };
  // The hand's jitter: its own stream, so traces without it draw as before.
  NoiseSource hand(RangeNoise::none(), spec.seed + 13);
  double jitter_m = 0.0, last_t = 0.0;
  sample(spec.pressure_rate_hz, spec.seed,
         [&](double t, const MotionSegment&, double z, double, NoiseSource& noise) {
           if (spec.hand_jitter_m > 0.0) {
             const double keep = std::exp(-(t - last_t) / spec.hand_jitter_time_s);
             jitter_m = keep * jitter_m + spec.hand_jitter_m * std::sqrt(1.0 - keep * keep) * hand.standard_normal();
             last_t = t;
           }
           const double base = spec.base_pressure_pa + spec.drift_pa_per_hour * t / 3600.0;
           double p = floors::pressure_at_height_pa(base, z + jitter_m, spec.temperature_k) +
                      spec.pressure_noise_pa * noise.standard_normal();
           if (spec.quantisation_pa > 0.0) p = std::round(p / spec.quantisation_pa) * spec.quantisation_pa;
           for (const auto& run : spec.nan_runs)
             if (t >= run.first && t < run.first + run.second) p = std::numeric_limits<double>::quiet_NaN();
           return p;
         },
         trace.pressure);
  if (spec.imu_rate_hz > 0.0) {
    const double phase = 2.0 * kPi<double> * NoiseSource(RangeNoise::none(), spec.seed + 7).uniform();
    sample(spec.imu_rate_hz, spec.seed ^ 0x9E3779B97F4A7C15ull,
           [&](double t, const MotionSegment& s, double, double a, NoiseSource& noise) {
             const double w = 2.0 * kPi<double> * spec.step_frequency_hz * t + phase;
             const double gait = s.walking ? spec.step_amplitude_mps2 * (std::sin(w) + 0.3 * std::sin(2.0 * w + 1.0)) : 0.0;
             return a + gait + spec.imu_bias_mps2 + spec.imu_noise_mps2 * noise.standard_normal() +
                    (spec.imu_includes_gravity ? floors::kStandardGravity : 0.0);
           },
           trace.acc_z);
    if (spec.imu_high_pass_hz > 0.0) {
      // y' = x' - y / tau, exact for a held input: what phones call linear acceleration.
      const double tau = 1.0 / (2.0 * kPi<double> * spec.imu_high_pass_hz);
      double y = 0.0, previous = trace.acc_z.empty() ? 0.0 : trace.acc_z.front().value, previous_t = 0.0;
      for (TimedValue& a : trace.acc_z) {
        y = std::exp(-(a.t_s - previous_t) / tau) * (y + a.value - previous);
        previous = a.value;
        previous_t = a.t_s;
        a.value = y;
      }
    }
  }
  return trace;
}

}  // namespace travkit::sim
