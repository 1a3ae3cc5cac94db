#pragma once
// The chi-square distribution's CDF and quantile: gates for the EKF's
// squared Mahalanobis distance and the bounds of NEES / NIS consistency tests.
#include <cmath>
#include <limits>

#include "travkit/core/error.hpp"

namespace travkit::localization {

namespace detail {

/// Regularised lower incomplete gamma P(a, x) for a > 0, x >= 0: a power
/// series below x = a + 1, a Lentz continued fraction for Q = 1 - P above.
/// Both converge in O(sqrt(a)) terms, so dof in the thousands (NEES sums
/// over Monte-Carlo runs) cost microseconds.
[[nodiscard]] inline double lower_gamma_regularised(double a, double x) noexcept {
  if (x <= 0.0) return 0.0;
  const double log_prefactor = a * std::log(x) - x - std::lgamma(a);
  constexpr int kMaxTerms = 100000;
  constexpr double kEpsilon = 1e-15;
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < kMaxTerms && std::abs(term) > kEpsilon * std::abs(sum); ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return std::exp(log_prefactor) * sum;
  }
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int n = 1; n < kMaxTerms; ++n) {
    const double an = -n * (n - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < kEpsilon) break;
  }
  return 1.0 - std::exp(log_prefactor) * h;
}

}  // namespace detail

/// P(X <= x) for X ~ chi-square with `dof` degrees of freedom; 0 for x <= 0.
/// \throw travkit::Error when dof is not > 0 or x is NaN.
[[nodiscard]] inline double chi_square_cdf(double x, double dof) {
  if (!(dof > 0.0) || !std::isfinite(dof)) travkit::detail::throw_error("chi_square_cdf: dof = ", dof, " must be > 0");
  if (std::isnan(x)) travkit::detail::throw_error("chi_square_cdf: x is NaN");
  if (x == std::numeric_limits<double>::infinity()) return 1.0;
  return detail::lower_gamma_regularised(0.5 * dof, 0.5 * x);
}

/// The x with P(X <= x) = probability, X ~ chi-square(dof), to a relative
/// 1e-12 (bisection on chi_square_cdf). chi_square_quantile(0.95, 2) = 5.991.
/// \throw travkit::Error when probability is not in (0, 1) or dof not > 0.
[[nodiscard]] inline double chi_square_quantile(double probability, double dof) {
  if (!(probability > 0.0 && probability < 1.0))
    travkit::detail::throw_error("chi_square_quantile: probability = ", probability, " must be in (0, 1)");
  if (!(dof > 0.0) || !std::isfinite(dof))
    travkit::detail::throw_error("chi_square_quantile: dof = ", dof, " must be > 0");
  double lo = 0.0, hi = dof + 10.0 * std::sqrt(2.0 * dof) + 50.0;
  while (chi_square_cdf(hi, dof) < probability) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chi_square_cdf(mid, dof) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// The gate on the SQUARED Mahalanobis distance d^2 = y^T S^-1 y that
/// accepts a consistent measurement of dimension `dof` with `probability`
/// (0.99 rejects 1% of good measurements). Pass it to Ekf::update.
/// \throw travkit::Error as chi_square_quantile.
[[nodiscard]] inline double mahalanobis_squared_gate(int dof, double probability) {
  return chi_square_quantile(probability, static_cast<double>(dof));
}

}  // namespace travkit::localization
