#include "travkit/localization/particle_rng.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using travkit::localization::ParticleRng;

TEST_CASE("particle rng is reproducible from its seed", "[localization][particle]") {
  ParticleRng a(99), b(99), c(100);
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    const double x = a.normal();
    REQUIRE(x == b.normal());
    differs = differs || x != c.normal();
  }
  REQUIRE(differs);
  a.reseed(5);
  b.reseed(5);
  REQUIRE(a.uniform() == b.uniform());
}

TEST_CASE("particle rng draws have the right moments", "[localization][particle]") {
  ParticleRng rng(1);
  constexpr int kN = 200000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0, sn4 = 0;
  std::vector<int> counts(7, 0);
  for (int k = 0; k < kN; ++k) {
    const double u = rng.uniform();
    REQUIRE((u >= 0.0 && u < 1.0));
    su += u;
    su2 += u * u;
    const double n = rng.normal();
    sn += n;
    sn2 += n * n;
    sn4 += n * n * n * n;
    const std::uint32_t i = rng.below(7);
    REQUIRE(i < 7u);
    ++counts[i];
  }
  REQUIRE(su / kN == Approx(0.5).margin(0.003));
  REQUIRE(su2 / kN - (su / kN) * (su / kN) == Approx(1.0 / 12.0).margin(0.001));
  REQUIRE(sn / kN == Approx(0.0).margin(0.01));
  REQUIRE(sn2 / kN == Approx(1.0).margin(0.01));
  REQUIRE(sn4 / kN == Approx(3.0).margin(0.06));  // Gaussian kurtosis
  for (const int c : counts) REQUIRE(double(c) / kN == Approx(1.0 / 7.0).margin(0.003));
  const double lo = rng.uniform(-2.0, 3.0);
  REQUIRE((lo >= -2.0 && lo < 3.0));
  REQUIRE(rng.normal(0.0) == 0.0);
}
