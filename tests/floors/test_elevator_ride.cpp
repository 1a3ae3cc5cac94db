#include "travkit/floors/elevator_ride.hpp"

#include <catch2/catch.hpp>

using travkit::floors::ElevatorEstimate;
using travkit::floors::ElevatorRide;
using travkit::floors::RidePhase;

TEST_CASE("a default ride estimate is idle and unchecked", "[floors][ride]") {
  const ElevatorEstimate e;
  CHECK(e.phase == RidePhase::kIdle);
  CHECK_FALSE(e.ride);
  CHECK_FALSE(ElevatorRide{}.barometric_height_m);
}
