#include "travkit/floors/floor_estimator_params.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using travkit::floors::FloorEstimatorParams;

TEST_CASE("FloorEstimatorParams rejects bad values naming the field", "[floors][params]") {
  REQUIRE_NOTHROW(FloorEstimatorParams{}.validate());
  const auto fails = [](auto mutate, const char* field) {
    FloorEstimatorParams p;
    mutate(p);
    REQUIRE_THROWS_WITH(p.validate(), Catch::Contains(field));
  };
  fails([](auto& p) { p.low_pass_cutoff_hz = 0.0; }, "low_pass_cutoff_hz");
  fails([](auto& p) { p.window_s = std::nan(""); }, "window_s");
  fails([](auto& p) { p.stairs_variance_pa2 = -1.0; }, "stairs_variance_pa2");
  fails([](auto& p) { p.min_floor_dwell_s = 11.0; }, "min_floor_dwell_s");
  fails([](auto& p) { p.fast_cutoff_hz = 0.05; }, "fast_cutoff_hz");  // below the 0.1 Hz low-pass
  fails([](auto& p) { p.level_band_pa = 0.0; }, "level_band_pa");
  fails([](auto& p) { p.level_band_sigmas = -1.0; }, "level_band_sigmas");
  fails([](auto& p) { p.departure_pa = std::nan(""); }, "departure_pa");
  fails([](auto& p) { p.min_transition_speed_mps = 2.0; }, "min_transition_speed_mps");
  fails([](auto& p) { p.min_turn_height_m = -1.0; }, "min_turn_height_m");
  fails([](auto& p) { p.ride_speed_mps = 0.0; }, "ride_speed_mps");
  fails([](auto& p) { p.ride_share = 0.0; }, "ride_share");
  fails([](auto& p) { p.ride_min_height_m = 200.0; }, "ride_min_height_m");
  fails([](auto& p) { p.speed_span_s = 0.0; }, "speed_span_s");
  fails([](auto& p) { p.ride_stop_s = -1.0; }, "ride_stop_s");
  fails([](auto& p) { p.stairs_stop_min_s = 50.0; }, "stairs_stop_min_s");  // above stairs_stop_max_s
  fails([](auto& p) { p.stairs_stop_max_s = 1e4; }, "stairs_stop_max_s");
  fails([](auto& p) { p.noise_margin = -1.0; }, "noise_margin");
  fails([](auto& p) { p.noise_time_constant_s = 0.0; }, "noise_time_constant_s");
  fails([](auto& p) { p.new_floor_mahalanobis = 0.0; }, "new_floor_mahalanobis");
  fails([](auto& p) { p.min_floor_sigma_pa = 0.0; }, "min_floor_sigma_pa");
  fails([](auto& p) { p.floor_learning_s = -1.0; }, "floor_learning_s");
  fails([](auto& p) { p.max_floors = 0; }, "max_floors");
  fails([](auto& p) { p.drift_time_constant_s = 0.5; }, "drift_time_constant_s");
  fails([](auto& p) { p.max_drift_rate_pa_per_s = std::nan(""); }, "max_drift_rate_pa_per_s");
  fails([](auto& p) { p.temperature_k = 20.0; }, "temperature_k");
  fails([](auto& p) { p.max_history_rate_hz = 0.0; }, "max_history_rate_hz");
  fails([](auto& p) { p.max_gap_s = std::numeric_limits<double>::infinity(); }, "max_gap_s");
  fails([](auto& p) { p.stuck_after_s = 0.0; }, "stuck_after_s");
  fails([](auto& p) { p.min_pressure_pa = 2e5; }, "min_pressure_pa");
  FloorEstimatorParams p;
  p.stuck_after_s = std::numeric_limits<double>::infinity();
  REQUIRE_NOTHROW(p.validate());
  CHECK(p.window_capacity() == 202);
}
