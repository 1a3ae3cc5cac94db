#include "travkit/floors/ride_barometer.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using travkit::floors::ElevatorParams;
using travkit::floors::RideBarometer;
using travkit::floors::SampleStatus;

TEST_CASE("the smoothed pressure is fresh only near its last sample", "[floors][barometer]") {
  const ElevatorParams params;  // baro_max_age_s = 3
  RideBarometer barometer(params);
  CHECK(std::isnan(barometer.fresh_pa(0.0)));
  for (int k = 0; k <= 100; ++k) REQUIRE(travkit::floors::is_accepted(barometer.update(k * 0.1, 101000.0)));
  CHECK(barometer.fresh_pa(10.0) == Approx(101000.0));
  CHECK(barometer.fresh_pa(12.9) == Approx(101000.0));
  CHECK(std::isnan(barometer.fresh_pa(13.1)));  // too long after
  CHECK(std::isnan(barometer.fresh_pa(6.9)));   // too long before: the log was fed ahead of the accelerometer
  CHECK(barometer.update(11.0, std::nan("")) == SampleStatus::kRejectedNotFinite);
  CHECK(barometer.update(11.0, 2e5) == SampleStatus::kRejectedOutOfRange);
  CHECK(barometer.update(10.0, 101000.0) == SampleStatus::kRejectedTime);
  // A silence longer than the age restarts the smoothing at the new value.
  CHECK(barometer.update(20.0, 100900.0) == SampleStatus::kAcceptedAfterGap);
  CHECK(barometer.fresh_pa(20.0) == 100900.0);
  barometer.reset();
  CHECK(std::isnan(barometer.fresh_pa(20.0)));
}

TEST_CASE("agreement: an absolute tolerance plus a share of the height", "[floors][barometer]") {
  ElevatorParams params;
  params.baro_tolerance_m = 1.0;
  params.baro_tolerance_ratio = 0.25;
  const RideBarometer barometer(params);
  CHECK(barometer.agrees(4.0, 4.0));
  CHECK(barometer.agrees(2.0 + 1e-9, 4.0));  // 4 - 2 = 2 = 1 + 0.25 * 4
  CHECK_FALSE(barometer.agrees(1.9, 4.0));
  CHECK_FALSE(barometer.agrees(0.0, 1.5));   // no pressure change: not a ride of 1.5 m
  CHECK_FALSE(barometer.agrees(-8.0, 8.0));  // the wrong way
  CHECK_FALSE(barometer.agrees(std::nan(""), 8.0));
}
