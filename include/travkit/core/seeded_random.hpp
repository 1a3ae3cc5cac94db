#pragma once
// Seeded random draws that mean the same run with every standard library:
// uniforms and normals derived here from std::mt19937_64, whose output the
// standard fixes, rather than by std::*_distribution, whose algorithms differ
// between standard libraries. The particle filter and the sensor simulators
// draw from this.
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>

#include "travkit/core/angles.hpp"

namespace travkit {

/// Uniform and standard normal draws from one engine, by default an
/// explicitly seeded std::mt19937_64: 53-bit uniforms, Box-Muller normals.
/// A seed gives the same draws everywhere (the uniforms to the bit; the
/// normals to the bit where the libm's log, sin and cos agree).
///
/// Any UniformRandomBitGenerator whose outputs are full 32- or 64-bit words
/// (min() == 0, max() == 2^32 - 1 or 2^64 - 1: the mt19937 family, PCG,
/// xoshiro, std::random_device) can stand in: a 32-bit engine is called
/// twice per 64-bit word.
template <class Engine>
class BasicSeededRandom {
  static_assert(Engine::min() == 0 &&
                    (std::uint64_t(Engine::max()) == 0xFFFFFFFFull ||
                     std::uint64_t(Engine::max()) == 0xFFFFFFFFFFFFFFFFull),
                "BasicSeededRandom: the engine must produce full 32- or 64-bit words");

 public:
  /// Seeds a default-seedable engine with `seed`.
  explicit BasicSeededRandom(std::uint64_t seed) noexcept : engine_(static_cast<typename Engine::result_type>(seed)) {}
  /// Draws from the caller's engine, taken over.
  explicit BasicSeededRandom(Engine engine) noexcept : engine_(std::move(engine)) {}

  /// Restarts the draws as if constructed with `seed`.
  void reseed(std::uint64_t seed) noexcept {
    engine_.seed(static_cast<typename Engine::result_type>(seed));
    has_spare_ = false;
  }

  /// Uniform in [0, 1): the top 53 bits of one 64-bit word.
  [[nodiscard]] double uniform() noexcept {
    constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
    return static_cast<double>(next_word() >> 11) * kTwoToMinus53;
  }

  /// Uniform integer in [0, n); precondition n > 0. Multiply-shift on 32
  /// random bits: the bias, below n / 2^32, is far under any test's noise.
  [[nodiscard]] std::uint32_t below(std::uint32_t n) noexcept {
    return static_cast<std::uint32_t>(((next_word() >> 32) * std::uint64_t(n)) >> 32);
  }

  /// Standard normal. Box-Muller turns two uniforms into two independent
  /// normals: this returns the cosine one and keeps the sine one for the
  /// next call, which then draws nothing.
  [[nodiscard]] double standard_normal() noexcept {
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

 private:
  std::uint64_t next_word() noexcept {
    if constexpr (std::uint64_t(Engine::max()) == 0xFFFFFFFFull) {
      const std::uint64_t high = std::uint64_t(engine_());
      return (high << 32) | std::uint64_t(engine_());
    } else {
      return std::uint64_t(engine_());
    }
  }

  Engine engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// The default: std::mt19937_64, whose output the standard fixes.
using SeededRandom = BasicSeededRandom<std::mt19937_64>;

}  // namespace travkit
