#include "travkit/localization/hybrid_pose.hpp"

#include <catch2/catch.hpp>

#include <limits>

using travkit::Pose2;
using travkit::localization::AttitudeHeightEstimate;
using travkit::localization::BufferResult;
using travkit::localization::HybridPose;
using travkit::localization::HybridPoseParams;
using travkit::localization::LookupStatus;
using travkit::localization::Pose2Estimate;

namespace {
Pose2Estimate planar(double stamp, double x, double y, double yaw, double variance = 0.01) {
  return {stamp, Pose2{x, y, yaw}, variance * Eigen::Matrix3d::Identity()};
}
AttitudeHeightEstimate attitude(double stamp, double z, double roll, double pitch, double variance = 1e-4) {
  AttitudeHeightEstimate e;
  e.stamp = stamp;
  e.z = z;
  e.roll = roll;
  e.pitch = pitch;
  e.covariance = variance * Eigen::Matrix3d::Identity();
  return e;
}
}  // namespace

TEST_CASE("HybridPose joins x, y, yaw and z, roll, pitch into one 6-DOF pose with a block covariance",
          "[localization][hybrid]") {
  HybridPose hybrid;
  Pose2Estimate p = planar(1.0, 2.0, 3.0, 0.5);
  p.covariance(0, 2) = p.covariance(2, 0) = 0.002;  // x-yaw correlation
  REQUIRE(hybrid.add(p) == BufferResult::kAppended);
  REQUIRE(hybrid.add(attitude(1.0, 0.3, 0.05, -0.04)) == BufferResult::kAppended);
  const auto pose = hybrid.pose_at(1.0);
  REQUIRE(pose);
  const Eigen::Vector3d rpy = travkit::roll_pitch_yaw(pose->pose.linear());
  CHECK(pose->pose.translation().isApprox(Eigen::Vector3d(2.0, 3.0, 0.3)));
  CHECK(rpy.isApprox(Eigen::Vector3d(0.05, -0.04, 0.5)));
  CHECK(pose->covariance(0, 0) == 0.01);
  CHECK(pose->covariance(0, 5) == 0.002);  // x-yaw lands at (x, yaw) of the 6-DOF order
  CHECK(pose->covariance(5, 0) == 0.002);
  CHECK(pose->covariance(2, 2) == 1e-4);
  CHECK(pose->covariance(3, 3) == 1e-4);
  CHECK(pose->covariance(0, 2) == 0.0);  // independent sources
  CHECK(pose->covariance == pose->covariance.transpose());
}

TEST_CASE("HybridPose interpolates each source to the cloud stamp, across the yaw cut", "[localization][hybrid]") {
  HybridPose hybrid;
  hybrid.add(planar(0.0, 0.0, 0.0, 3.0, 0.01));
  hybrid.add(planar(0.2, 1.0, -1.0, -3.0, 0.03));  // yaw crossed +-pi going counter-clockwise
  for (int k = 0; k <= 10; ++k) hybrid.add(attitude(0.01 * 3 * k, 0.1 * k, 0.01 * k, -0.02 * k));
  const auto p = hybrid.planar_at(0.05);
  REQUIRE(p);
  CHECK(p->pose.x == Approx(0.25));
  CHECK(p->pose.y == Approx(-0.25));
  CHECK(p->pose.yaw == Approx(3.0 + 0.25 * (2.0 * travkit::kPi<double> - 6.0)));
  CHECK(p->covariance(1, 1) == Approx(0.015));
  CHECK(p->stamp == 0.05);
  const auto a = hybrid.attitude_at(0.05);
  REQUIRE(a);
  CHECK(a->z == Approx(0.05 / 0.03 * 0.1));
  CHECK(a->roll == Approx(0.05 / 0.03 * 0.01));
  const auto pose = hybrid.pose_at(0.05);
  REQUIRE(pose);
  CHECK(pose->stamp == 0.05);
  CHECK(pose->pose.translation().z() == Approx(a->z));
}

TEST_CASE("HybridPose refuses stamps outside the buffered span, across gaps and before any estimate",
          "[localization][hybrid]") {
  HybridPoseParams params;
  params.max_gap_s = 0.3;
  params.max_extrapolation_s = 0.05;
  HybridPose hybrid(params);
  LookupStatus why = LookupStatus::kOk;
  CHECK_FALSE(hybrid.pose_at(1.0, &why));
  CHECK(why == LookupStatus::kEmpty);
  hybrid.add(planar(1.0, 0.0, 0.0, 0.0));
  hybrid.add(planar(1.2, 1.0, 0.0, 0.0));
  hybrid.add(planar(2.0, 2.0, 0.0, 0.0));  // 0.8 s after the last: a gap
  hybrid.add(attitude(0.0, 0.0, 0.0, 0.0));
  hybrid.add(attitude(3.0, 0.0, 0.0, 0.0));
  CHECK_FALSE(hybrid.attitude_at(1.5, &why));
  CHECK(why == LookupStatus::kGap);
  hybrid.add(attitude(1.5, 0.2, 0.0, 0.0));
  CHECK_FALSE(hybrid.pose_at(1.5, &why));
  CHECK(why == LookupStatus::kGap);  // the planar source has the gap now
  CHECK_FALSE(hybrid.pose_at(0.9, &why));
  CHECK(why == LookupStatus::kTooOld);
  CHECK_FALSE(hybrid.pose_at(2.1, &why));
  CHECK(why == LookupStatus::kTooNew);
  // Within max_extrapolation_s the end estimate is held, not extrapolated.
  const auto held = hybrid.planar_at(2.04, &why);
  REQUIRE(held);
  CHECK(why == LookupStatus::kOk);
  CHECK(held->pose.x == 2.0);
  CHECK(held->stamp == 2.04);
  hybrid.add(attitude(1.0, 0.1, 0.0, 0.0));
  hybrid.add(attitude(1.2, 0.1, 0.0, 0.0));
  CHECK(hybrid.pose_at(1.1, &why));
  CHECK(why == LookupStatus::kOk);
  REQUIRE_THROWS_WITH(HybridPose(HybridPoseParams{1, 0.5, 0.0}), Catch::Contains("buffer_size"));
  REQUIRE_THROWS_WITH(HybridPose(HybridPoseParams{8, 0.0, 0.0}), Catch::Contains("max_gap_s"));
}

