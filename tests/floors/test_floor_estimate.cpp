#include "travkit/floors/floor_estimate.hpp"

#include <catch2/catch.hpp>

using travkit::floors::FloorEstimate;
using travkit::floors::FloorEstimatorStats;
using travkit::floors::FloorState;

TEST_CASE("a default estimate says nothing is known yet", "[floors][estimate]") {
  const FloorEstimate e;
  CHECK(e.state == FloorState::kUnknown);
  CHECK_FALSE(e.floor);
  CHECK_FALSE(e.transition);
  const FloorEstimatorStats st;
  CHECK(st.accepted + st.gaps + st.transitions + st.floors_refused == 0);
}
