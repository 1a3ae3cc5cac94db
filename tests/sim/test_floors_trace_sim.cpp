#include "travkit/sim/floors_trace_sim.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using travkit::sim::FloorsTraceSpec;
using travkit::sim::MoveKind;
using travkit::sim::simulate_floors_trace;

namespace {
FloorsTraceSpec one_of_each() {
  FloorsTraceSpec spec;
  spec.moves = {{MoveKind::kStand, 30.0, 0}, {MoveKind::kStairs, 0.0, 2}, {MoveKind::kWalk, 30.0, 0},
                {MoveKind::kElevator, 0.0, 0}, {MoveKind::kStand, 30.0, 0}};
  return spec;
}
}  // namespace

TEST_CASE("floor traces: timeline, truth and the same draws for the same seed", "[sim][floors]") {
  const FloorsTraceSpec spec = one_of_each();
  const auto trace = simulate_floors_trace(spec);
  REQUIRE(trace.transitions.size() == 2);
  const auto& stairs = trace.transitions[0];
  CHECK(stairs.kind == MoveKind::kStairs);
  CHECK(stairs.height_m == Approx(7.0));
  // 4 flights of 1.75 m at 0.25 m/s and 3 landings of 3 s.
  CHECK(stairs.t_end_s - stairs.t_start_s == Approx(7.0 / 0.25 + 3 * 3.0));
  CHECK(trace.transitions[1].height_m == Approx(-7.0));
  // Flights and landings climb monotonically from level 0 to level 2.
  double z = 0.0;
  for (const auto& segment : trace.segments) {
    if (segment.t0_s < stairs.t_start_s || segment.t1_s > stairs.t_end_s) continue;
    CHECK(segment.z0_m == Approx(z));
    CHECK(segment.z1_m >= segment.z0_m);
    CHECK(segment.z1_m <= 7.0 + 1e-9);
    z = segment.z1_m;
  }
  CHECK(z == Approx(7.0));
  CHECK(trace.level_at(10.0) == 0);
  CHECK(trace.level_at(stairs.t_start_s + 1.0) == -1);
  CHECK(trace.level_at(stairs.t_end_s + 5.0) == 2);
  CHECK(trace.level_at(trace.duration_s + 1.0) == -1);
  const auto again = simulate_floors_trace(spec);
  REQUIRE(again.pressure.size() == trace.pressure.size());
  for (std::size_t k = 0; k < trace.pressure.size(); k += 101) CHECK(again.pressure[k].value == trace.pressure[k].value);
  FloorsTraceSpec other = spec;
  other.seed = 2;
  CHECK(simulate_floors_trace(other).pressure[10].value != trace.pressure[10].value);
}

TEST_CASE("simulated pressure: hypsometric level, noise, quantisation, drift", "[sim][floors]") {
  FloorsTraceSpec spec;
  spec.moves = {{MoveKind::kStand, 3600.0, 0}};
  spec.start_level = 1;
  spec.pressure_noise_pa = 4.0;
  spec.quantisation_pa = 2.0;
  spec.drift_pa_per_hour = 100.0;
  spec.imu_rate_hz = 0.0;
  const auto trace = simulate_floors_trace(spec);
  CHECK(trace.acc_z.empty());
  double sum = 0.0, sum_sq = 0.0;
  for (const auto& s : trace.pressure) {
    REQUIRE(std::fmod(s.value, 2.0) == 0.0);
    const double expected = travkit::floors::pressure_at_height_pa(101325.0 + 100.0 * s.t_s / 3600.0, 3.5);
    sum += s.value - expected;
    sum_sq += (s.value - expected) * (s.value - expected);
  }
  const double n = double(trace.pressure.size());
  CHECK(n == Approx(36000.0).epsilon(0.01));
  CHECK(sum / n == Approx(0.0).margin(0.1));
  CHECK(std::sqrt(sum_sq / n) == Approx(std::sqrt(16.0 + 4.0 / 12.0)).epsilon(0.03));
}

TEST_CASE("simulated elevator acceleration integrates to the ride's height", "[sim][floors]") {
  FloorsTraceSpec spec = one_of_each();
  spec.imu_noise_mps2 = 0.0;
  spec.imu_bias_mps2 = 0.0;
  spec.timestamp_jitter = 0.0;
  spec.imu_rate_hz = 1000.0;
  const auto trace = simulate_floors_trace(spec);
  const auto& ride = trace.transitions[1];
  double v = 0.0, h = 0.0, previous = 0.0;
  for (std::size_t k = 1; k < trace.acc_z.size(); ++k) {
    const auto& s = trace.acc_z[k];
    if (s.t_s < ride.t_start_s - 1.0 || s.t_s > ride.t_end_s + 1.0) continue;
    const double a = s.value - travkit::floors::kStandardGravity, dt = s.t_s - trace.acc_z[k - 1].t_s;
    const double v_next = v + 0.5 * (previous + a) * dt;
    h += 0.5 * (v + v_next) * dt;
    v = v_next;
    previous = a;
  }
  CHECK(v == Approx(0.0).margin(1e-3));
  CHECK(h == Approx(ride.height_m).margin(0.01));
}

TEST_CASE("FloorsTraceSpec rejects bad scripts naming the field", "[sim][floors]") {
  FloorsTraceSpec spec;
  spec.moves = {{MoveKind::kStairs, 0.0, 3}};
  REQUIRE_THROWS_WITH(spec.validate(), Catch::Contains("to_level"));
  spec.moves = {{MoveKind::kWalk, -1.0, 0}};
  REQUIRE_THROWS_WITH(spec.validate(), Catch::Contains("duration_s"));
  spec.moves.clear();
  spec.level_heights_m = {0.0, 0.0};
  REQUIRE_THROWS_WITH(spec.validate(), Catch::Contains("level_heights_m"));
  spec = {};
  spec.pressure_rate_hz = 0.0;
  REQUIRE_THROWS_WITH(spec.validate(), Catch::Contains("pressure_rate_hz"));
}