TEST_CASE("HybridPose buffers are bounded, sort out-of-order input and drop non-finite input", "[localization][hybrid]") {
  HybridPoseParams params;
  params.buffer_size = 4;
  HybridPose hybrid(params);
  CHECK(hybrid.add(planar(1.0, 1.0, 0.0, 0.0)) == BufferResult::kAppended);
  CHECK(hybrid.add(planar(1.2, 1.2, 0.0, 0.0)) == BufferResult::kAppended);
  CHECK(hybrid.add(planar(1.1, 1.1, 0.0, 0.0)) == BufferResult::kInserted);
  CHECK(hybrid.add(planar(1.1, 5.0, 0.0, 0.0)) == BufferResult::kReplaced);
  CHECK(hybrid.add(planar(1.3, 1.3, 0.0, 0.0)) == BufferResult::kAppended);
  CHECK(hybrid.planar_size() == 4);
  CHECK(hybrid.add(planar(0.5, 0.5, 0.0, 0.0)) == BufferResult::kRejectedTooOld);
  CHECK(hybrid.add(planar(1.4, 1.4, 0.0, 0.0)) == BufferResult::kAppended);  // drops 1.0
  CHECK(hybrid.planar_size() == 4);
  LookupStatus why = LookupStatus::kOk;
  CHECK_FALSE(hybrid.planar_at(1.05, &why));
  CHECK(why == LookupStatus::kTooOld);
  CHECK(hybrid.planar_at(1.15)->pose.x == Approx(0.5 * (5.0 + 1.2)));
  CHECK(hybrid.planar_at(1.35)->pose.x == Approx(1.35));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(hybrid.add(planar(nan, 0.0, 0.0, 0.0)) == BufferResult::kRejectedNonFinite);
  CHECK(hybrid.add(planar(2.0, 0.0, nan, 0.0)) == BufferResult::kRejectedNonFinite);
  CHECK(hybrid.add(attitude(2.0, 0.0, 0.0, 0.0, nan)) == BufferResult::kRejectedNonFinite);
  CHECK(hybrid.planar_size() == 4);
  CHECK(hybrid.attitude_size() == 0);
  hybrid.clear();
  CHECK(hybrid.planar_size() == 0);
}

TEST_CASE("HybridPose interpolates huge finite estimates without overflowing", "[localization][hybrid]") {
  // Found by fuzz_hybrid_pose: x = -1e308 and 1e308 10 ms apart gave
  // a + t (b - a) = inf (and NaN at t = 0), angles 1e308 apart an inf yaw,
  // covariances near DBL_MAX an inf entry.
  const double big = 1e308, max = std::numeric_limits<double>::max();
  HybridPose hybrid;
  REQUIRE(hybrid.add(Pose2Estimate{0.00, Pose2{-big, big, big}, max * Eigen::Matrix3d::Ones()}) ==
          BufferResult::kAppended);
  REQUIRE(hybrid.add(Pose2Estimate{0.01, Pose2{big, -big, -big}, max * Eigen::Matrix3d::Ones()}) ==
          BufferResult::kAppended);
  REQUIRE(hybrid.add(attitude(0.00, -big, big, -big, max)) == BufferResult::kAppended);
  REQUIRE(hybrid.add(attitude(0.01, big, -big, big, max)) == BufferResult::kAppended);
  for (const double stamp : {0.0, 0.001, 0.003, 0.005, 0.007, 0.0099, 0.01}) {
    const auto pose = hybrid.pose_at(stamp);
    REQUIRE(pose);
    CHECK(pose->pose.matrix().allFinite());
    CHECK(pose->covariance.allFinite());
    const auto p = hybrid.planar_at(stamp);
    CHECK(p->pose.x >= -big);
    CHECK(p->pose.x <= big);
    CHECK(p->covariance(0, 1) == max);
    if (stamp > 0.0 && stamp < 0.01) {  // interpolated, not an end estimate held as it is
      CHECK(p->pose.yaw >= -travkit::kPi<double>);
      CHECK(p->pose.yaw < travkit::kPi<double>);
    }
  }
  // Ordinary values interpolate as before.
  hybrid.clear();
  hybrid.add(planar(1.0, 1.0, -2.0, 3.0));
  hybrid.add(planar(1.1, 2.0, -4.0, -3.0));
  hybrid.add(attitude(1.0, 0.0, 0.0, 0.0));
  hybrid.add(attitude(1.1, 0.0, 0.0, 0.0));
  const auto mid = hybrid.planar_at(1.05);
  CHECK(mid->pose.x == Approx(1.5));
  CHECK(mid->pose.y == Approx(-3.0));
  CHECK(std::abs(mid->pose.yaw) == Approx(travkit::kPi<double>).margin(1e-9));  // across the cut, not through 0
}
