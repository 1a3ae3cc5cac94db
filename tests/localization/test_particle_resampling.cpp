#include "travkit/localization/particle_resampling.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "travkit/localization/particle_rng.hpp"

using travkit::localization::low_variance_select;

TEST_CASE("low-variance selection draws each particle floor or ceil of n w times", "[localization][particle]") {
  travkit::localization::ParticleRng rng(11);
  std::vector<std::uint32_t> out;
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t m = 1 + rng.below(40), n = 1 + rng.below(300);
    std::vector<double> w(m);
    double total = 0.0;
    for (double& x : w) {
      x = rng.uniform() < 0.2 ? 0.0 : 5.0 * rng.uniform();  // unnormalised, some zero
      total += x;
    }
    if (total == 0.0) w[0] = total = 1.0;
    low_variance_select(w, n, rng.uniform(), out);
    REQUIRE(out.size() == n);
    REQUIRE(std::is_sorted(out.begin(), out.end()));
    std::vector<std::size_t> count(m, 0);
    for (const std::uint32_t i : out) ++count[i];
    for (std::size_t i = 0; i < m; ++i) {
      const double expected = double(n) * w[i] / total;
      INFO("trial " << trial << " particle " << i << " expected " << expected);
      REQUIRE(double(count[i]) >= std::floor(expected - 1e-9));
      REQUIRE(double(count[i]) <= std::ceil(expected + 1e-9));
      if (w[i] == 0.0) REQUIRE(count[i] == 0);
    }
  }
}

TEST_CASE("low-variance selection is unbiased over the offset", "[localization][particle]") {
  const std::vector<double> w = {0.1, 0.25, 0.05, 0.6};
  travkit::localization::ParticleRng rng(3);
  std::vector<std::uint32_t> out;
  std::vector<double> mean(w.size(), 0.0);
  constexpr int kRuns = 20000;
  for (int run = 0; run < kRuns; ++run) {
    low_variance_select(w, 3, rng.uniform(), out);
    for (const std::uint32_t i : out) mean[i] += 1.0 / (3.0 * kRuns);
  }
  for (std::size_t i = 0; i < w.size(); ++i) REQUIRE(mean[i] == Approx(w[i]).margin(0.005));
  low_variance_select(w, 0, 0.5, out);
  REQUIRE(out.empty());
}
