#pragma once
// The valid area of paper 003 Sec. 4.2.2 (the green polygon clicked in
// rviz): frontiers outside it are ignored, and exploration is done when no
// frontier is left inside.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/error.hpp"

namespace travkit::exploration {

namespace detail {

/// Twice the signed area of triangle a, b, c: > 0 when counter-clockwise.
[[nodiscard]] inline double orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                        const Eigen::Vector2d& c) noexcept {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// p on the closed segment a-b, given that the three are collinear.
[[nodiscard]] inline bool within_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                         const Eigen::Vector2d& p) noexcept {
  return p.x() >= std::min(a.x(), b.x()) && p.x() <= std::max(a.x(), b.x()) && p.y() >= std::min(a.y(), b.y()) &&
         p.y() <= std::max(a.y(), b.y());
}

/// True when the closed segments a-b and c-d share any point.
[[nodiscard]] inline bool segments_meet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                        const Eigen::Vector2d& d) noexcept {
  const double o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const double o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
  return (o1 == 0 && within_segment(a, b, c)) || (o2 == 0 && within_segment(a, b, d)) ||
         (o3 == 0 && within_segment(c, d, a)) || (o4 == 0 && within_segment(c, d, b));
}

}  // namespace detail

/// A simple polygon in the map's world frame [m], vertices in either
/// winding order, the closing edge implied (do not repeat the first vertex).
/// Inside is decided by the even-odd crossing rule, which needs no winding;
/// a point exactly on an edge may fall either way, so callers test cell
/// centres and leave a margin to walls when the boundary matters.
class ValidArea {
 public:
  /// \throw travkit::Error for fewer than 3 vertices, a non-finite vertex,
  ///        two equal consecutive vertices, zero area, or edges that cross,
  ///        touch or fold back onto each other (self-intersecting).
  explicit ValidArea(std::vector<Eigen::Vector2d> vertices_m) : vertices_(std::move(vertices_m)) {
    using travkit::detail::throw_error;
    const std::size_t n = vertices_.size();
    if (n < 3) throw_error("ValidArea: ", n, " vertices; a polygon needs at least 3");
    for (std::size_t k = 0; k < n; ++k) {
      if (!vertices_[k].allFinite()) throw_error("ValidArea: vertex ", k, " is not finite");
      if (vertices_[k] == vertices_[(k + 1) % n]) throw_error("ValidArea: vertices ", k, " and ", (k + 1) % n, " are equal");
    }
    double twice_area = 0.0;
    Eigen::Vector2d lo = vertices_[0], hi = vertices_[0];
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d& a = vertices_[k];
      const Eigen::Vector2d& b = vertices_[(k + 1) % n];
      twice_area += a.x() * b.y() - b.x() * a.y();
      lo = lo.cwiseMin(a);
      hi = hi.cwiseMax(a);
    }
    signed_area_m2_ = 0.5 * twice_area;
    // Relative to the bounding box, so the tests do not depend on units.
    const double tolerance = 1e-12 * (hi - lo).squaredNorm();
    const bool on_one_line = std::all_of(vertices_.begin(), vertices_.end(), [&](const Eigen::Vector2d& v) {
      return std::abs(detail::orientation(vertices_[0], vertices_[1], v)) <= tolerance;
    });
    if (on_one_line) throw_error("ValidArea: the polygon has zero area (all vertices on one line)");
    check_simple();
    // A simple polygon off one line has area; kept as a guard against rounding.
    if (!(std::abs(signed_area_m2_) > tolerance)) throw_error("ValidArea: the polygon has zero area");
  }

  /// The axis-aligned rectangle [x_min, x_max] x [y_min, y_max] [m].
  /// \throw travkit::Error unless x_min < x_max and y_min < y_max (finite).
  [[nodiscard]] static ValidArea rectangle(double x_min, double x_max, double y_min, double y_max) {
    if (!(x_min < x_max && y_min < y_max)) {
      travkit::detail::throw_error("ValidArea::rectangle: need x_min < x_max and y_min < y_max");
    }
    return ValidArea({{x_min, y_min}, {x_max, y_min}, {x_max, y_max}, {x_min, y_max}});
  }

  [[nodiscard]] const std::vector<Eigen::Vector2d>& vertices() const noexcept { return vertices_; }
  [[nodiscard]] double area_m2() const noexcept { return std::abs(signed_area_m2_); }  ///< [m^2]
  [[nodiscard]] bool counter_clockwise() const noexcept { return signed_area_m2_ > 0.0; }

  /// Even-odd rule: a ray towards +x crosses the boundary an odd number of times.
  [[nodiscard]] bool contains(const Eigen::Vector2d& p) const noexcept {
    bool inside = false;
    const std::size_t n = vertices_.size();
    for (std::size_t k = 0, prev = n - 1; k < n; prev = k++) {
      const Eigen::Vector2d& a = vertices_[prev];
      const Eigen::Vector2d& b = vertices_[k];
      if ((a.y() > p.y()) == (b.y() > p.y())) continue;
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
    return inside;
  }

 private:
  void check_simple() const {
    const std::size_t n = vertices_.size();
    const auto edge_start = [&](std::size_t k) -> const Eigen::Vector2d& { return vertices_[k % n]; };
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d& a = edge_start(k);
      const Eigen::Vector2d& b = edge_start(k + 1);
      // The next edge shares b; it only fails when it folds back along this one.
      const Eigen::Vector2d& c = edge_start(k + 2);
      if (detail::orientation(a, b, c) == 0.0 && (a - b).dot(c - b) > 0.0) {
        travkit::detail::throw_error("ValidArea: edges ", k, " and ", (k + 1) % n,
                                     " fold back onto each other (self-intersecting)");
      }
      for (std::size_t m = k + 2; m < n; ++m) {
        if (k == 0 && m == n - 1) continue;  // adjacent through the closing vertex
        if (detail::segments_meet(a, b, edge_start(m), edge_start(m + 1))) {
          travkit::detail::throw_error("ValidArea: edges ", k, " and ", m, " intersect (self-intersecting polygon)");
        }
      }
    }
  }

  std::vector<Eigen::Vector2d> vertices_;
  double signed_area_m2_ = 0.0;
};

}  // namespace travkit::exploration
