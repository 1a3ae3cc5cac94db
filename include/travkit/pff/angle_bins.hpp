#pragma once
#include <cmath>
#include <cstdint>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/pff/fast_atan2.hpp"

namespace travkit::pff {

/// The angle bins of the horizontal filter and of the output scan.
///
/// Beam i points at angle_min + i * R with angle_min = -theta/2, and its bin
/// is the half-open interval [beam - R/2, beam + R/2). A field of view below
/// 360 deg has floor(theta / R) + 1 beams from -theta/2 up to at most +theta/2
/// (both edges are beams when R divides theta); points are kept when
/// |angle| <= theta/2 (edges included), and a point past the last beam's
/// bin but still within theta/2 joins the last bin. A full circle has
/// ceil(360 / R) beams from -180 deg; +pi and -pi are the same direction and
/// land in bin 0.
///
/// The angle of each point comes from fast_atan2. Points whose approximate
/// angle lies within the approximation's error of a bin edge or of +-theta/2
/// are recomputed with std::atan2 in double, so the bin of every point is the
/// one the exact angle gives, at the cost of one rare, predictable branch.
class AngleBins {
 public:
  static constexpr std::uint32_t kOutside = 0xFFFFFFFFu;

  /// \throw travkit::Error unless 0 < fov_deg <= 360 and 0 < resolution_deg <= fov_deg.
  AngleBins(float fov_deg, float resolution_deg) {
    if (!(fov_deg > 0.0f && fov_deg <= 360.0f))
      detail::throw_error("AngleBins: fov_deg = ", fov_deg, " must be in (0, 360]");
    if (!(resolution_deg > 0.0f && resolution_deg <= fov_deg))
      detail::throw_error("AngleBins: resolution_deg = ", resolution_deg, " must be in (0, fov_deg]");
    full_circle_ = fov_deg >= 360.0f;
    increment_ = deg_to_rad(double(resolution_deg));
    half_fov_ = deg_to_rad(double(fov_deg)) / 2;
    angle_min_ = -half_fov_;
    const double ratio = double(fov_deg) / double(resolution_deg);
    // The 1e-4 absorbs float decimals: 0.4f is 0.40000000596, so 180 / 0.4f
    // is 449.99999 and must still count as 450.
    count_ = full_circle_ ? static_cast<std::uint32_t>(std::ceil(ratio - 1e-4))
                          : static_cast<std::uint32_t>(std::floor(ratio + 1e-4)) + 1;
    inv_increment_f_ = static_cast<float>(1.0 / increment_);
    angle_min_f_ = static_cast<float>(angle_min_);
    half_fov_f_ = static_cast<float>(half_fov_);
    // Error of u = (angle - angle_min) / R + 1/2 computed in float: the
    // angle's approximation error plus float rounding, scaled to bin units.
    edge_margin_u_ = (2.0f * kFastAtan2MaxError) * inv_increment_f_ + float(count_) * 4e-7f + 1e-6f;
    // The field of view's edges in u, with the same margin: inside them a
    // point is certainly within [-theta/2, theta/2].
    fov_margin_u_ = edge_margin_u_;
    fov_low_u_ = 0.5f + fov_margin_u_;
    fov_high_u_ = static_cast<float>(2.0 * half_fov_ / increment_) + 0.5f - fov_margin_u_;
  }

  [[nodiscard]] std::uint32_t size() const noexcept { return count_; }
  [[nodiscard]] bool full_circle() const noexcept { return full_circle_; }
  [[nodiscard]] double angle_min() const noexcept { return angle_min_; }
  [[nodiscard]] double increment() const noexcept { return increment_; }
  [[nodiscard]] double half_fov() const noexcept { return half_fov_; }
  /// Angle of beam i [rad].
  [[nodiscard]] double beam_angle(std::uint32_t i) const noexcept { return angle_min_ + i * increment_; }

  /// Bin of the direction (x, y) in the scan frame, or kOutside when its
  /// angle is outside the field of view. (0, 0) has angle 0.
  [[nodiscard]] std::uint32_t bin_of(float x, float y) const noexcept {
    return bin_from_u(position(fast_atan2(y, x)), x, y);
  }

  /// (angle - angle_min) / R + 1/2 in float for an angle from fast_atan2:
  /// the bin is its integer part. Vectorised loops compute it themselves
  /// with angle_min_f() and inv_increment_f(), then call bin_from_u.
  [[nodiscard]] float position(float fast_angle) const noexcept {
    return (fast_angle - angle_min_f_) * inv_increment_f_ + 0.5f;
  }

  /// The bin of a direction (x, y) whose position() is u, falling back to
  /// the exact angle when u is within the approximation's error of a bin
  /// edge or of the field of view's edges.
  [[nodiscard]] std::uint32_t bin_from_u(float u, float x, float y) const noexcept {
    if (!full_circle_ && !(u >= fov_low_u_ && u <= fov_high_u_)) {
      if (u < fov_low_u_ - 2 * fov_margin_u_ || u > fov_high_u_ + 2 * fov_margin_u_) return kOutside;
      return exact_bin_of(x, y);
    }
    const float k = std::floor(u);
    const float frac = u - k;
    if (frac < edge_margin_u_ || frac > 1.0f - edge_margin_u_ || !(k >= 0.0f)) return exact_bin_of(x, y);
    return fold(static_cast<std::int64_t>(k));
  }

  [[nodiscard]] float angle_min_f() const noexcept { return angle_min_f_; }
  [[nodiscard]] float inv_increment_f() const noexcept { return inv_increment_f_; }
  [[nodiscard]] float half_fov_f() const noexcept { return half_fov_f_; }

  /// The reference: bin_of with the angle from std::atan2 in double.
  [[nodiscard]] std::uint32_t exact_bin_of(float x, float y) const noexcept {
    const double angle = std::atan2(double(y), double(x));
    if (!full_circle_ && std::fabs(angle) > half_fov_) return kOutside;
    return fold(static_cast<std::int64_t>(std::floor((angle - angle_min_) / increment_ + 0.5)));
  }

 private:
  std::uint32_t fold(std::int64_t k) const noexcept {
    if (full_circle_) {
      // Only +pi (and angles a hair below it) reach count_: the same direction as -pi.
      if (k >= std::int64_t(count_)) k -= count_;
      if (k < 0) k += count_;
    } else if (k >= std::int64_t(count_)) {
      k = count_ - 1;
    } else if (k < 0) {
      k = 0;
    }
    return static_cast<std::uint32_t>(k);
  }

  bool full_circle_ = true;
  std::uint32_t count_ = 0;
  double increment_ = 0.0;
  double half_fov_ = 0.0;
  double angle_min_ = 0.0;
  float inv_increment_f_ = 0.0f;
  float angle_min_f_ = 0.0f;
  float half_fov_f_ = 0.0f;
  float edge_margin_u_ = 0.0f;
  float fov_margin_u_ = 0.0f;
  float fov_low_u_ = 0.0f;
  float fov_high_u_ = 0.0f;
};

}  // namespace travkit::pff
