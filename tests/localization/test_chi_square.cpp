#include "travkit/localization/chi_square.hpp"

#include <catch2/catch.hpp>

using travkit::localization::chi_square_cdf;
using travkit::localization::chi_square_quantile;
using travkit::localization::mahalanobis_squared_gate;

TEST_CASE("chi-square quantiles match published tables", "[localization][chi_square]") {
  // Values from standard chi-square tables (4 significant digits).
  CHECK(chi_square_quantile(0.95, 1) == Approx(3.841).epsilon(1e-3));
  CHECK(chi_square_quantile(0.95, 2) == Approx(5.991).epsilon(1e-3));
  CHECK(chi_square_quantile(0.99, 3) == Approx(11.345).epsilon(1e-3));
  CHECK(chi_square_quantile(0.975, 6) == Approx(14.449).epsilon(1e-3));
  CHECK(chi_square_quantile(0.025, 10) == Approx(3.247).epsilon(1e-3));
  CHECK(chi_square_quantile(0.5, 100) == Approx(99.334).epsilon(1e-3));
  // Large dof: the Wilson-Hilferty normal approximation is exact to ~1e-5 there.
  const double dof = 4000.0, z975 = 1.959964;
  const double wh = dof * std::pow(1.0 - 2.0 / (9.0 * dof) + z975 * std::sqrt(2.0 / (9.0 * dof)), 3.0);
  CHECK(chi_square_quantile(0.975, dof) == Approx(wh).epsilon(1e-4));
  CHECK(mahalanobis_squared_gate(2, 0.99) == Approx(9.210).epsilon(1e-3));
}

TEST_CASE("chi-square CDF is the inverse of the quantile and exact for two dof", "[localization][chi_square]") {
  for (double x : {0.1, 1.0, 3.0, 10.0, 40.0}) CHECK(chi_square_cdf(x, 2.0) == Approx(1.0 - std::exp(-x / 2.0)));
  for (double p : {0.01, 0.3, 0.9, 0.999}) {
    for (double k : {1.0, 4.0, 15.0, 300.0}) CHECK(chi_square_cdf(chi_square_quantile(p, k), k) == Approx(p).epsilon(1e-9));
  }
  CHECK(chi_square_cdf(0.0, 3.0) == 0.0);
  CHECK_THROWS_AS(chi_square_quantile(1.0, 2.0), travkit::Error);
  CHECK_THROWS_AS(chi_square_quantile(0.5, 0.0), travkit::Error);
}
