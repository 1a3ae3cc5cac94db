#pragma once
// The Gaussian mixture of Algorithm 1: one Gaussian of pressure per floor
// visited, with BestFloor, NewGM and UpdateGM. Pressures here are relative
// to the drift offset the estimator tracks (absolute = relative + drift),
// so a floor's mean stays valid however the weather moves.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace travkit::floors {

/// One floor's Gaussian in drift-corrected pressure.
struct FloorGaussian {
  int id = 0;                ///< unique, in order of discovery (not the physical order, paper Sec. V-E)
  double mean_pa = 0.0;      ///< [Pa] drift-corrected mean pressure
  double weight_s = 0.0;     ///< [s] steady time this Gaussian has seen
  double sum_sq_dev = 0.0;   ///< [Pa^2 s] time-weighted squared deviations from the mean
  double learned_s = 0.0;    ///< [s] steady time that went into the mean (first visit only)
  double last_seen_s = 0.0;  ///< [s] timestamp of the last sample on this floor

  /// [Pa^2] time-weighted variance of the drift-corrected samples; 0 before any.
  [[nodiscard]] double variance_pa2() const noexcept { return weight_s > 0.0 ? sum_sq_dev / weight_s : 0.0; }
};

/// Result of BestFloor.
struct FloorMatch {
  int id = -1;                                                  ///< nearest floor; -1 when there is none
  double mahalanobis = std::numeric_limits<double>::infinity();  ///< its distance in sigmas
};

/// The floors seen so far. Storage is reserved once for `max_floors`, so no
/// call allocates; BestFloor is O(floors) and runs once per transition,
/// UpdateGM is O(1) and runs once per steady sample.
class FloorMixture {
 public:
  explicit FloorMixture(std::size_t max_floors) : max_floors_(max_floors) { floors_.reserve(max_floors); }

  void clear() noexcept { floors_.clear(); }
  [[nodiscard]] bool full() const noexcept { return floors_.size() >= max_floors_; }
  [[nodiscard]] const std::vector<FloorGaussian>& floors() const noexcept { return floors_; }
  [[nodiscard]] const FloorGaussian& operator[](int id) const noexcept { return floors_[std::size_t(id)]; }

  /// BestFloor: the floor whose Gaussian is nearest, in Mahalanobis distance,
  /// to a window mean `mean_pa` (drift-corrected). Each sigma^2 is the floor's
  /// variance, at least `min_sigma_pa`^2, plus `extra_variance_pa2` for the
  /// drift that may have built up since the offset was last measured, plus
  /// (`scale_sigma` * its distance from `reference_pa`)^2: the pressure
  /// difference between two floors scales with the air column's density, so
  /// it is known only to a fraction of itself (see
  /// FloorEstimatorParams::height_scale_sigma). `reference_pa` is the floor
  /// the transition left; NaN (no such floor) leaves the term out.
  [[nodiscard]] FloorMatch best_floor(double mean_pa, double min_sigma_pa, double extra_variance_pa2,
                                      double reference_pa = std::numeric_limits<double>::quiet_NaN(),
                                      double scale_sigma = 0.0) const noexcept {
    FloorMatch best;
    for (const FloorGaussian& floor : floors_) {
      const double sigma2 = match_variance_pa2(floor, min_sigma_pa, extra_variance_pa2, reference_pa, scale_sigma);
      const double distance = std::abs(mean_pa - floor.mean_pa) / std::sqrt(sigma2);
      if (distance < best.mahalanobis) best = {floor.id, distance};
    }
    return best;
  }

  /// [Pa^2] the variance best_floor() gives `floor`, with the same arguments.
  [[nodiscard]] static double match_variance_pa2(const FloorGaussian& floor, double min_sigma_pa,
                                                 double extra_variance_pa2, double reference_pa,
                                                 double scale_sigma) noexcept {
    const double span = std::isnan(reference_pa) ? 0.0 : scale_sigma * (floor.mean_pa - reference_pa);
    return std::max(floor.variance_pa2(), min_sigma_pa * min_sigma_pa) + extra_variance_pa2 + span * span;
  }

  /// NewGM: a floor centred on `mean_pa`, seen at `t_s`. Callers check full() first.
  int add_floor(double mean_pa, double t_s) {
    FloorGaussian floor;
    floor.id = static_cast<int>(floors_.size());
    floor.mean_pa = mean_pa;
    floor.last_seen_s = t_s;
    floors_.push_back(floor);  // within the reserved capacity: never reallocates
    return floor.id;
  }

  /// UpdateGM with one steady sample `value_pa` (drift-corrected) held for
  /// `dt_s` [s]. While the floor has learned less than `learning_s` the mean
  /// moves too (weighted running mean, West 1979); afterwards only the
  /// spread is updated, so slow change is left to the drift offset.
  void update(int id, double value_pa, double dt_s, double t_s, double learning_s) noexcept {
    FloorGaussian& floor = floors_[std::size_t(id)];
    floor.last_seen_s = t_s;
    if (!(dt_s > 0.0)) return;
    const double before = value_pa - floor.mean_pa;
    if (floor.learned_s < learning_s) {
      const double step = std::min(dt_s, learning_s - floor.learned_s);
      floor.learned_s += step;
      floor.mean_pa += before * step / floor.learned_s;
    }
    floor.weight_s += dt_s;
    floor.sum_sq_dev += dt_s * before * (value_pa - floor.mean_pa);
  }

 private:
  std::size_t max_floors_;
  std::vector<FloorGaussian> floors_;
};

}  // namespace travkit::floors
