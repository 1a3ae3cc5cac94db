#include "travkit/sim/floors_trace_sim.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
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
  spec = {};
  spec.hand_jitter_time_s = 0.0;
  REQUIRE_THROWS_WITH(spec.validate(), Catch::Contains("hand_jitter"));
  spec = {};
  spec.nan_runs = {{10.0, -1.0}};
  REQUIRE_THROWS_WITH(spec.validate(), Catch::Contains("NaN run"));
  spec = {};
  spec.end_s = std::nan("");
  REQUIRE_THROWS_WITH(spec.validate(), Catch::Contains("end_s"));
  spec = {};
  spec.imu_high_pass_hz = -1.0;
  REQUIRE_THROWS_WITH(spec.validate(), Catch::Contains("imu_high_pass_hz"));
}

TEST_CASE("NaN runs blank the pressure they cover, and nothing else", "[sim][floors]") {
  FloorsTraceSpec spec = one_of_each();
  spec.nan_runs = {{40.0, 10.0}};
  const auto trace = simulate_floors_trace(spec);
  std::size_t blank = 0;
  for (const auto& s : trace.pressure) {
    const bool inside = s.t_s >= 40.0 && s.t_s < 50.0;
    CHECK(std::isnan(s.value) == inside);
    blank += inside ? 1 : 0;
  }
  CHECK(blank == Approx(10.0 * spec.pressure_rate_hz).margin(3.0));
}

TEST_CASE("a log cut mid-transition keeps the part before the cut, flagged", "[sim][floors]") {
  FloorsTraceSpec spec = one_of_each();
  const auto full = simulate_floors_trace(spec);
  REQUIRE(full.transitions.size() == 2);
  const auto& stairs = full.transitions[0];
  spec.end_s = 0.5 * (stairs.t_start_s + stairs.t_end_s);
  const auto cut = simulate_floors_trace(spec);
  REQUIRE(cut.transitions.size() == 1);
  CHECK(cut.transitions[0].cut);
  CHECK(cut.transitions[0].t_end_s == spec.end_s);
  CHECK(std::abs(cut.transitions[0].height_m) > 0.5);
  CHECK(std::abs(cut.transitions[0].height_m) < std::abs(stairs.height_m));
  CHECK(cut.duration_s == spec.end_s);
  CHECK(cut.pressure.back().t_s < spec.end_s);
}

TEST_CASE("hand jitter moves the pressure by its height, correlated over its time", "[sim][floors]") {
  FloorsTraceSpec spec;
  spec.moves = {{MoveKind::kStand, 600.0, 0}};
  spec.pressure_noise_pa = 0.0;
  spec.quantisation_pa = 0.0;
  spec.hand_jitter_m = 0.2;
  const auto trace = simulate_floors_trace(spec);
  double sum = 0.0, sum_sq = 0.0;
  for (const auto& s : trace.pressure) {
    sum += s.value;
    sum_sq += s.value * s.value;
  }
  const double n = double(trace.pressure.size());
  const double rms_pa = std::sqrt(std::max(0.0, sum_sq / n - (sum / n) * (sum / n)));
  CHECK(rms_pa == Approx(0.2 * 11.9).epsilon(0.3));  // about 12 Pa per metre near sea level
  // Neighbouring samples (0.1 s apart) move together: the jitter is a hand, not noise.
  double step_sq = 0.0;
  for (std::size_t k = 1; k < trace.pressure.size(); ++k)
    step_sq += std::pow(trace.pressure[k].value - trace.pressure[k - 1].value, 2);
  CHECK(std::sqrt(step_sq / (n - 1.0)) < 0.5 * rms_pa);
}

TEST_CASE("a high-passed linear acceleration stream has no gravity and loses the ride's speed", "[sim][floors]") {
  FloorsTraceSpec spec;
  spec.level_heights_m = {0.0, 20.0};
  spec.moves = {{MoveKind::kStand, 30.0, 0}, {MoveKind::kElevator, 0.0, 1}, {MoveKind::kStand, 30.0, 0}};
  spec.imu_noise_mps2 = 0.0;
  spec.imu_bias_mps2 = 0.0;
  const auto raw = simulate_floors_trace(spec);
  spec.imu_high_pass_hz = 0.1;
  const auto linear = simulate_floors_trace(spec);
  REQUIRE(raw.transitions.size() == 1);
  const double mid = 0.5 * (raw.transitions[0].t_start_s + raw.transitions[0].t_end_s);
  // Speed at mid-ride from integrating each stream (gravity taken off the raw one).
  const auto speed_at = [mid](const travkit::sim::FloorsTrace& trace, double offset) {
    double v = 0.0, last = 0.0;
    for (const auto& a : trace.acc_z) {
      if (a.t_s > mid) break;
      v += (a.value - offset) * (a.t_s - last);
      last = a.t_s;
    }
    return v;
  };
  for (const auto& a : linear.acc_z) CHECK(std::abs(a.value) < 2.0);  // no 9.81 in it
  const double cruise = speed_at(raw, travkit::floors::kStandardGravity);
  CHECK(cruise == Approx(spec.elevator_speed_mps).epsilon(0.05));
  CHECK(std::abs(speed_at(linear, 0.0)) < 0.3 * cruise);  // what a phone's linear acceleration cannot give
}
