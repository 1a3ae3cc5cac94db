#include "travkit/sim/noise.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

using travkit::sim::NoiseSource;
using travkit::sim::RangeNoise;
using Catch::Contains;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Stats {
  double mean = 0.0;
  double sigma = 0.0;
};

/// Mean and sample standard deviation of (perturb(range) - range) over n draws.
Stats error_stats(NoiseSource& noise, double range_m, std::size_t n) {
  double sum = 0.0, sum_sq = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = noise.perturb(range_m) - range_m;
    sum += e;
    sum_sq += e * e;
  }
  const double mean = sum / double(n);
  return {mean, std::sqrt((sum_sq - double(n) * mean * mean) / double(n - 1))};
}

RangeNoise gaussian(double sigma_m, double k_per_m) { return {true, sigma_m, k_per_m, 0.0}; }

}  // namespace

TEST_CASE("RangeNoise presets carry the documented numbers", "[sim][noise]") {
  CHECK_FALSE(RangeNoise::none().enabled);
  CHECK(RangeNoise::none().sigma_at(5.0) == 0.0);
  const RangeNoise lidar = RangeNoise::lidar_default();
  CHECK(lidar.sigma_at(1.0) == Approx(0.03));
  CHECK(lidar.sigma_at(50.0) == Approx(0.03));
  CHECK(lidar.dropout_probability == Approx(0.005));
  const RangeNoise depth = RangeNoise::depth_camera_default();
  CHECK(depth.sigma_at(1.0) == Approx(0.0015));
  CHECK(depth.sigma_at(5.0) == Approx(0.0375));  // Khoshelham and Elberink: about 4 cm at 5 m
  for (const RangeNoise& preset : {RangeNoise::none(), lidar, depth}) REQUIRE_NOTHROW(preset.validate());
}

TEST_CASE("RangeNoise::none() and a disabled model give exact ranges", "[sim][noise]") {
  RangeNoise disabled = RangeNoise::lidar_default();
  disabled.enabled = false;
  for (const RangeNoise& model : {RangeNoise::none(), disabled}) {
    NoiseSource noise(model, 1);
    for (double r : {0.0, 0.37, 2.0, 99.9}) CHECK(noise.perturb(r) == r);
    CHECK_FALSE(noise.dropped());
  }
}

TEST_CASE("constant sigma: the errors have mean 0 and the configured sigma", "[sim][noise]") {
  NoiseSource noise(gaussian(0.03, 0.0), 42);
  const Stats s = error_stats(noise, 7.0, 200000);
  CHECK(std::abs(s.mean) < 4.0 * 0.03 / std::sqrt(200000.0));
  CHECK(s.sigma == Approx(0.03).epsilon(0.05));
}

TEST_CASE("quadratic sigma: k r^2 at 1 m and at 4 m", "[sim][noise]") {
  NoiseSource noise(RangeNoise::depth_camera_default(), 7);
  const Stats at_1m = error_stats(noise, 1.0, 100000);
  const Stats at_4m = error_stats(noise, 4.0, 100000);
  CHECK(at_1m.sigma == Approx(0.0015).epsilon(0.05));
  CHECK(at_4m.sigma == Approx(0.0015 * 16.0).epsilon(0.05));
  CHECK(std::abs(at_4m.mean) < 4.0 * 0.024 / std::sqrt(100000.0));
  // The two terms add.
  NoiseSource both(gaussian(0.01, 0.002), 8);
  CHECK(error_stats(both, 2.0, 100000).sigma == Approx(0.018).epsilon(0.05));
}

TEST_CASE("dropouts: NaN at the configured rate, never otherwise", "[sim][noise]") {
  NoiseSource noise({true, 0.0, 0.0, 0.1}, 3);
  std::size_t lost = 0;
  const std::size_t n = 100000;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = noise.perturb(2.5);
    if (std::isnan(r)) ++lost;
    else CHECK(r == 2.5);
  }
  // sigma of the rate is sqrt(0.1 x 0.9 / n) = 0.00095.
  CHECK(double(lost) / double(n) == Approx(0.1).margin(0.005));
  NoiseSource never({true, 0.05, 0.0, 0.0}, 3);
  for (std::size_t i = 0; i < 1000; ++i) CHECK_FALSE(std::isnan(never.perturb(1.0)));
}

TEST_CASE("non-finite ranges pass through unchanged", "[sim][noise]") {
  NoiseSource noise(RangeNoise::lidar_default(), 5);
  CHECK(std::isinf(noise.perturb(kInf)));
  CHECK(std::isnan(noise.perturb(std::nan(""))));
}

TEST_CASE("a seed fixes the draws; another seed changes them", "[sim][noise]") {
  const auto draws = [](std::uint64_t seed) {
    NoiseSource noise(RangeNoise::lidar_default(), seed);
    std::vector<double> out;
    for (int i = 0; i < 1000; ++i) out.push_back(noise.perturb(10.0));
    return out;
  };
  const std::vector<double> a = draws(123), b = draws(123), c = draws(124);
  CHECK(std::equal(a.begin(), a.end(), b.begin(), [](double x, double y) {
    return x == y || (std::isnan(x) && std::isnan(y));
  }));
  CHECK_FALSE(std::equal(a.begin(), a.end(), c.begin()));
  NoiseSource reseeded(RangeNoise::lidar_default(), 999);
  (void)reseeded.perturb(10.0);
  reseeded.reseed(123);
  CHECK((reseeded.perturb(10.0) == a[0] || std::isnan(a[0])));
}

TEST_CASE("RangeNoise::validate names the field out of range", "[sim][noise]") {
  RangeNoise n;
  n.sigma_m = -0.01;
  REQUIRE_THROWS_WITH(n.validate(), Contains("sigma_m = -0.01 must be finite and >= 0"));
  n.sigma_m = std::nan("");
  REQUIRE_THROWS_WITH(n.validate(), Contains("sigma_m"));
  n = RangeNoise{};
  n.sigma_quadratic_per_m = -1.0;
  REQUIRE_THROWS_WITH(n.validate(), Contains("sigma_quadratic_per_m = -1 must be finite and >= 0"));
  n.sigma_quadratic_per_m = kInf;
  REQUIRE_THROWS_WITH(n.validate(), Contains("sigma_quadratic_per_m"));
  n = RangeNoise{};
  n.dropout_probability = 1.0;
  REQUIRE_THROWS_WITH(n.validate(), Contains("dropout_probability = 1 must be in [0, 1)"));
  n.dropout_probability = -0.5;
  REQUIRE_THROWS_WITH(n.validate(), Contains("dropout_probability = -0.5 must be in [0, 1)"));
  n.dropout_probability = std::nan("");
  REQUIRE_THROWS_WITH(n.validate(), Contains("dropout_probability = nan must be in [0, 1)"));
  // A source validates its model, so a bad one never draws.
  REQUIRE_THROWS_WITH(NoiseSource(n, 1), Contains("RangeNoise: dropout_probability"));
}
