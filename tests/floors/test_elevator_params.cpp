#include "travkit/floors/elevator_params.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using travkit::floors::ElevatorParams;

TEST_CASE("ElevatorParams rejects bad values naming the field", "[floors][params]") {
  REQUIRE_NOTHROW(ElevatorParams{}.validate());
  const auto fails = [](auto mutate, const char* field) {
    ElevatorParams p;
    mutate(p);
    REQUIRE_THROWS_WITH(p.validate(), Catch::Contains(field));
  };
  fails([](auto& p) { p.smoothing_cutoff_hz = 0.0; }, "smoothing_cutoff_hz");
  fails([](auto& p) { p.baseline_time_constant_s = 0.0; }, "baseline_time_constant_s");
  fails([](auto& p) { p.activity_cutoff_hz = -1.0; }, "activity_cutoff_hz");
  fails([](auto& p) { p.activity_time_constant_s = 100.0; }, "activity_time_constant_s");
  fails([](auto& p) { p.max_activity_mps2 = std::nan(""); }, "max_activity_mps2");
  fails([](auto& p) { p.pulse_threshold_mps2 = 0.0; }, "pulse_threshold_mps2");
  fails([](auto& p) { p.min_pulse_s = 11.0; }, "min_pulse_s");
  fails([](auto& p) { p.settle_s = -1.0; }, "settle_s");
  fails([](auto& p) { p.max_ride_s = 1.0; }, "max_ride_s");
  fails([](auto& p) { p.min_ride_height_m = -1.0; }, "min_ride_height_m");
  fails([](auto& p) { p.pretrigger_s = 0.5; }, "pretrigger_s");
  fails([](auto& p) { p.max_sample_rate_hz = 1.0; }, "max_sample_rate_hz");
  fails([](auto& p) { p.max_gap_s = 0.0; }, "max_gap_s");
  fails([](auto& p) { p.stuck_after_s = -1.0; }, "stuck_after_s");
  fails([](auto& p) { p.max_abs_acceleration_mps2 = 0.0; }, "max_abs_acceleration_mps2");
  fails([](auto& p) { p.baro_smoothing_cutoff_hz = 0.0; }, "baro_smoothing_cutoff_hz");
  fails([](auto& p) { p.baro_tolerance_m = std::nan(""); }, "baro_tolerance_m");
  fails([](auto& p) { p.baro_tolerance_ratio = -0.1; }, "baro_tolerance_ratio");
  fails([](auto& p) { p.baro_max_age_s = 0.0; }, "baro_max_age_s");
}
