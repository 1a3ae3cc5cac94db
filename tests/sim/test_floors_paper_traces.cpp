#include "travkit/sim/floors_paper_traces.hpp"

#include <catch2/catch.hpp>

#include <set>

using travkit::sim::MoveKind;

TEST_CASE("paper 001's trace: 3 floors, 18 staircase traversals, 31 minutes", "[sim][floors]") {
  auto spec = travkit::sim::paper31_trace_spec(3, 5.0, 100.0);
  spec.imu_rate_hz = 0.0;
  const auto trace = travkit::sim::simulate_floors_trace(spec);
  CHECK(trace.duration_s == Approx(31.0 * 60.0).margin(1.0));
  REQUIRE(trace.transitions.size() == 18);
  std::set<int> levels;
  for (const auto& t : trace.transitions) {
    CHECK(t.kind == MoveKind::kStairs);
    levels.insert(t.to_level);
  }
  CHECK(levels == std::set<int>{0, 1, 2});
  CHECK(spec.pressure_noise_pa == 5.0);
}

TEST_CASE("the 10-floor elevator trace starts and ends on Floor 2", "[sim][floors]") {
  const auto spec = travkit::sim::elevator10_trace_spec();
  const auto trace = travkit::sim::simulate_floors_trace(spec);
  CHECK(spec.level_heights_m.size() == 10);
  CHECK(trace.duration_s == Approx(35.0 * 60.0).epsilon(0.03));
  REQUIRE(trace.transitions.size() == 7);
  CHECK(trace.transitions.front().from_level == 1);
  CHECK(trace.transitions.back().to_level == 1);
  for (const auto& t : trace.transitions) CHECK(t.kind == MoveKind::kElevator);
}

TEST_CASE("the flat walk stays on one floor for an hour", "[sim][floors]") {
  auto spec = travkit::sim::flat_walk_trace_spec(2);
  spec.imu_rate_hz = 0.0;
  const auto trace = travkit::sim::simulate_floors_trace(spec);
  CHECK(trace.duration_s >= 3600.0);
  CHECK(trace.transitions.empty());
}
