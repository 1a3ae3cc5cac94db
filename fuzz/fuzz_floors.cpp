// floors::BarometricFloorEstimator and floors::ElevatorDetector over
// arbitrary (t, value) streams: NaN, inf, backwards or repeated times,
// gaps, stuck values, ramps and steps, and optionally parameters from the
// input (validate() may throw travkit::Error). Both are noexcept per
// sample; the documented invariants of every answer, and of finish() at
// the end of the stream, are checked.
//
// Input: u32 mask of FloorEstimatorParams fields and u32 mask of
// ElevatorParams fields taken as raw doubles (in declaration order), then
// records of one op byte: op & 3 selects the stream (0 pressure to the
// floor estimator, 1 acceleration to the elevator detector, 2 pressure to
// its barometer, 3 reset); op & 4 reads t and value as raw doubles, else
// i16 dt [ms] and i16 dv (0.1 Pa or 0.001 m/s^2) are added to that
// stream's last sample, (op >> 3) + 1 times.
#include <cmath>
#include <cstdint>
#include <optional>

#include "fuzz_input.hpp"
#include "travkit/floors/barometric_floor_estimator.hpp"
#include "travkit/floors/elevator_detector.hpp"

namespace {

using travkit::floors::BarometricFloorEstimator;
using travkit::floors::ElevatorDetector;
using travkit::floors::is_accepted;

travkit::floors::FloorEstimatorParams take_floor_params(travkit_fuzz::Input& in) {
  travkit::floors::FloorEstimatorParams p;
  const auto mask = in.take<std::uint32_t>();
  double* fields[] = {&p.low_pass_cutoff_hz, &p.window_s, &p.stairs_variance_pa2, &p.min_floor_dwell_s,
                      &p.noise_margin, &p.noise_time_constant_s, &p.fast_cutoff_hz, &p.level_band_pa,
                      &p.level_band_sigmas, &p.departure_pa, &p.min_transition_speed_mps,
                      &p.min_turn_height_m, &p.ride_speed_mps, &p.ride_share, &p.ride_min_height_m,
                      &p.speed_span_s, &p.ride_stop_s, &p.stairs_stop_min_s, &p.stairs_stop_max_s,
                      &p.new_floor_mahalanobis, &p.min_floor_sigma_pa, &p.floor_learning_s,
                      &p.drift_time_constant_s, &p.max_drift_rate_pa_per_s, &p.temperature_k,
                      &p.max_history_rate_hz, &p.max_gap_s, &p.stuck_after_s, &p.min_pressure_pa,
                      &p.max_pressure_pa};
  int bit = 0;
  for (double* f : fields) {
    if ((mask >> bit++) & 1u) *f = in.take<double>();
  }
  if ((mask >> bit) & 1u) p.max_floors = in.take<std::uint16_t>();
  return p;
}

travkit::floors::ElevatorParams take_elevator_params(travkit_fuzz::Input& in) {
  travkit::floors::ElevatorParams p;
  const auto mask = in.take<std::uint32_t>();
  double* fields[] = {&p.smoothing_cutoff_hz, &p.baseline_time_constant_s, &p.activity_cutoff_hz,
                      &p.activity_time_constant_s, &p.max_activity_mps2, &p.pulse_threshold_mps2,
                      &p.min_pulse_s, &p.max_pulse_s, &p.settle_s, &p.max_ride_s, &p.min_ride_height_m,
                      &p.pretrigger_s, &p.max_sample_rate_hz, &p.max_gap_s, &p.stuck_after_s,
                      &p.max_abs_acceleration_mps2, &p.baro_smoothing_cutoff_hz, &p.baro_tolerance_m,
                      &p.baro_tolerance_ratio, &p.baro_max_age_s};
  int bit = 0;
  for (double* f : fields) {
    if ((mask >> bit++) & 1u) *f = in.take<double>();
  }
  return p;
}

struct Stream {
  double t, value;
};

void check_transition(const BarometricFloorEstimator& e, const travkit::floors::FloorTransition& t) {
  using travkit_fuzz::check;
  const auto floors = static_cast<int>(e.mixture().floors().size());
  check(t.from_floor != t.to_floor);
  check(t.from_floor >= 0 && t.from_floor < floors && t.to_floor >= 0 && t.to_floor < floors);
  check(t.t_start_s <= t.t_end_s);
  check(std::isfinite(t.height_change_m) && std::isfinite(t.peak_speed_mps) && std::isfinite(t.average_speed_mps));
  check(!t.ended_by_gap || t.tentative);
}

void check_floor(const BarometricFloorEstimator& e, const travkit::floors::FloorEstimate& out, std::size_t updates) {
  using travkit::floors::FloorState;
  using travkit_fuzz::check;
  const auto& floors = e.mixture().floors();
  check(floors.size() <= e.params().max_floors);
  check(out.floor.has_value() == (out.state == FloorState::kOnFloor));
  if (out.floor) check(*out.floor >= 0 && std::size_t(*out.floor) < floors.size());
  if (out.transition) check_transition(e, *out.transition);
  // A turn back reports the arrival and leaves again on the same sample; a
  // long gap reports the transition it ended and restarts.
  if (out.transition && out.state == FloorState::kOnFloor) check(out.floor && *out.floor == out.transition->to_floor);
  const auto& s = e.stats();
  check(s.accepted + s.rejected_not_finite + s.rejected_out_of_range + s.rejected_time + s.stuck == updates);
}

void check_elevator(const ElevatorDetector& d, const travkit::floors::ElevatorEstimate& out, std::size_t updates) {
  using travkit_fuzz::check;
  check(d.stats().accepted + d.stats().rejected == updates);
  if (out.ride) {
    check(std::abs(out.ride->height_m) >= d.params().min_ride_height_m);
    check(out.phase == travkit::floors::RidePhase::kIdle);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  travkit_fuzz::Input in(data, size);
  const auto floor_params = take_floor_params(in);
  const auto elevator_params = take_elevator_params(in);
  std::optional<BarometricFloorEstimator> estimator;
  std::optional<ElevatorDetector> elevator;
  try {
    estimator.emplace(floor_params);
  } catch (const travkit::Error&) {
  }
  try {
    elevator.emplace(elevator_params);
  } catch (const travkit::Error&) {
  }
  if (!estimator && !elevator) return 0;

  Stream streams[3] = {{0.0, 101325.0}, {0.0, 9.81}, {0.0, 101325.0}};
  const double unit[3] = {0.1, 0.001, 0.1};
  std::size_t floor_updates = 0, elevator_updates = 0;
  while (in.remaining() > 0) {
    const std::uint8_t op = in.take<std::uint8_t>();
    const int target = op & 3;
    if (target == 3) {
      if ((op & 4u) != 0) {
        if (estimator) estimator->reset();
        floor_updates = 0;
      } else {
        if (elevator) elevator->reset();
        elevator_updates = 0;
      }
      continue;
    }
    Stream& s = streams[target];
    int repeat = 1;
    double dt = 0.0, dv = 0.0;
    if ((op & 4u) != 0) {
      s.t = in.take<double>();
      s.value = in.take<double>();
    } else {
      dt = in.take<std::int16_t>() * 1e-3;
      dv = in.take<std::int16_t>() * unit[target];
      repeat = (op >> 3) + 1;
    }
    for (int k = 0; k < repeat; ++k) {
      s.t += dt;
      s.value += dv;
      if (target == 0 && estimator) {
        const auto out = estimator->update(s.t, s.value);
        check_floor(*estimator, out, ++floor_updates);
      } else if (target == 1 && elevator) {
        const auto out = elevator->update(s.t, s.value);
        check_elevator(*elevator, out, ++elevator_updates);
      } else if (target == 2 && elevator) {
        (void)elevator->update_pressure(s.t, s.value);
      }
    }
  }
  if (estimator) {
    if (const auto last = estimator->finish()) {
      check_transition(*estimator, *last);
      travkit_fuzz::check(last->tentative);
      travkit_fuzz::check(estimator->state() == travkit::floors::FloorState::kOnFloor && estimator->floor() == last->to_floor);
    }
    travkit_fuzz::check(!estimator->finish());
    for (int id = -1; id <= int(estimator->mixture().floors().size()); ++id) (void)estimator->height_above_first_m(id);
    (void)estimator->drift_pa();
  }
  return 0;
}
