#include "travkit/core/seeded_random.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"

using travkit::SeededRandom;

namespace {

/// The uniform the header promises for one engine output: its top 53 bits / 2^53.
double top_53_bits(std::uint64_t bits) { return static_cast<double>(bits >> 11) / 9007199254740992.0; }

}  // namespace

TEST_CASE("seeded random uniforms are the top 53 bits of std::mt19937_64", "[core][random]") {
  SeededRandom random(42);
  std::mt19937_64 engine(42);
  for (int k = 0; k < 1000; ++k) REQUIRE(random.uniform() == top_53_bits(engine()));
  // The standard fixes the 10000th output of a default-seeded mt19937_64.
  SeededRandom standard(std::mt19937_64::default_seed);
  for (int k = 0; k < 9999; ++k) (void)standard.uniform();
  CHECK(standard.uniform() == top_53_bits(9981545732273789042ull));
}

TEST_CASE("seeded random known values for seed 42", "[core][random]") {
  SeededRandom random(42);
  CHECK(random.uniform() == 0x1.82a3befaddcbcp-1);
  CHECK(random.uniform() == 0x1.472f1f73724ap-1);
  CHECK(random.uniform() == 0x1.81192cfe1cbcfp-1);
  // Normals go through the libm: equal to ~1e-12, not to the bit.
  CHECK(random.standard_normal() == Approx(0.44435599535113213).epsilon(1e-12));
  CHECK(random.standard_normal() == Approx(-0.30910205675785418).epsilon(1e-12));
  CHECK(random.standard_normal() == Approx(-0.39659829333789298).epsilon(1e-12));
  CHECK(random.standard_normal() == Approx(-0.20073002734664536).epsilon(1e-12));
  CHECK(random.below(1000) == 372u);
  CHECK(random.below(1000) == 273u);
}

TEST_CASE("seeded random normals are Box-Muller pairs of two uniforms", "[core][random]") {
  SeededRandom random(7), uniforms(7);
  for (int k = 0; k < 100; ++k) {
    const double u1 = 1.0 - uniforms.uniform();
    const double u2 = uniforms.uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * travkit::kPi<double> * u2;
    REQUIRE(random.standard_normal() == Approx(radius * std::cos(angle)).margin(1e-12));
    REQUIRE(random.standard_normal() == Approx(radius * std::sin(angle)).margin(1e-12));
  }
  // The second of each pair costs no engine output: both stay in step.
  REQUIRE(random.uniform() == uniforms.uniform());
}

TEST_CASE("seeded random is reproducible from its seed and reseed restarts it", "[core][random]") {
  SeededRandom a(99), b(99), c(100);
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    const double x = a.standard_normal();
    REQUIRE(x == b.standard_normal());
    differs = differs || x != c.standard_normal();
  }
  REQUIRE(differs);
  // Reseeding mid-pair drops the kept normal: the draws are a fresh engine's.
  (void)a.standard_normal();
  a.reseed(5);
  SeededRandom fresh(5);
  for (int k = 0; k < 10; ++k) REQUIRE(a.standard_normal() == fresh.standard_normal());
  REQUIRE(a.uniform() == fresh.uniform());
  REQUIRE(a.below(17) == fresh.below(17));
}

TEST_CASE("seeded random draws have the right moments", "[core][random]") {
  SeededRandom random(1);
  constexpr int kN = 200000;
  double su = 0.0, su2 = 0.0, sn = 0.0, sn2 = 0.0, sn4 = 0.0, pair = 0.0;
  std::vector<int> counts(5, 0);
  for (int k = 0; k < kN; ++k) {
    const double u = random.uniform();
    REQUIRE((u >= 0.0 && u < 1.0));
    su += u;
    su2 += u * u;
    const double n1 = random.standard_normal(), n2 = random.standard_normal();
    sn += n1 + n2;
    sn2 += n1 * n1 + n2 * n2;
    sn4 += n1 * n1 * n1 * n1 + n2 * n2 * n2 * n2;
    pair += n1 * n2;
    const std::uint32_t i = random.below(5);
    REQUIRE(i < 5u);
    ++counts[i];
  }
  REQUIRE(su / kN == Approx(0.5).margin(0.003));
  REQUIRE(su2 / kN - (su / kN) * (su / kN) == Approx(1.0 / 12.0).margin(0.001));
  REQUIRE(sn / (2 * kN) == Approx(0.0).margin(0.01));
  REQUIRE(sn2 / (2 * kN) == Approx(1.0).margin(0.01));
  REQUIRE(sn4 / (2 * kN) == Approx(3.0).margin(0.06));  // Gaussian kurtosis
  REQUIRE(pair / kN == Approx(0.0).margin(0.01));       // the two of a pair are uncorrelated
  for (const int c : counts) REQUIRE(double(c) / kN == Approx(0.2).margin(0.003));
  REQUIRE(random.below(1) == 0u);
}
