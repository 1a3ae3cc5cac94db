#include "travkit/pff/angle_bins.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

using travkit::kPi;
using travkit::pff::AngleBins;

namespace {
std::pair<float, float> direction(double angle_rad, double radius = 3.0) {
  return {static_cast<float>(radius * std::cos(angle_rad)), static_cast<float>(radius * std::sin(angle_rad))};
}
}  // namespace

TEST_CASE("AngleBins beam counts follow the documented layout", "[pff][bins]") {
  CHECK(AngleBins(360.0f, 0.4f).size() == 900);
  CHECK(AngleBins(180.0f, 0.4f).size() == 451);  // -90 .. +90 inclusive
  CHECK(AngleBins(60.0f, 0.4f).size() == 151);
  CHECK(AngleBins(360.0f, 0.7f).size() == 515);  // R does not divide 360: ceil
  CHECK(AngleBins(100.0f, 0.3f).size() == 334);  // floor(333.3) + 1
  const AngleBins bins(180.0f, 0.4f);
  CHECK(bins.angle_min() == Approx(-kPi<double> / 2));
  CHECK(bins.beam_angle(450) == Approx(kPi<double> / 2));
}

TEST_CASE("AngleBins edges: +-theta/2 inside, beyond outside, +-pi in bin 0", "[pff][bins]") {
  const AngleBins half(180.0f, 0.4f);
  auto [x0, y0] = direction(-kPi<double> / 2);
  CHECK(half.bin_of(x0, y0) == 0);
  auto [x1, y1] = direction(kPi<double> / 2);
  CHECK(half.bin_of(x1, y1) == 450);
  auto [x2, y2] = direction(kPi<double> / 2 + 1e-4);
  CHECK(half.bin_of(x2, y2) == AngleBins::kOutside);
  CHECK(half.bin_of(-1.0f, 0.0f) == AngleBins::kOutside);

  const AngleBins full(360.0f, 0.4f);
  CHECK(full.bin_of(-1.0f, 0.0f) == 0);    // atan2 = +pi
  CHECK(full.bin_of(-1.0f, -0.0f) == 0);   // atan2 = -pi
  CHECK(full.bin_of(1.0f, 0.0f) == 450);   // 0 deg is beam 450
  CHECK(full.bin_of(0.0f, 0.0f) == 450);   // the origin has angle 0
  auto [x3, y3] = direction(kPi<double> - 1e-5);
  CHECK(full.bin_of(x3, y3) == 0);  // within half a bin of +pi: the bin of -pi

  // R not dividing 360: the last bin ends at +180 deg, and +pi itself is bin 0.
  const AngleBins uneven(360.0f, 0.7f);
  CHECK(uneven.bin_of(-1.0f, 0.0f) == 0);
  CHECK(uneven.bin_of(-1.0f, -0.0f) == 0);
  CHECK(uneven.exact_bin_of(-1.0f, 0.0f) == 0);
  auto [x5, y5] = direction(kPi<double> - 1e-3);
  CHECK(uneven.bin_of(x5, y5) == uneven.size() - 1);

  const AngleBins odd(100.0f, 0.3f);
  auto [x4, y4] = direction(travkit::deg_to_rad(49.98));  // past the last beam (49.9 deg), inside theta/2
  CHECK(odd.bin_of(x4, y4) == odd.size() - 1);
}

TEST_CASE("AngleBins fast binning equals the exact double-precision binning", "[pff][bins]") {
  std::mt19937 rng(11);
  for (const auto& [fov, res] : std::vector<std::pair<float, float>>{
           {360.0f, 0.4f}, {180.0f, 0.4f}, {60.0f, 0.4f}, {360.0f, 0.7f}, {100.0f, 0.3f}, {360.0f, 0.01f}, {270.0f, 1.0f},
           {360.0f, 0.0014f}, {180.0f, 0.0014f}}) {
    const AngleBins bins(fov, res);
    INFO("fov " << fov << " res " << res);
    std::uniform_real_distribution<float> coordinate(-20.0f, 20.0f);
    for (int k = 0; k < 200000; ++k) {
      const float x = coordinate(rng), y = coordinate(rng);
      REQUIRE(bins.bin_of(x, y) == bins.exact_bin_of(x, y));
    }
    // Directions on and next to every bin edge and the field-of-view edges,
    // where an approximate angle would pick the neighbour.
    for (std::uint32_t b = 0; b <= bins.size(); ++b) {
      const double edge = bins.angle_min() + (b - 0.5) * bins.increment();
      for (double nudge : {-1e-6, -1e-7, 0.0, 1e-7, 1e-6}) {
        auto [x, y] = direction(edge + nudge, 5.0);
        REQUIRE(bins.bin_of(x, y) == bins.exact_bin_of(x, y));
      }
    }
    for (double nudge : {-1e-6, -1e-7, 0.0, 1e-7, 1e-6}) {
      for (double sign : {-1.0, 1.0}) {
        auto [x, y] = direction(sign * (bins.half_fov() + nudge), 5.0);
        REQUIRE(bins.bin_of(x, y) == bins.exact_bin_of(x, y));
      }
    }
  }
}

TEST_CASE("AngleBins never returns an index out of bounds", "[pff][bins]") {
  const AngleBins bins(360.0f, 0.7f);
  for (float x : {-1e30f, -1.0f, -1e-30f, 0.0f, 1e-30f, 1.0f, 1e30f}) {
    for (float y : {-1e30f, -1.0f, -1e-30f, -0.0f, 0.0f, 1e-30f, 1.0f, 1e30f}) {
      REQUIRE(bins.bin_of(x, y) < bins.size());
    }
  }
}

TEST_CASE("AngleBins exact_bin_of puts a NaN direction outside every bin", "[pff][bins][fuzz]") {
  // Found by fuzz_depth_image: a ray with a NaN component reached the cast
  // of a NaN angle to a bin index, which is undefined behaviour.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const float fov : {360.0f, 180.0f}) {
    const AngleBins bins(fov, 0.4f);
    CHECK(bins.exact_bin_of(nan, 0.0f) == AngleBins::kOutside);
    CHECK(bins.exact_bin_of(1.0f, nan) == AngleBins::kOutside);
    CHECK(bins.exact_bin_of(nan, nan) == AngleBins::kOutside);
    CHECK(bins.exact_bin_of(1.0f, 0.0f) == bins.bin_of(1.0f, 0.0f));
  }
}

TEST_CASE("AngleBins rejects invalid layouts", "[pff][bins]") {
  using Catch::Contains;
  CHECK_THROWS_WITH(AngleBins(0.0f, 0.4f), Contains("fov_deg = 0 must be in (0, 360]"));
  CHECK_THROWS_WITH(AngleBins(400.0f, 0.4f), Contains("fov_deg = 400"));
  CHECK_THROWS_WITH(AngleBins(360.0f, 0.0f), Contains("resolution_deg = 0 must be in (0, fov_deg]"));
  CHECK_THROWS_WITH(AngleBins(60.0f, 90.0f), Contains("resolution_deg = 90"));
  CHECK_THROWS_WITH(AngleBins(360.0f, 1e-30f), Contains("gives more than 262144 bins"));
  // One bin, but narrower than the fast angle's error (found by fuzz_pff_params).
  CHECK_THROWS_WITH(AngleBins(1e-16f, 1e-16f), Contains("it must be >= 0.00137"));
}
