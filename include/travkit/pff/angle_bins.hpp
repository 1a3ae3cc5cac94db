#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/pff/fast_atan2.hpp"

namespace travkit::pff {

/// The angle bins of the horizontal filter and of the output scan.
///
/// Beam i points at angle_min + i * R with angle_min = -theta/2, and its bin
/// is the half-open interval [beam - R/2, beam + R/2): a direction exactly on
/// an edge belongs to the bin above it. A field of view below 360 deg has
/// floor(theta / R) + 1 beams from -theta/2 up to at most +theta/2 (both edges
/// are beams when R divides theta); points are kept when |angle| <= theta/2
/// (edges included), and a point past the last beam's bin but within theta/2
/// joins the last bin. A full circle has ceil(360 / R) beams from -180 deg;
/// +pi and -pi are the same direction and land in bin 0, and when R does not
/// divide 360 the last bin ends at 180 deg.
///
/// Each point's bin comes from fast_atan2. When that angle lies within the
/// approximation's error of a bin edge or a field-of-view edge, the side of
/// the edge is decided exactly instead, by the sign of the cross product of
/// the edge's direction with the point (in double): no trigonometry, and the
/// same decision exact_bin_of makes, so every point lands in the bin its true
/// direction gives.
class AngleBins {
 public:
  static constexpr std::uint32_t kOutside = 0xFFFFFFFFu;
  /// Most bins a layout may have (R >= 360 / 2^18 = 0.00137 deg). Finer bins
  /// would be narrower than the fast angle's error margin, and the exact
  /// edge rule only corrects by one bin.
  static constexpr std::uint32_t kMaxBins = 1u << 18;

