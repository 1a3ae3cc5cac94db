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
  fails([](auto& p) { p.floor_variance_pa2 = 20.0; }, "floor_variance_pa2");
  fails([](auto& p) { p.min_floor_dwell_s = 11.0; }, "min_floor_dwell_s");
  fails([](auto& p) { p.floor_hold_s = -1.0; }, "floor_hold_s");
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
