#include "travkit/floors/sample_guard.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using travkit::floors::SampleGuard;
using travkit::floors::SampleStatus;

TEST_CASE("sample guard sorts samples into documented statuses", "[floors][guard]") {
  SampleGuard guard(5.0, 60.0, 30000.0, 110000.0);
  double dt = -1.0;
  CHECK(guard.check(std::nan(""), 100000.0, dt) == SampleStatus::kRejectedNotFinite);
  CHECK(guard.check(0.0, std::numeric_limits<double>::infinity(), dt) == SampleStatus::kRejectedNotFinite);
  CHECK(guard.check(0.0, 10.0, dt) == SampleStatus::kRejectedOutOfRange);
  CHECK(guard.check(0.0, 100000.0, dt) == SampleStatus::kAccepted);
  CHECK(dt == 0.0);
  CHECK(guard.check(0.5, 100001.0, dt) == SampleStatus::kAccepted);
  CHECK(dt == 0.5);
  CHECK(guard.check(0.5, 100002.0, dt) == SampleStatus::kRejectedTime);  // duplicate
  CHECK(guard.check(0.2, 100002.0, dt) == SampleStatus::kRejectedTime);  // backwards
  CHECK(guard.check(0.6, 100002.0, dt) == SampleStatus::kAccepted);      // rejected ones left no mark
  CHECK(dt == Approx(0.1));
  CHECK(guard.check(100.0, 100003.0, dt) == SampleStatus::kAcceptedAfterGap);
  CHECK(dt == Approx(99.4));
}

TEST_CASE("an unchanged value is stuck after stuck_after_s; the first move restarts", "[floors][guard]") {
  SampleGuard guard(5.0, 10.0, 0.0, 1e6);
  double dt = 0.0;
  int stuck = 0;
  for (int k = 0; k <= 200; ++k) {
    const SampleStatus s = guard.check(k * 0.1, 5.0, dt);
    if (k * 0.1 < 10.0 - 1e-9) CHECK(s == SampleStatus::kAccepted);
    stuck += s == SampleStatus::kSensorStuck ? 1 : 0;
  }
  CHECK(stuck >= 100);
  CHECK(guard.check(20.2, 6.0, dt) == SampleStatus::kAcceptedAfterGap);
  CHECK(guard.check(20.3, 6.5, dt) == SampleStatus::kAccepted);
  SampleGuard never(5.0, std::numeric_limits<double>::infinity(), 0.0, 1e6);
  for (int k = 0; k < 1000; ++k) CHECK(never.check(k * 0.1, 5.0, dt) == SampleStatus::kAccepted);
}
