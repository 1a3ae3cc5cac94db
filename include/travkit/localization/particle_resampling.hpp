#pragma once
// Low-variance (systematic) resampling, Probabilistic Robotics Table 4.4:
// one random offset, then n equally spaced pointers into the cumulative
// weights, so a particle of weight w is drawn floor(n w) or ceil(n w)
// times and the whole pass is O(n + number of weights).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace travkit::localization {

/// Writes to `out` (resized to `n`, allocating only when it must grow) the
/// indices of `n` draws from `weights`, which need not be normalised: draw
/// k selects the particle whose cumulative-weight interval holds
/// (u0 + k) / n of the total. Indices come out in increasing order.
/// Preconditions: weights non-negative with a positive finite sum,
/// u0 in [0, 1).
inline void low_variance_select(const std::vector<double>& weights, std::size_t n, double u0,
                                std::vector<std::uint32_t>& out) {
  out.resize(n);
  if (n == 0 || weights.empty()) return;
  double total = 0.0;
  for (const double w : weights) total += w;
  const double step = total / double(n);
  double pointer = u0 * step;
  double cumulative = weights[0];
  std::size_t i = 0;
  const std::size_t last = weights.size() - 1;
  for (std::size_t k = 0; k < n; ++k) {
    // Rounding may leave the last pointers a hair above the sum: stay on the last particle.
    while (pointer >= cumulative && i < last) cumulative += weights[++i];
    out[k] = static_cast<std::uint32_t>(i);
    pointer += step;
  }
}

}  // namespace travkit::localization
