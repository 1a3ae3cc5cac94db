#include "travkit/core/angles.hpp"

#include <limits>

#include <catch2/catch.hpp>

using travkit::kPi;

TEST_CASE("wrap_to_pi maps into -pi (included) to pi (excluded)", "[core][angles]") {
  CHECK(travkit::wrap_to_pi(0.0) == 0.0);
  CHECK(travkit::wrap_to_pi(kPi<double>) == Approx(-kPi<double>));
  CHECK(travkit::wrap_to_pi(-kPi<double>) == -kPi<double>);
  CHECK(travkit::wrap_to_pi(3 * kPi<double> / 2) == Approx(-kPi<double> / 2));
  CHECK(travkit::wrap_to_pi(-7 * kPi<double>) == Approx(-kPi<double>));
  CHECK(travkit::wrap_to_pi(1e6) == Approx(std::remainder(1e6, 2 * kPi<double>)).margin(1e-9));
  for (int k = -1000; k <= 1000; ++k) {
    const float a = static_cast<float>(k) * 0.0137f;
    const float w = travkit::wrap_to_pi(a);
    REQUIRE(w >= -kPi<float>);
    REQUIRE(w < kPi<float>);
    REQUIRE(std::cos(w) == Approx(std::cos(a)).margin(1e-4));
    REQUIRE(std::sin(w) == Approx(std::sin(a)).margin(1e-4));
  }
}

TEST_CASE("wrap helpers keep non-finite input non-finite", "[core][angles]") {
  CHECK(std::isnan(travkit::wrap_to_pi(std::numeric_limits<double>::quiet_NaN())));
  CHECK(std::isinf(travkit::wrap_to_pi(std::numeric_limits<double>::infinity())));
  CHECK(std::isnan(travkit::wrap_to_two_pi(std::numeric_limits<float>::quiet_NaN())));
}

TEST_CASE("wrap_to_two_pi and conversions", "[core][angles]") {
  CHECK(travkit::wrap_to_two_pi(-kPi<double> / 2) == Approx(3 * kPi<double> / 2));
  CHECK(travkit::wrap_to_two_pi(2 * kPi<double>) == Approx(0.0).margin(1e-12));
  CHECK(travkit::deg_to_rad(180.0) == Approx(kPi<double>));
  CHECK(travkit::rad_to_deg(kPi<float> / 2) == Approx(90.0f));
  CHECK(travkit::angle_difference(0.1, 2 * kPi<double> - 0.1) == Approx(0.2));
}
