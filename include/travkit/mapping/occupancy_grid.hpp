#pragma once
// A fixed-size 2D occupancy grid of log-odds cells, its export as
// nav_msgs/OccupancyGrid values and a picture of it.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/core/grid.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/viz/image.hpp"

namespace travkit::mapping {

using travkit::CellState;
using travkit::kMaxGridCells;

/// log(p / (1 - p)); precondition 0 < p < 1.
[[nodiscard]] inline float log_odds(float p) noexcept { return std::log(p / (1.0f - p)); }
/// Inverse of log_odds.
[[nodiscard]] inline float probability_from_log_odds(float l) noexcept { return 1.0f / (1.0f + std::exp(-l)); }

/// The inverse sensor model, given as probabilities and applied as log-odds.
struct LogOddsParams {
  float hit = 0.85f;                 ///< P(occupied | beam ends in the cell), in (0.5, 1)
  float miss = 0.4f;                 ///< P(occupied | beam passes through the cell), in (0, 0.5)
  float clamp_min = 0.12f;           ///< lowest probability a cell can reach, so it can still turn
  float clamp_max = 0.97f;           ///< highest probability a cell can reach
  float occupied_threshold = 0.65f;  ///< a cell is occupied above this probability
  float free_threshold = 0.196f;     ///< a cell is free below this probability

  /// \throw travkit::Error naming the field unless 0 < clamp_min <
  ///        free_threshold < occupied_threshold < clamp_max < 1, miss < 0.5 < hit.
  void validate() const {
    using travkit::detail::throw_error;
    const auto check_probability = [](float p, const char* name) {
      if (!(p > 0.0f && p < 1.0f)) throw_error("LogOddsParams.", name, " = ", p, " must be in (0, 1)");
    };
    check_probability(hit, "hit");
    check_probability(miss, "miss");
    check_probability(clamp_min, "clamp_min");
    check_probability(clamp_max, "clamp_max");
    check_probability(occupied_threshold, "occupied_threshold");
    check_probability(free_threshold, "free_threshold");
    if (!(hit > 0.5f)) throw_error("LogOddsParams.hit = ", hit, " must be > 0.5 (a hit is evidence for occupied)");
    if (!(miss < 0.5f)) throw_error("LogOddsParams.miss = ", miss, " must be < 0.5 (a miss is evidence for free)");
    if (!(clamp_min < clamp_max)) {
      throw_error("LogOddsParams.clamp_min = ", clamp_min, " must be < clamp_max = ", clamp_max);
    }
    if (!(free_threshold < occupied_threshold)) {
      throw_error("LogOddsParams.free_threshold = ", free_threshold, " must be < occupied_threshold = ",
                  occupied_threshold);
    }
    // Outside this order a saturated cell could never be classified free or occupied.
    if (!(clamp_min < free_threshold)) {
      throw_error("LogOddsParams.clamp_min = ", clamp_min, " must be < free_threshold = ", free_threshold);
    }
    if (!(occupied_threshold < clamp_max)) {
      throw_error("LogOddsParams.occupied_threshold = ", occupied_threshold, " must be < clamp_max = ", clamp_max);
    }
  }
};

/// How to_ros_values writes observed cells.
enum class RosValues { kTrinary, kPercent };

/// Cell (i, j) covers [i, i+1) x [j, j+1) resolution-sized squares from the
/// origin, i along the origin's +x (columns), j along its +y (rows); the
/// origin is the world pose of cell (0, 0)'s lower-left corner, as in
/// map_server. Bounds are fixed: updates outside are ignored and counted.
/// A cell stores log-odds (0 = prior 0.5) and an observed flag, so a cell
/// never updated is unknown even if updates would bring it back to 0.
/// It meets the Grid concept of core/grid.hpp, so every map reader takes it.
class OccupancyGrid {
 public:
  /// \throw travkit::Error for a non-positive or too large size, a resolution
  ///        that is not finite and positive, a non-finite origin or bad params.
  OccupancyGrid(int width, int height, double resolution_m, const Pose2& origin = {},
                const LogOddsParams& params = {})
      : width_(width), height_(height), resolution_(resolution_m), origin_(origin), params_(params) {
    using travkit::detail::throw_error;
    if (width <= 0 || height <= 0) throw_error("OccupancyGrid: size ", width, " x ", height, " must be positive");
    if (std::int64_t(width) * height > kMaxGridCells) {
      throw_error("OccupancyGrid: ", width, " x ", height, " cells exceed the limit of ", kMaxGridCells);
    }
    if (!(std::isfinite(resolution_m) && resolution_m > 0.0)) {
      throw_error("OccupancyGrid: resolution ", resolution_m, " m must be finite and > 0");
    }
    if (!(std::isfinite(origin.x) && std::isfinite(origin.y) && std::isfinite(origin.yaw))) {
      throw_error("OccupancyGrid: origin must be finite");
    }
    params.validate();
    l_hit_ = log_odds(params.hit);
    l_miss_ = log_odds(params.miss);
    l_min_ = log_odds(params.clamp_min);
    l_max_ = log_odds(params.clamp_max);
    const std::size_t cells = std::size_t(width) * std::size_t(height);
    log_odds_.assign(cells, 0.0f);
    observed_.assign(cells, 0);
  }

