#include "travkit/localization/particle_kld.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using travkit::Pose2;
using travkit::localization::kld_particle_bound;
using travkit::localization::KldBins;

TEST_CASE("KLD bound follows the Wilson-Hilferty formula", "[localization][particle]") {
  REQUIRE(kld_particle_bound(0, 0.05, 2.326) == 0.0);
  REQUIRE(kld_particle_bound(1, 0.05, 2.326) == 0.0);
  // k = 2: (1 / (2 err)) (1 - 2/9 + sqrt(2/9) z)^3.
  const double b = 1.0 - 2.0 / 9.0 + std::sqrt(2.0 / 9.0) * 2.326;
  REQUIRE(kld_particle_bound(2, 0.05, 2.326) == Approx(b * b * b / 0.1));
  // The chi-square 0.99 quantile with 99 degrees of freedom is 134.642; n = quantile / (2 err).
  REQUIRE(kld_particle_bound(100, 0.05, 2.326) == Approx(134.642 / 0.1).epsilon(0.002));
  // More bins, a smaller err or a larger z need more particles.
  REQUIRE(kld_particle_bound(50, 0.05, 2.326) < kld_particle_bound(51, 0.05, 2.326));
  REQUIRE(kld_particle_bound(50, 0.05, 2.326) < kld_particle_bound(50, 0.01, 2.326));
  REQUIRE(kld_particle_bound(50, 0.05, 1.0) < kld_particle_bound(50, 0.05, 2.326));
}

TEST_CASE("KLD bins count distinct pose bins", "[localization][particle]") {
  KldBins bins(100, 0.5, travkit::deg_to_rad(10.0));
  bins.clear();
  REQUIRE(bins.add({0.1, 0.1, 0.0}));
  REQUIRE_FALSE(bins.add({0.4, 0.2, 0.1}));   // same bin
  REQUIRE(bins.add({0.6, 0.2, 0.1}));         // next x bin
  REQUIRE(bins.add({-0.1, 0.2, 0.1}));        // negative x: its own bin
  REQUIRE(bins.add({0.1, 0.1, 0.2}));         // next yaw bin
  REQUIRE(bins.add({0.1, 0.1, -0.05}));       // yaw just below 0 lands in the last bin, not the first
  REQUIRE_FALSE(bins.add({0.1, 0.1, 2.0 * travkit::kPi<double> - 0.05}));
  REQUIRE(bins.count() == 5);
  bins.clear();
  REQUIRE(bins.count() == 0);
  REQUIRE(bins.add({0.1, 0.1, 0.0}));
  // Filling to the capacity the constructor promised.
  bins.clear();
  for (int k = 0; k < 100; ++k) REQUIRE(bins.add({double(k), 3.0, 0.0}));
  REQUIRE(bins.count() == 100);
}
