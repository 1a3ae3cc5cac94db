#include "travkit/mapping/pose_history.hpp"

#include <catch2/catch.hpp>

#include <limits>

using travkit::Pose2;
using travkit::mapping::PoseHistory;

TEST_CASE("PoseHistory gives the newest pose at or before a time, within an age", "[mapping][pose_history]") {
  PoseHistory history(100.0, 1000);
  CHECK_FALSE(history.at(0.0, 10.0));
  for (int k = 0; k < 10; ++k) history.push(2.0 * k, Pose2{double(k), 0.0, 0.0});
  CHECK(history.at(4.0, 0.0)->x == 2.0);  // exactly at a sample
  CHECK(history.at(5.0, 1.0)->x == 2.0);  // between samples: the earlier one
  CHECK_FALSE(history.at(5.0, 0.5));      // ... unless it is too old
  CHECK_FALSE(history.at(-1.0, 10.0));    // before everything kept
  CHECK(history.at(1e6, std::numeric_limits<double>::infinity())->x == 9.0);
}

TEST_CASE("PoseHistory stays within its span and count", "[mapping][pose_history]") {
  PoseHistory by_time(10.0, 1000);
  for (int k = 0; k <= 100; ++k) by_time.push(k, Pose2{});
  CHECK(by_time.size() == 11);  // t = 90 .. 100
  CHECK(by_time.oldest_s() == 90.0);
  CHECK_FALSE(by_time.at(89.5, 1.0));

  PoseHistory by_count(1e6, 5);
  for (int k = 0; k < 50; ++k) by_count.push(k, Pose2{});
  CHECK(by_count.size() == 5);
  CHECK(by_count.oldest_s() == 45.0);
}

TEST_CASE("PoseHistory refuses times out of order and non-finite poses", "[mapping][pose_history]") {
  CHECK_THROWS_AS(PoseHistory(0.0, 10), travkit::Error);
  CHECK_THROWS_AS(PoseHistory(10.0, 0), travkit::Error);
  PoseHistory history(10.0, 10);
  history.push(1.0, Pose2{});
  CHECK_THROWS_WITH(history.push(1.0, Pose2{}), Catch::Contains("not after"));
  CHECK_THROWS_WITH(history.push(0.5, Pose2{}), Catch::Contains("not after"));
  CHECK_THROWS_AS(history.push(2.0, Pose2{std::numeric_limits<double>::infinity(), 0.0, 0.0}), travkit::Error);
  CHECK(history.size() == 1);
}
