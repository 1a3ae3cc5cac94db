#pragma once
// Tiny literal maps and seeded random maps for the exploration tests.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "travkit/core/pose.hpp"
#include "travkit/exploration/classified_grid.hpp"

namespace fixtures {

using travkit::exploration::CellClass;
using travkit::exploration::ClassifiedGrid;

/// '.' open, '#' occupied, anything else unknown; the first string is the
/// top row (largest j), as the map is drawn.
inline ClassifiedGrid grid_from(const std::vector<std::string>& rows, double res = 0.1,
                                const travkit::Pose2& origin = {}) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  ClassifiedGrid g(w, h, res, origin);
  for (int k = 0; k < h; ++k) {
    for (int i = 0; i < w; ++i) {
      const char c = rows[std::size_t(k)][std::size_t(i)];
      g.set(i, h - 1 - k, c == '.' ? CellClass::kOpen : c == '#' ? CellClass::kOccupied : CellClass::kUnknown);
    }
  }
  return g;
}

/// Random classes with the given probabilities of open and occupied.
inline ClassifiedGrid random_grid(std::mt19937& rng, int w, int h, double p_open, double p_occupied,
                                  double res = 0.1) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ClassifiedGrid g(w, h, res);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const double x = u(rng);
      g.set(i, j, x < p_open ? CellClass::kOpen : x < p_open + p_occupied ? CellClass::kOccupied : CellClass::kUnknown);
    }
  }
  return g;
}

/// Blobby maps: an open disc with obstacles and noise, unknown elsewhere,
/// so frontiers form long regions as in a half-explored building.
inline ClassifiedGrid blobby_grid(std::mt19937& rng, int w, int h, double res = 0.1) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ClassifiedGrid g(w, h, res);
  const double cx = w * (0.3 + 0.4 * u(rng)), cy = h * (0.3 + 0.4 * u(rng)), r = 0.35 * std::min(w, h);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const double d = std::hypot(i - cx, j - cy);
      const double x = u(rng);
      CellClass c = d < r ? CellClass::kOpen : CellClass::kUnknown;
      if (x < 0.05) c = CellClass::kUnknown;
      else if (x < 0.08) c = CellClass::kOccupied;
      else if (x < 0.10) c = CellClass::kOpen;
      g.set(i, j, c);
    }
  }
  return g;
}

}  // namespace fixtures
