#include "travkit/localization/motion_model_params.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <string>

using travkit::localization::OdometryNoise;

TEST_CASE("odometry noise validates each alpha by name", "[localization][motion_model]") {
  REQUIRE_NOTHROW(OdometryNoise{}.validate());
  REQUIRE_NOTHROW(OdometryNoise{0.0, 0.0, 0.0, 0.0}.validate());
  for (int k = 0; k < 4; ++k) {
    for (const double bad : {-0.1, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
      OdometryNoise noise;
      double* fields[4] = {&noise.alpha1, &noise.alpha2, &noise.alpha3, &noise.alpha4};
      *fields[k] = bad;
      REQUIRE_THROWS_WITH(noise.validate(), Catch::Contains("alpha" + std::to_string(k + 1)));
    }
  }
}
