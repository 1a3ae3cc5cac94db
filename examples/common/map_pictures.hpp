#pragma once
// Pictures of occupancy grids for people: free white, occupied black,
// unknown grey, with a region, a route and marks drawn over them.
#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/pose.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/viz/image.hpp"

namespace travkit_examples {

/// A grid drawn `scale` pixels per cell, +y up.
class MapPicture {
 public:
  MapPicture(const travkit::mapping::OccupancyGrid& grid, int scale)
      : grid_(grid), scale_(scale), image_(grid.width() * scale, grid.height() * scale) {
    for (int j = 0; j < grid.height(); ++j) {
      for (int i = 0; i < grid.width(); ++i) {
        const travkit::mapping::CellState s = grid.state(i, j);
        fill_cell(i, j, s == travkit::mapping::CellState::kFree       ? travkit::viz::colors::kWhite
                        : s == travkit::mapping::CellState::kOccupied ? travkit::viz::colors::kBlack
                                                                       : travkit::viz::colors::kUnknownGrey);
      }
    }
  }

  /// Paints cell (i, j) (row-major index j * width + i) in `color`.
  void fill_cell(int i, int j, travkit::viz::Rgb color) {
    const int row0 = (grid_.height() - 1 - j) * scale_, col0 = i * scale_;
    for (int r = 0; r < scale_; ++r) {
      for (int c = 0; c < scale_; ++c) image_.set(col0 + c, row0 + r, color);
    }
  }
  void fill_cells(const std::vector<std::size_t>& cells, travkit::viz::Rgb color) {
    const auto w = static_cast<std::size_t>(grid_.width());
    for (const std::size_t c : cells) fill_cell(static_cast<int>(c % w), static_cast<int>(c / w), color);
  }

  /// Pixel of a world point [m].
  [[nodiscard]] Eigen::Vector2i pixel(double x, double y) const {
    const Eigen::Vector2d g = grid_.world_to_grid(x, y) * double(scale_);
    return {static_cast<int>(g.x()), static_cast<int>(double(grid_.height() * scale_) - g.y())};
  }

  /// A polyline through the poses, and a dot at the first.
  void draw_route(const std::vector<travkit::Pose2>& route, travkit::viz::Rgb color) {
    for (std::size_t k = 1; k < route.size(); ++k) {
      draw_line(pixel(route[k - 1].x, route[k - 1].y), pixel(route[k].x, route[k].y), color);
    }
    if (!route.empty()) draw_dot(pixel(route.front().x, route.front().y), scale_ + 1, color);
  }

  void draw_dot(const Eigen::Vector2i& p, int radius, travkit::viz::Rgb color) {
    for (int dr = -radius; dr <= radius; ++dr) {
      for (int dc = -radius; dc <= radius; ++dc) {
        if (dr * dr + dc * dc <= radius * radius) image_.set(p.x() + dc, p.y() + dr, color);
      }
    }
  }

  void draw_line(const Eigen::Vector2i& a, const Eigen::Vector2i& b, travkit::viz::Rgb color) {
    const int steps = std::max(std::abs(b.x() - a.x()), std::abs(b.y() - a.y()));
    for (int s = 0; s <= steps; ++s) {
      const double t = steps == 0 ? 0.0 : double(s) / steps;
      image_.set(static_cast<int>(a.x() + t * (b.x() - a.x()) + 0.5), static_cast<int>(a.y() + t * (b.y() - a.y()) + 0.5),
                 color);
    }
  }

  [[nodiscard]] const travkit::viz::RgbImage& image() const noexcept { return image_; }

 private:
  const travkit::mapping::OccupancyGrid& grid_;
  int scale_;
  travkit::viz::RgbImage image_;
};

}  // namespace travkit_examples
