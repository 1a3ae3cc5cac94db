#include "travkit/core/pose.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <type_traits>

using travkit::kPi;

TEST_CASE("make_pose and roll_pitch_yaw are inverse", "[core][pose]") {
  for (double roll : {-1.0, -0.2, 0.0, 0.3, 1.2}) {
    for (double pitch : {-1.4, -0.5, 0.0, 0.7, 1.4}) {
      for (double yaw : {-3.0, -1.0, 0.0, 2.0, 3.1}) {
        const auto T = travkit::make_pose<double>(1, 2, 3, roll, pitch, yaw);
        const Eigen::Vector3d rpy = travkit::roll_pitch_yaw(T.linear());
        REQUIRE(rpy.x() == Approx(roll).margin(1e-9));
        REQUIRE(rpy.y() == Approx(pitch).margin(1e-9));
        REQUIRE(rpy.z() == Approx(yaw).margin(1e-9));
      }
    }
  }
}

TEST_CASE("T_parent_child maps child points into the parent frame", "[core][pose]") {
  // A sensor 0.4 m above the base, yawed 90 deg left: its +x is the base's +y.
  const travkit::Pose3f T_base_sensor = travkit::make_pose<float>(0, 0, 0.4f, 0, 0, kPi<float> / 2);
  const Eigen::Vector3f p_base = T_base_sensor * Eigen::Vector3f(2, 0, 0);
  CHECK(p_base.isApprox(Eigen::Vector3f(0, 2, 0.4f), 1e-6f));
}

TEST_CASE("Pose2 composition, inverse and transform agree with 3D poses", "[core][pose]") {
  const travkit::Pose2 a{1.0, -2.0, 0.5};
  const travkit::Pose2 b{0.3, 0.7, -2.9};
  const travkit::Pose2 ab = a * b;
  const Eigen::Isometry3d ab3 = a.to_pose3() * b.to_pose3();
  CHECK(ab.x == Approx(ab3.translation().x()));
  CHECK(ab.y == Approx(ab3.translation().y()));
  CHECK(ab.yaw == Approx(travkit::roll_pitch_yaw(ab3.linear()).z()));

  const travkit::Pose2 identity = a * a.inverse();
  CHECK(identity.x == Approx(0.0).margin(1e-12));
  CHECK(identity.y == Approx(0.0).margin(1e-12));
  CHECK(identity.yaw == Approx(0.0).margin(1e-12));

  const Eigen::Vector2d p = a.transform({1.0, 0.0});
  CHECK(p.x() == Approx(1.0 + std::cos(0.5)));
  CHECK(p.y() == Approx(-2.0 + std::sin(0.5)));
}

TEST_CASE("planar() projects a 6-DOF pose to x, y, yaw and inverts to_pose3", "[core][pose]") {
  const travkit::Pose2 p{1.5, -2.0, 2.5};
  const travkit::Pose2 back = travkit::planar(p.to_pose3(0.7));
  CHECK(back.x == Approx(p.x));
  CHECK(back.y == Approx(p.y));
  CHECK(back.yaw == Approx(p.yaw));
  // Roll and pitch do not change the heading of the projected x axis.
  const travkit::Pose3 tilted = travkit::make_pose(3.0, 4.0, 1.0, 0.2, -0.3, -1.0);
  const travkit::Pose2 q = travkit::planar(tilted);
  CHECK(q.x == 3.0);
  CHECK(q.y == 4.0);
  const Eigen::Vector3d x_axis = tilted.linear().col(0);
  CHECK(q.yaw == Approx(std::atan2(x_axis.y(), x_axis.x())));
  CHECK(q.yaw == Approx(-1.0));
  // The default scalar is double: poses cross the API in double.
  STATIC_REQUIRE(std::is_same_v<decltype(travkit::make_pose(0.0, 0.0, 0.0)), travkit::Pose3>);
  CHECK(travkit::planar(travkit::make_pose<float>(1.0f, 2.0f, 0.0f, 0.0f, 0.0f, 0.5f)).yaw == Approx(0.5));
  CHECK(travkit::is_finite(p));
  CHECK_FALSE(travkit::is_finite(travkit::Pose2{0.0, std::nan(""), 0.0}));
  travkit::Pose3 bad = tilted;
  bad.translation().z() = std::numeric_limits<double>::infinity();
  CHECK_FALSE(travkit::is_finite(bad));
}