  [[nodiscard]] int width() const noexcept { return width_; }                  ///< [cells] along origin +x
  [[nodiscard]] int height() const noexcept { return height_; }                ///< [cells] along origin +y
  [[nodiscard]] double resolution() const noexcept { return resolution_; }     ///< [m] cell side
  [[nodiscard]] const Pose2& origin() const noexcept { return origin_; }       ///< T_world_grid
  [[nodiscard]] const LogOddsParams& params() const noexcept { return params_; }
  /// Updates that fell outside the grid since construction.
  [[nodiscard]] std::size_t ignored_updates() const noexcept { return ignored_updates_; }

  [[nodiscard]] bool contains(int i, int j) const noexcept { return i >= 0 && j >= 0 && i < width_ && j < height_; }

  /// World point [m] to continuous grid coordinates [cells]: cell (i, j) spans [i, i+1) x [j, j+1).
  [[nodiscard]] Eigen::Vector2d world_to_grid(double x, double y) const noexcept {
    return origin_.inverse().transform(Eigen::Vector2d(x, y)) / resolution_;
  }

  /// The cell holding world point (x, y) [m], or nullopt outside the grid.
  [[nodiscard]] std::optional<Eigen::Vector2i> world_to_cell(double x, double y) const noexcept {
    const Eigen::Vector2d g = world_to_grid(x, y);
    if (!(g.x() >= 0.0 && g.y() >= 0.0 && g.x() < width_ && g.y() < height_)) return std::nullopt;
    return Eigen::Vector2i(static_cast<int>(g.x()), static_cast<int>(g.y()));
  }

  /// World position [m] of the centre of cell (i, j), inside the grid or not.
  [[nodiscard]] Eigen::Vector2d cell_center(int i, int j) const noexcept {
    return origin_.transform(Eigen::Vector2d((i + 0.5) * resolution_, (j + 0.5) * resolution_));
  }

  /// Evidence that (i, j) is occupied. Returns false (and counts) outside.
  bool update_hit(int i, int j) noexcept { return add(i, j, l_hit_); }
  /// Evidence that (i, j) is free. Returns false (and counts) outside.
  bool update_miss(int i, int j) noexcept { return add(i, j, l_miss_); }

  /// Sets an observed cell to probability p, clamped to [clamp_min, clamp_max]
  /// (as map files are loaded). Returns false (and counts) outside.
  bool set_probability(int i, int j, float p) noexcept {
    if (!contains(i, j)) return ignore();
    const float clamped = std::clamp(p, params_.clamp_min, params_.clamp_max);
    log_odds_[index(i, j)] = log_odds(clamped);
    observed_[index(i, j)] = 1;
    return true;
  }

