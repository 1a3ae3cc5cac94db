#pragma once
// Ready scripts for the floor detectors: paper 001's experiment (3 floors,
// 18 staircase traversals in 31 minutes, Sec. VI and Fig. 5), a 10-floor
// elevator session like its Fig. 6 (35 minutes, starting and ending on
// Floor 2), and an hour of walking one floor.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "travkit/sim/floors_trace_sim.hpp"
#include "travkit/sim/noise.hpp"

namespace travkit::sim {

namespace detail {

/// Fills the time left in a script with stays on the floors: each stay is
/// walk, stand, walk, of random length around `total_stay_s` / count.
inline std::vector<double> stay_lengths(std::size_t count, double total_stay_s, std::uint64_t seed) {
  NoiseSource noise(RangeNoise::none(), seed);
  std::vector<double> lengths(count);
  double sum = 0.0;
  for (double& l : lengths) sum += (l = 0.6 + 0.8 * noise.uniform());
  for (double& l : lengths) l *= total_stay_s / sum;
  return lengths;
}

inline void add_stay(FloorsTraceSpec& spec, double length_s) {
  spec.moves.push_back({MoveKind::kWalk, 0.45 * length_s, 0});
  spec.moves.push_back({MoveKind::kStand, 0.15 * length_s, 0});
  spec.moves.push_back({MoveKind::kWalk, 0.40 * length_s, 0});
}

/// A script visiting `levels` in order by `kind`, `total_s` long in all.
inline FloorsTraceSpec visit_levels(FloorsTraceSpec spec, const std::vector<int>& levels, MoveKind kind,
                                    double total_s) {
  spec.start_level = levels.front();
  double moving_s = 0.0;
  for (std::size_t k = 1; k < levels.size(); ++k) {
    if (kind == MoveKind::kStairs) {
      moving_s += stairs_duration_s(spec, levels[k - 1], levels[k]);
    } else {  // an upper bound (top speed everywhere) is close enough to size the stays
      const double d = std::abs(spec.level_heights_m[std::size_t(levels[k])] - spec.level_heights_m[std::size_t(levels[k - 1])]);
      moving_s += d / spec.elevator_speed_mps + 2.0 * spec.elevator_speed_mps / spec.elevator_accel_mps2 + 2.0 * spec.door_wait_s;
    }
  }
  const std::vector<double> stays = stay_lengths(levels.size(), std::max(60.0, total_s - moving_s), spec.seed + 101);
  spec.moves.clear();
  for (std::size_t k = 0; k < levels.size(); ++k) {
    if (k > 0) spec.moves.push_back({kind, 0.0, levels[k]});
    add_stay(spec, stays[k]);
  }
  return spec;
}

}  // namespace detail

/// Paper 001 Sec. VI: three floors explored for 31 minutes with 18
/// staircase traversals (two of them straight past the middle floor), every
/// floor revisited several times. The ground floor is taller (4.2 m) than
/// the next (3.5 m), as in most buildings.
[[nodiscard]] inline FloorsTraceSpec paper31_trace_spec(std::uint64_t seed = 1, double noise_pa = 3.0,
                                                        double drift_pa_per_hour = 0.0) {
  FloorsTraceSpec spec;
  spec.level_heights_m = {0.0, 4.2, 7.7};
  spec.pressure_noise_pa = noise_pa;
  spec.drift_pa_per_hour = drift_pa_per_hour;
  spec.seed = seed;
  const std::vector<int> levels = {0, 1, 2, 1, 0, 2, 1, 0, 1, 2, 0, 1, 2, 1, 0, 1, 2, 1, 0};
  return detail::visit_levels(spec, levels, MoveKind::kStairs, 31.0 * 60.0);
}

/// Paper 001 Fig. 6: 35 minutes across 10 floors (4 m storeys) by elevator,
/// starting and ending on Floor 2 (level 1), rides of 1 to 7 storeys.
[[nodiscard]] inline FloorsTraceSpec elevator10_trace_spec(std::uint64_t seed = 1, double noise_pa = 3.0,
                                                           double drift_pa_per_hour = 0.0) {
  FloorsTraceSpec spec;
  spec.level_heights_m.clear();
  for (int k = 0; k < 10; ++k) spec.level_heights_m.push_back(4.0 * k);
  spec.pressure_noise_pa = noise_pa;
  spec.drift_pa_per_hour = drift_pa_per_hour;
  spec.seed = seed;
  const std::vector<int> levels = {1, 5, 9, 3, 0, 7, 2, 1};
  return detail::visit_levels(spec, levels, MoveKind::kElevator, 35.0 * 60.0);
}

/// An hour (or `duration_s`) on one floor: walking with pauses, no change
/// of floor, so any transition reported is spurious.
[[nodiscard]] inline FloorsTraceSpec flat_walk_trace_spec(std::uint64_t seed = 1, double noise_pa = 3.0,
                                                          double drift_pa_per_hour = 0.0, double duration_s = 3600.0) {
  FloorsTraceSpec spec;
  spec.start_level = 1;
  spec.pressure_noise_pa = noise_pa;
  spec.drift_pa_per_hour = drift_pa_per_hour;
  spec.seed = seed;
  NoiseSource noise(RangeNoise::none(), seed + 202);
  for (double t = 0.0; t < duration_s;) {
    const double walk = 60.0 + 180.0 * noise.uniform(), stand = 10.0 + 50.0 * noise.uniform();
    spec.moves.push_back({MoveKind::kWalk, walk, 0});
    spec.moves.push_back({MoveKind::kStand, stand, 0});
    t += walk + stand;
  }
  return spec;
}

}  // namespace travkit::sim