  /// \throw travkit::Error unless 0 < fov_deg <= 360 and
  ///        360 / (kMaxBins - 1) <= resolution_deg <= fov_deg.
  AngleBins(float fov_deg, float resolution_deg) {
    if (!(fov_deg > 0.0f && fov_deg <= 360.0f))
      detail::throw_error("AngleBins: fov_deg = ", fov_deg, " must be in (0, 360]");
    if (!(resolution_deg > 0.0f && resolution_deg <= fov_deg))
      detail::throw_error("AngleBins: resolution_deg = ", resolution_deg, " must be in (0, fov_deg]");
    // Both limits: a tiny fov with an equally tiny R has one bin, but narrower than
    // the fast angle's error, and bin positions (angle / R) overflow an int.
    if (double(fov_deg) / double(resolution_deg) > double(kMaxBins) - 1.0 ||
        double(resolution_deg) < 360.0 / double(kMaxBins - 1))
      detail::throw_error("AngleBins: resolution_deg = ", resolution_deg, " gives more than ", kMaxBins,
                          " bins; it must be >= ", 360.0 / double(kMaxBins - 1));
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
    // Error of u = (angle - angle_min) / R + 1/2 computed in float: the
    // angle's approximation error plus float rounding, in bin units.
    edge_margin_u_ = (2.0f * kFastAtan2MaxError) * inv_increment_f_ + float(count_) * 4e-7f + 1e-6f;
    fov_low_u_ = 0.5f + edge_margin_u_;
    fov_high_u_ = static_cast<float>(2.0 * half_fov_ / increment_) + 0.5f - edge_margin_u_;
    // u of the direction +pi, where a full circle wraps to bin 0 (mid-bin
    // when R divides 360, the last bin's upper edge when it does not).
    wrap_u_ = full_circle_ ? static_cast<float>(2.0 * kPi<double> / increment_) + 0.5f - edge_margin_u_
                           : std::numeric_limits<float>::max();
    build_edges();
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
  /// the bin is its integer part.
  [[nodiscard]] float position(float fast_angle) const noexcept {
    return (fast_angle - angle_min_f_) * inv_increment_f_ + 0.5f;
  }

  /// The bin of direction (x, y) whose position() is u.
  [[nodiscard]] std::uint32_t bin_from_u(float u, float x, float y) const noexcept {
    if (!full_circle_ && !(u >= fov_low_u_ && u <= fov_high_u_)) {
      if (!(u >= fov_low_u_ - 2 * edge_margin_u_ && u <= fov_high_u_ + 2 * edge_margin_u_)) return kOutside;
      if (!inside_fov(x, y)) return kOutside;
    }
    // Truncation is floor here (u > 0 inside the field of view, and on a
    // full circle u >= 1/2 - error), and one instruction where floor() is a
    // call without SSE4.1.
    if (u > wrap_u_ && cross(edges_[count_], x, y) >= 0.0) return 0;  // on or past the wrap edge: bin 0
    auto bin = static_cast<std::int64_t>(u > 0.0f ? u : 0.0f);
    const float frac = u - static_cast<float>(bin);
    if (frac < edge_margin_u_) {
      if (cross(lower_edge(bin), x, y) < 0.0) --bin;   // before the bin's lower edge
    } else if (frac > 1.0f - edge_margin_u_) {
      if (cross(lower_edge(bin + 1), x, y) >= 0.0) ++bin;  // on or past the next bin's lower edge
    }
    return fold(bin);
  }

  /// The reference: the bin of (x, y) from std::atan2 in double, with the
  /// same exact edge rule. Slower; used where a point's bin is computed once.
  /// A NaN coordinate has no direction: kOutside.
  [[nodiscard]] std::uint32_t exact_bin_of(float x, float y) const noexcept {
    const double angle = std::atan2(double(y), double(x));
    if (std::isnan(angle)) return kOutside;  // the cast to a bin below would be undefined
    if (!full_circle_ && std::fabs(angle) > half_fov_ + 1e-9) return kOutside;
    if (!full_circle_ && std::fabs(angle) > half_fov_ - 1e-9 && !inside_fov(x, y)) return kOutside;
    if (full_circle_ && angle > kPi<double> - 1e-9 && cross(edges_[count_], x, y) >= 0.0) return 0;
    const double u = (angle - angle_min_) / increment_ + 0.5;
    const double k = std::floor(u);
    auto bin = static_cast<std::int64_t>(k);
    if (u - k < 1e-9) {
      if (cross(lower_edge(bin), x, y) < 0.0) --bin;
    } else if (u - k > 1.0 - 1e-9) {
      if (cross(lower_edge(bin + 1), x, y) >= 0.0) ++bin;
    }
    return fold(bin);
  }

  /// The constants of the fast path by value, so a hot loop keeps them in
  /// registers (a member read through `this` is reloaded after every store
  /// the compiler cannot prove unrelated). BlockKernel::bin_lanes uses them.
  struct FastPath {
    float angle_min, inv_increment, margin, fov_low, fov_high, wrap;
    std::int32_t count;
    bool full_circle;
  };
  [[nodiscard]] FastPath fast_path() const noexcept {
    return {angle_min_f_, inv_increment_f_, edge_margin_u_, fov_low_u_, fov_high_u_, wrap_u_, std::int32_t(count_),
            full_circle_};
  }


 private:
  static Eigen::Vector2d direction(double angle) { return {std::cos(angle), std::sin(angle)}; }

  /// z of edge x point: > 0 when the point is counter-clockwise of the edge.
  static double cross(const Eigen::Vector2d& edge, float x, float y) noexcept {
    return edge.x() * double(y) - edge.y() * double(x);
  }

  /// Direction of bin k's lower edge, for k in [-1, count_]: the edges of
  /// bins -1 and count_ are those of the bins the fold maps them to.
  const Eigen::Vector2d& lower_edge(std::int64_t k) const noexcept {
    const auto n = static_cast<std::int64_t>(count_);
    return edges_[static_cast<std::size_t>(std::clamp<std::int64_t>(k, 0, n))];
  }

  /// edges_[j] is the lower edge of bin j, edges_[count_] the upper edge of
  /// the last bin. On a full circle the last bin's upper edge is bin 0's
  /// lower edge: at angle_min + (count - 1/2) R when R divides 360, else at
  /// +180 deg, where the last bin then ends.
  void build_edges() {
    edges_.resize(std::size_t(count_) + 1);
    for (std::uint32_t j = 0; j <= count_; ++j) edges_[j] = direction(angle_min_ + (j - 0.5) * increment_);
    if (full_circle_) {
      const double wrap = std::min(angle_min_ + (count_ - 0.5) * increment_, kPi<double>);
      edges_[count_] = direction(wrap);
      edges_[0] = edges_[count_];
    }
    fov_low_edge_ = direction(-half_fov_);
    fov_high_edge_ = direction(half_fov_);
  }

  /// |angle| <= theta/2 for a direction already near one of the edges. The
  /// edges are included, and an edge such as 45 deg has no exact double
  /// direction, so directions within 1e-12 rad of it count as on it.
  bool inside_fov(float x, float y) const noexcept {
    const double slack = 1e-12 * (std::fabs(double(x)) + std::fabs(double(y)));
    return y >= 0.0f ? cross(fov_high_edge_, x, y) <= slack : cross(fov_low_edge_, x, y) >= -slack;
  }

  std::uint32_t fold(std::int64_t k) const noexcept {
    const auto n = static_cast<std::int64_t>(count_);
    if (full_circle_) {
      // Only the direction of -pi (and of a hair below +pi) wraps.
      if (k >= n) k -= n;
      if (k < 0) k += n;
      return static_cast<std::uint32_t>(std::clamp<std::int64_t>(k, 0, n - 1));
    }
    return static_cast<std::uint32_t>(std::clamp<std::int64_t>(k, 0, n - 1));
  }

  bool full_circle_ = true;
  std::uint32_t count_ = 0;
  double increment_ = 0.0;
  double half_fov_ = 0.0;
  double angle_min_ = 0.0;
  float inv_increment_f_ = 0.0f;
  float angle_min_f_ = 0.0f;
  float edge_margin_u_ = 0.0f;
  float fov_low_u_ = 0.0f;
  float fov_high_u_ = 0.0f;
  float wrap_u_ = 0.0f;
  std::vector<Eigen::Vector2d> edges_;
  Eigen::Vector2d fov_low_edge_ = Eigen::Vector2d::UnitX();
  Eigen::Vector2d fov_high_edge_ = Eigen::Vector2d::UnitX();
};

}  // namespace travkit::pff