  /// Precondition for the accessors below: contains(i, j).
  [[nodiscard]] float log_odds_at(int i, int j) const noexcept { return log_odds_[index(i, j)]; }
  [[nodiscard]] bool observed(int i, int j) const noexcept { return observed_[index(i, j)] != 0; }
  [[nodiscard]] float probability(int i, int j) const noexcept {
    return probability_from_log_odds(log_odds_at(i, j));
  }
  /// The Grid concept's P(occupied): NaN for a cell never observed.
  [[nodiscard]] float occupancy(int i, int j) const noexcept {
    return observed(i, j) ? probability(i, j) : std::numeric_limits<float>::quiet_NaN();
  }
  /// Every cell's log-odds and observed flag (0 or 1), row-major from cell
  /// (0, 0) with rows along +y: width() * height() values each, for readers
  /// that take a whole grid at once (numpy views in the Python bindings).
  [[nodiscard]] const float* log_odds_data() const noexcept { return log_odds_.data(); }
  [[nodiscard]] const std::uint8_t* observed_data() const noexcept { return observed_.data(); }

  /// The thresholds state() applies (read by travkit::grid_thresholds).
  [[nodiscard]] float free_threshold() const noexcept { return params_.free_threshold; }
  [[nodiscard]] float occupied_threshold() const noexcept { return params_.occupied_threshold; }

  /// Unknown when never observed or between the thresholds.
  [[nodiscard]] CellState state(int i, int j) const noexcept {
    if (!observed(i, j)) return CellState::kUnknown;
    const float p = probability(i, j);
    if (p > params_.occupied_threshold) return CellState::kOccupied;
    if (p < params_.free_threshold) return CellState::kFree;
    return CellState::kUnknown;
  }

  /// nav_msgs/OccupancyGrid data: row-major from cell (0, 0), rows along +y.
  /// kTrinary writes -1 / 0 / 100 by state(); kPercent writes -1 for never
  /// observed cells and round(100 p) for the others.
  [[nodiscard]] std::vector<std::int8_t> to_ros_values(RosValues mode = RosValues::kTrinary) const {
    std::vector<std::int8_t> values(log_odds_.size());
    for (int j = 0; j < height_; ++j) {
      for (int i = 0; i < width_; ++i) {
        std::int8_t v = -1;
        if (mode == RosValues::kPercent) {
          if (observed(i, j)) v = static_cast<std::int8_t>(std::lround(100.0f * probability(i, j)));
        } else {
          const CellState s = state(i, j);
          v = s == CellState::kOccupied ? 100 : s == CellState::kFree ? 0 : -1;
        }
        values[index(i, j)] = v;
      }
    }
    return values;
  }

 private:
  [[nodiscard]] std::size_t index(int i, int j) const noexcept {
    return std::size_t(j) * std::size_t(width_) + std::size_t(i);
  }
  bool ignore() noexcept {
    ++ignored_updates_;
    return false;
  }
  bool add(int i, int j, float delta) noexcept {
    if (!contains(i, j)) return ignore();
    float& l = log_odds_[index(i, j)];
    l = std::clamp(l + delta, l_min_, l_max_);
    observed_[index(i, j)] = 1;
    return true;
  }

  int width_;
  int height_;
  double resolution_;
  Pose2 origin_;
  LogOddsParams params_;
  float l_hit_ = 0.0f, l_miss_ = 0.0f, l_min_ = 0.0f, l_max_ = 0.0f;
  std::vector<float> log_odds_;
  std::vector<std::uint8_t> observed_;
  std::size_t ignored_updates_ = 0;
};

/// A picture of the grid, one pixel per cell, +y up: free white, occupied
/// black, unknown grey. The origin's yaw is not drawn.
[[nodiscard]] inline viz::RgbImage render_grid(const OccupancyGrid& grid) {
  viz::RgbImage image(grid.width(), grid.height(), viz::colors::kUnknownGrey);
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      const CellState s = grid.state(i, j);
      if (s == CellState::kUnknown) continue;
      // Image row 0 is the top, which is the grid's last row.
      image.set(i, grid.height() - 1 - j, s == CellState::kFree ? viz::colors::kWhite : viz::colors::kBlack);
    }
  }
  return image;
}

}  // namespace travkit::mapping
