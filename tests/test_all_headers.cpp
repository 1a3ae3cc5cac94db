// Checks that the umbrella header alone is enough to use the core; the
// generated all_headers.cpp beside this file compiles every header.
#include "travkit/travkit.hpp"

#include <catch2/catch.hpp>

TEST_CASE("umbrella header exposes the core and a consistent version", "[headers]") {
  STATIC_REQUIRE(travkit::kVersionMajor == TRAVKIT_VERSION_MAJOR);
  STATIC_REQUIRE(travkit::is_point_v<Eigen::Vector3f>);
  STATIC_REQUIRE(travkit::is_cloud_v<std::vector<Eigen::Vector3f>>);
  REQUIRE(travkit::wrap_to_pi(3.0 * travkit::kPi<double>) == Approx(-travkit::kPi<double>));
}
