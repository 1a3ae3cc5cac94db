#pragma once
// The seeded random engine of the particle filter: travkit's own uniforms
// and normals (core/seeded_random.hpp), so a seed gives the same particles
// with every standard library.
#include <cstdint>
#include <random>
#include <utility>

#include "travkit/core/seeded_random.hpp"

namespace travkit::localization {

/// Uniform and Gaussian draws for the particle filter from one engine
/// (BasicSeededRandom: by default a seeded std::mt19937_64; any full-word
/// UniformRandomBitGenerator can be injected).
/// std::*_distribution is avoided on purpose: its algorithms differ between
/// standard libraries, and a seeded test must mean the same run everywhere.
template <class Engine>
class BasicParticleRng {
 public:
  explicit BasicParticleRng(std::uint64_t seed) noexcept : random_(seed) {}
  explicit BasicParticleRng(Engine engine) noexcept : random_(std::move(engine)) {}

  /// Restarts the draws as if constructed with `seed`.
  void reseed(std::uint64_t seed) noexcept { random_.reseed(seed); }

  /// Uniform in [0, 1), 53 random bits.
  [[nodiscard]] double uniform() noexcept { return random_.uniform(); }

  /// Uniform in [lo, hi).
  [[nodiscard]] double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }

  /// Uniform integer in [0, n); precondition n > 0 (bias below n / 2^32).
  [[nodiscard]] std::uint32_t below(std::uint32_t n) noexcept { return random_.below(n); }

  /// Standard normal (Box-Muller; the second value of each pair is kept).
  [[nodiscard]] double normal() noexcept { return random_.standard_normal(); }

  /// Zero-mean normal with standard deviation `sigma` (>= 0); no draw when 0.
  [[nodiscard]] double normal(double sigma) noexcept { return sigma > 0.0 ? sigma * normal() : 0.0; }

 private:
  BasicSeededRandom<Engine> random_;
};

using ParticleRng = BasicParticleRng<std::mt19937_64>;

}  // namespace travkit::localization
