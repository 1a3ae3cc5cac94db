#pragma once
#include <cmath>
#include <optional>

#include <Eigen/Core>

#include "travkit/core/error.hpp"

namespace travkit::viz {

/// Projects world x, y [m] onto image pixels for a top view with +x to the
/// right and +y up (REP-103 seen from above), as map images are drawn.
class TopView {
 public:
  /// \throw travkit::Error unless x_max > x_min, y_max > y_min and metres_per_pixel > 0.
  TopView(double x_min, double x_max, double y_min, double y_max, double metres_per_pixel)
      : x_min_(x_min), y_max_(y_max), metres_per_pixel_(metres_per_pixel) {
    if (!(x_max > x_min) || !(y_max > y_min)) {
      detail::throw_error("TopView: the area must have x_max > x_min and y_max > y_min, got x [", x_min, ", ", x_max,
                          "] y [", y_min, ", ", y_max, "]");
    }
    if (!(metres_per_pixel > 0.0) || !std::isfinite(metres_per_pixel)) {
      detail::throw_error("TopView: metres_per_pixel = ", metres_per_pixel, " must be > 0");
    }
    width_ = static_cast<int>(std::ceil((x_max - x_min) / metres_per_pixel));
    height_ = static_cast<int>(std::ceil((y_max - y_min) / metres_per_pixel));
    if (width_ > kMaxSide || height_ > kMaxSide) {
      detail::throw_error("TopView: picture of ", width_, " x ", height_, " pixels exceeds ", kMaxSide,
                          " per side; use a coarser metres_per_pixel");
    }
  }

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  double metres_per_pixel() const noexcept { return metres_per_pixel_; }

  /// Pixel (col, row) of a world point; may lie outside the picture.
  Eigen::Vector2i pixel(double x, double y) const noexcept {
    return {static_cast<int>(std::floor((x - x_min_) / metres_per_pixel_)),
            static_cast<int>(std::floor((y_max_ - y) / metres_per_pixel_))};
  }

  /// World x, y [m] of the centre of pixel (col, row).
  Eigen::Vector2d world(int col, int row) const noexcept {
    return {x_min_ + (col + 0.5) * metres_per_pixel_, y_max_ - (row + 0.5) * metres_per_pixel_};
  }

 private:
  static constexpr int kMaxSide = 16384;
  double x_min_;
  double y_max_;
  double metres_per_pixel_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace travkit::viz
