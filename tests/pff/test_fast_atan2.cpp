#include "travkit/pff/fast_atan2.hpp"

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

using travkit::pff::fast_atan2;
using travkit::pff::kFastAtan2MaxError;

TEST_CASE("fast_atan2 stays within its error bound of std::atan2", "[pff][atan2]") {
  double worst = 0.0;
  // A dense sweep of directions, at several magnitudes.
  for (int k = 0; k < 200000; ++k) {
    const double angle = -travkit::kPi<double> + 2 * travkit::kPi<double> * (k + 0.5) / 200000.0;
    for (double radius : {1e-3, 1.0, 37.0, 1e6}) {
      const auto x = static_cast<float>(radius * std::cos(angle));
      const auto y = static_cast<float>(radius * std::sin(angle));
      const double exact = std::atan2(double(y), double(x));
      worst = std::max(worst, std::abs(double(fast_atan2(y, x)) - exact));
    }
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coordinate(-50.0f, 50.0f);
  for (int k = 0; k < 200000; ++k) {
    const float x = coordinate(rng), y = coordinate(rng);
    worst = std::max(worst, std::abs(double(fast_atan2(y, x)) - std::atan2(double(y), double(x))));
  }
  INFO("worst error " << worst);
  CHECK(worst < double(kFastAtan2MaxError));
}

TEST_CASE("fast_atan2 matches atan2 on axes, diagonals and signed zeros", "[pff][atan2]") {
  const float pi = travkit::kPi<float>;
  CHECK(fast_atan2(0.0f, 0.0f) == 0.0f);
  CHECK(fast_atan2(0.0f, 1.0f) == 0.0f);
  CHECK(fast_atan2(1.0f, 0.0f) == Approx(pi / 2));
  CHECK(fast_atan2(-1.0f, 0.0f) == Approx(-pi / 2));
  CHECK(fast_atan2(0.0f, -1.0f) == Approx(pi));
  CHECK(fast_atan2(-0.0f, -1.0f) == Approx(-pi));
  CHECK(fast_atan2(1.0f, 1.0f) == Approx(pi / 4).margin(kFastAtan2MaxError));
  CHECK(fast_atan2(-2.0f, -2.0f) == Approx(-3 * pi / 4).margin(kFastAtan2MaxError));
  CHECK(fast_atan2(1e-30f, 1e30f) == Approx(0.0f).margin(1e-12));
}
