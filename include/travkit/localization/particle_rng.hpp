#pragma once
// The seeded random engine of the particle filter: uniforms and normals
// derived here from std::mt19937_64, whose output the standard fixes, so a
// seed gives the same particles with every standard library.
#include <cmath>
#include <cstdint>
#include <random>

#include "travkit/core/angles.hpp"

namespace travkit::localization {

/// Uniform and Gaussian draws from one explicitly seeded std::mt19937_64.
/// std::*_distribution is avoided on purpose: its algorithms differ between
/// standard libraries, and a seeded test must mean the same run everywhere.
class ParticleRng {
 public:
  explicit ParticleRng(std::uint64_t seed) noexcept : engine_(seed) {}

  /// Restarts the draws as if constructed with `seed`.
  void reseed(std::uint64_t seed) noexcept {
    engine_.seed(seed);
    has_spare_ = false;
  }

  /// Uniform in [0, 1), 53 random bits.
  [[nodiscard]] double uniform() noexcept {
    constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
    return static_cast<double>(engine_() >> 11) * kTwoToMinus53;
  }

  /// Uniform in [lo, hi).
  [[nodiscard]] double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }

  /// Uniform integer in [0, n); precondition n > 0. Multiply-shift on 32
  /// random bits: the bias, below n / 2^32, is far under any test's noise.
  [[nodiscard]] std::uint32_t below(std::uint32_t n) noexcept {
    return static_cast<std::uint32_t>(((engine_() >> 32) * std::uint64_t(n)) >> 32);
  }

  /// Standard normal (Box-Muller; the second value of each pair is kept).
  [[nodiscard]] double normal() noexcept {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]: the log stays finite
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * kPi<double> * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

  /// Zero-mean normal with standard deviation `sigma` (>= 0); no draw when 0.
  [[nodiscard]] double normal(double sigma) noexcept { return sigma > 0.0 ? sigma * normal() : 0.0; }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace travkit::localization
