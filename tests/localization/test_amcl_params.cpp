#include "travkit/localization/amcl_params.hpp"

#include <catch2/catch.hpp>

#include <limits>

using travkit::localization::AmclParams;

namespace {

template <class Change>
AmclParams changed(Change change) {
  AmclParams p;
  change(p);
  return p;
}

}  // namespace

TEST_CASE("AMCL params validate each field by name", "[localization][amcl]") {
  REQUIRE_NOTHROW(AmclParams{}.validate());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.min_particles = 0; }).validate(), Catch::Contains("min_particles"));
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.max_particles = p.min_particles - 1; }).validate(),
                      Catch::Contains("max_particles"));
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.max_particles = (1u << 24) + 1; }).validate(),
                      Catch::Contains("max_particles"));
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.kld_err = 0.0; }).validate(), Catch::Contains("kld_err"));
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.retry_fit_ratio = 1.5; }).validate(), Catch::Contains("retry_fit_ratio"));
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.retry_noise_scale = 0.5; }).validate(),
                      Catch::Contains("retry_noise_scale"));
  REQUIRE_THROWS_WITH(changed([=](AmclParams& p) { p.retry_min_gain = nan; }).validate(), Catch::Contains("retry_min_gain"));
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.retry_min_fit = -1.0; }).validate(), Catch::Contains("retry_min_fit"));
  REQUIRE_THROWS_WITH(changed([=](AmclParams& p) { p.kld_z = nan; }).validate(), Catch::Contains("kld_z"));
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.bin_xy_m = -0.5; }).validate(), Catch::Contains("bin_xy_m"));
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.bin_yaw_rad = 0.0; }).validate(), Catch::Contains("bin_yaw_rad"));
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.alpha_slow = 1.0; }).validate(), Catch::Contains("alpha_slow"));
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.alpha_fast = -0.1; }).validate(), Catch::Contains("alpha_fast"));
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.alpha_fast = p.alpha_slow / 2; }).validate(),
                      Catch::Contains("alpha_fast"));
  REQUIRE_NOTHROW(changed([](AmclParams& p) { p.alpha_fast = 0.0; }).validate());  // recovery off
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.update_min_distance_m = -1.0; }).validate(),
                      Catch::Contains("update_min_distance_m"));
  REQUIRE_THROWS_WITH(changed([=](AmclParams& p) { p.update_min_angle_rad = nan; }).validate(),
                      Catch::Contains("update_min_angle_rad"));
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.odometry_noise.alpha3 = -1.0; }).validate(),
                      Catch::Contains("alpha3"));
  REQUIRE_THROWS_WITH(changed([](AmclParams& p) { p.likelihood.sigma_hit_m = 0.0; }).validate(),
                      Catch::Contains("sigma_hit_m"));
}
