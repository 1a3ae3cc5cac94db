#pragma once
// Range noise of the simulated sensors: a Gaussian error whose sigma grows
// with range, and random lost returns, drawn from one explicitly seeded engine.
#include <cmath>
#include <cstdint>
#include <limits>

#include "travkit/core/error.hpp"
#include "travkit/core/seeded_random.hpp"

namespace travkit::sim {

/// The range error model sigma(r) = sigma_m + sigma_quadratic_per_m * r^2,
/// plus independent dropouts. A default-constructed model is enabled but
/// exact; the presets carry the numbers of real sensors.
struct RangeNoise {
  bool enabled = true;                 ///< false: ranges pass unchanged and nothing drops out
  double sigma_m = 0.0;                ///< [m] constant Gaussian sigma, finite and >= 0
  double sigma_quadratic_per_m = 0.0;  ///< [1/m] k of the k r^2 term (depth cameras), finite and >= 0
  double dropout_probability = 0.0;    ///< chance a return is lost, in [0, 1)

  /// \throw travkit::Error naming the first field out of range.
  void validate() const {
    using travkit::detail::throw_error;
    if (!(sigma_m >= 0.0 && std::isfinite(sigma_m)))
      throw_error("RangeNoise: sigma_m = ", sigma_m, " must be finite and >= 0");
    if (!(sigma_quadratic_per_m >= 0.0 && std::isfinite(sigma_quadratic_per_m)))
      throw_error("RangeNoise: sigma_quadratic_per_m = ", sigma_quadratic_per_m, " must be finite and >= 0");
    if (!(dropout_probability >= 0.0 && dropout_probability < 1.0))
      throw_error("RangeNoise: dropout_probability = ", dropout_probability, " must be in [0, 1)");
  }

  /// [m] sigma of a return at `range_m` [m]; 0 when disabled.
  [[nodiscard]] double sigma_at(double range_m) const noexcept {
    return enabled ? sigma_m + sigma_quadratic_per_m * range_m * range_m : 0.0;
  }

  /// Exact ranges, no dropouts.
  [[nodiscard]] static RangeNoise none() noexcept { return {false, 0.0, 0.0, 0.0}; }

  /// VLP-16: the data sheet's "+-3 cm typical" taken as one sigma, and a few
  /// lost returns (dark or glancing surfaces) in every revolution.
  [[nodiscard]] static RangeNoise lidar_default() noexcept { return {true, 0.03, 0.0, 0.005}; }

  /// Kinect v1 / Astra (Khoshelham and Elberink 2012): the random depth error
  /// grows with z^2 to about 4 cm at 5 m; k = 0.0015 gives 1.5 mm at 1 m and
  /// 3.75 cm at 5 m. No i.i.d. dropouts: a structured-light camera loses
  /// pixels at edges and on dark or shiny surfaces, not at random.
  [[nodiscard]] static RangeNoise depth_camera_default() noexcept { return {true, 0.0, 0.0015, 0.0}; }
};

/// Draws range noise for one simulated sensor from a SeededRandom (53-bit
/// uniforms, Box-Muller normals, not std::*_distribution), so a seed gives
/// the same draws everywhere (to the last bit where the libm agrees).
class NoiseSource {
 public:
  /// \throw travkit::Error when the model fails validate().
  NoiseSource(const RangeNoise& model, std::uint64_t seed) : model_(model), random_(seed) { model.validate(); }

  [[nodiscard]] const RangeNoise& model() const noexcept { return model_; }

  /// Restarts the draws as if constructed with `seed`.
  void reseed(std::uint64_t seed) noexcept { random_.reseed(seed); }

  /// Uniform in [0, 1).
  [[nodiscard]] double uniform() noexcept { return random_.uniform(); }

  /// Standard normal. Box-Muller yields two per pair of uniforms; the second is kept.
  [[nodiscard]] double standard_normal() noexcept { return random_.standard_normal(); }

  /// Draws whether the next return is lost (probability dropout_probability).
  /// Draws nothing when the model is disabled or never drops.
  [[nodiscard]] bool dropped() noexcept {
    return model_.enabled && model_.dropout_probability > 0.0 && uniform() < model_.dropout_probability;
  }

  /// The measured range for a true `range_m` [m]: NaN for a dropout, else
  /// range_m + sigma(range_m) x N(0, 1). Non-finite ranges pass unchanged
  /// and draw nothing. The result may leave the sensor's limits; callers
  /// apply those to the measured value, as a driver does.
  [[nodiscard]] double perturb(double range_m) noexcept {
    if (!model_.enabled || !std::isfinite(range_m)) return range_m;
    if (dropped()) return std::numeric_limits<double>::quiet_NaN();
    const double sigma = model_.sigma_at(range_m);
    return sigma > 0.0 ? range_m + sigma * standard_normal() : range_m;
  }

 private:
  RangeNoise model_;
  SeededRandom random_;
};

/// perturb() through an optional source: exact when `noise` is null.
[[nodiscard]] inline double perturb(NoiseSource* noise, double range_m) noexcept {
  return noise != nullptr ? noise->perturb(range_m) : range_m;
}

}  // namespace travkit::sim
