#include "travkit/sensors/spherical.hpp"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"

namespace {
using travkit::kPi;
using travkit::sensors::from_cartesian_elevation;
using travkit::sensors::from_cartesian_polar;
using travkit::sensors::to_cartesian_elevation;
using travkit::sensors::to_cartesian_polar;

template <class T>
T tolerance() {
  return std::is_same_v<T, float> ? T(2e-5) : T(1e-12);
}
}  // namespace

TEMPLATE_TEST_CASE("to_cartesian_polar is Eq. 1 of paper 004", "[sensors][spherical]", float, double) {
  using T = TestType;
  const T eps = tolerance<T>();
  // On the horizon along +x, straight up, straight down, and along +y.
  CHECK((to_cartesian_polar<T>(2, kPi<T> / 2, 0) - Eigen::Matrix<T, 3, 1>(2, 0, 0)).norm() < eps);
  CHECK((to_cartesian_polar<T>(2, 0, T(1.234)) - Eigen::Matrix<T, 3, 1>(0, 0, 2)).norm() < eps);
  CHECK((to_cartesian_polar<T>(2, kPi<T>, 0) - Eigen::Matrix<T, 3, 1>(0, 0, -2)).norm() < eps);
  CHECK((to_cartesian_polar<T>(3, kPi<T> / 2, kPi<T> / 2) - Eigen::Matrix<T, 3, 1>(0, 3, 0)).norm() < eps);
  // theta = 60 deg, phi = 45 deg, r = 2: x = y = 2 sin 60 cos 45, z = 2 cos 60 = 1.
  const auto p = to_cartesian_polar<T>(2, kPi<T> / 3, kPi<T> / 4);
  const T xy = T(2) * std::sqrt(T(3)) / T(2) * std::sqrt(T(2)) / T(2);
  CHECK(std::abs(p.x() - xy) < eps);
  CHECK(std::abs(p.y() - xy) < eps);
  CHECK(std::abs(p.z() - T(1)) < eps);
  // A negative azimuth mirrors y.
  const auto q = to_cartesian_polar<T>(2, kPi<T> / 3, -kPi<T> / 4);
  CHECK(std::abs(q.y() + xy) < eps);
}

TEMPLATE_TEST_CASE("polar round trips over the sphere, poles and negative azimuths", "[sensors][spherical]", float,
                   double) {
  using T = TestType;
  for (const T r : {T(0.05), T(1), T(37.5)}) {
    for (int i = 0; i <= 24; ++i) {
      const T theta = kPi<T> * T(i) / T(24);  // includes both poles
      for (int j = -24; j < 24; ++j) {
        const T phi = kPi<T> * T(j) / T(24);  // [-pi, pi), negative half included
        const auto p = to_cartesian_polar(r, theta, phi);
        const auto s = from_cartesian_polar(p);
        REQUIRE(std::abs(s.r - r) < tolerance<T>() * r);
        REQUIRE(std::abs(s.theta_from_z - theta) < T(4) * tolerance<T>());
        REQUIRE((to_cartesian_polar(s.r, s.theta_from_z, s.phi) - p).norm() < T(4) * tolerance<T>() * r);
        if (i != 0 && i != 24) REQUIRE(std::abs(travkit::angle_difference(s.phi, phi)) < T(4) * tolerance<T>());
      }
    }
  }
}

TEMPLATE_TEST_CASE("elevation convention round trips and matches polar with theta = pi/2 - el",
                   "[sensors][spherical]", float, double) {
  using T = TestType;
  for (int i = -12; i <= 12; ++i) {
    const T elevation = kPi<T> / 2 * T(i) / T(12);
    for (int j = -18; j < 18; ++j) {
      const T azimuth = kPi<T> * T(j) / T(18);
      const auto p = to_cartesian_elevation(T(4), elevation, azimuth);
      REQUIRE((p - to_cartesian_polar(T(4), kPi<T> / 2 - elevation, azimuth)).norm() < T(8) * tolerance<T>());
      const auto s = from_cartesian_elevation(p);
      REQUIRE(std::abs(s.r - T(4)) < T(8) * tolerance<T>());
      REQUIRE(std::abs(s.elevation - elevation) < T(4) * tolerance<T>());
      if (std::abs(i) != 12) REQUIRE(std::abs(travkit::angle_difference(s.azimuth, azimuth)) < T(4) * tolerance<T>());
    }
  }
  // A LiDAR beam 15 deg down, straight ahead, hits lower than the sensor.
  CHECK(to_cartesian_elevation(T(10), -kPi<T> / 12, T(0)).z() < T(0));
}

TEMPLATE_TEST_CASE("inverses of the zero vector, poles and non-finite input are as documented",
                   "[sensors][spherical]", float, double) {
  using T = TestType;
  using V = Eigen::Matrix<T, 3, 1>;
  const auto zero = from_cartesian_polar(V::Zero().eval());
  CHECK(zero.r == T(0));
  CHECK(zero.theta_from_z == T(0));
  CHECK(zero.phi == T(0));
  const auto zero_el = from_cartesian_elevation(V::Zero().eval());
  CHECK(zero_el.r == T(0));
  CHECK(zero_el.elevation == T(0));
  CHECK(zero_el.azimuth == T(0));

  const auto north = from_cartesian_polar(V(0, 0, 5));
  CHECK(north.theta_from_z == T(0));
  CHECK(north.phi == T(0));
  CHECK(from_cartesian_polar(V(0, 0, -5)).theta_from_z == Approx(kPi<T>));
  CHECK(from_cartesian_elevation(V(0, 0, -5)).elevation == Approx(-kPi<T> / 2));

  for (const T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()}) {
    const auto s = from_cartesian_polar(V(1, bad, 0));
    CHECK(std::isnan(s.r));
    CHECK(std::isnan(s.theta_from_z));
    CHECK(std::isnan(s.phi));
    const auto e = from_cartesian_elevation(V(bad, 1, 0));
    CHECK(std::isnan(e.r));
    CHECK(std::isnan(e.elevation));
    CHECK(std::isnan(e.azimuth));
  }
}
