#pragma once
// travkit <-> OctoMap. Link travkit::octomap to use it.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Geometry>
#include <octomap/OcTree.h>
#include <octomap/Pointcloud.h>

#include "travkit/core/cloud_traits.hpp"
#include "travkit/core/error.hpp"

namespace travkit::adapters {

/// Copies the finite points of any travkit cloud into an octomap::Pointcloud,
/// the input of octomap::OcTree::insertPointCloud. NaN and inf points are
/// dropped: OctoMap would otherwise trace rays to them.
template <class Cloud>
octomap::Pointcloud to_octomap_pointcloud(const Cloud& cloud) {
  octomap::Pointcloud out;
  out.reserve(cloud_size(cloud));
  for_each_point(cloud, [&](std::size_t, float x, float y, float z) {
    if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) out.push_back(x, y, z);
  });
  return out;
}

/// The reduction applied before a cloud's rays are cast into an OcTree.
struct OctomapInsertParams {
  double max_range_m = -1.0;  ///< [m] longer beams clear free space up to here and mark nothing (OctoMap's maxrange); <= 0: no limit
  double min_range_m = 0.0;   ///< [m] >= 0: nearer returns (the robot's own body) are dropped
  bool use_height_band = false;  ///< keep only returns with band_min_z_m <= z <= band_max_z_m in the map frame
  double band_min_z_m = -std::numeric_limits<double>::infinity();  ///< [m] map frame
  double band_max_z_m = std::numeric_limits<double>::infinity();   ///< [m] map frame
  bool deduplicate = true;  ///< one ray per end voxel (to its first return) instead of one per return
  bool prune = false;       ///< prune the tree after the update, as OctoMap's non-lazy updates do as they go

  /// \throw travkit::Error naming the first field out of range.
  void validate() const {
    using travkit::detail::throw_error;
    if (std::isnan(max_range_m)) throw_error("OctomapInsertParams: max_range_m is NaN");
    if (!(min_range_m >= 0.0) || !std::isfinite(min_range_m))
      throw_error("OctomapInsertParams: min_range_m = ", min_range_m, " must be finite and >= 0");
    if (max_range_m > 0.0 && !(min_range_m < max_range_m))
      throw_error("OctomapInsertParams: min_range_m = ", min_range_m, " must be < max_range_m = ", max_range_m);
    if (use_height_band && !(band_min_z_m <= band_max_z_m))
      throw_error("OctomapInsertParams: band_min_z_m = ", band_min_z_m, " must be <= band_max_z_m = ", band_max_z_m);
  }
};

/// What one insert() did.
struct OctomapInsertStats {
  std::size_t input_points = 0;
  std::size_t non_finite = 0;     ///< NaN/inf points dropped
  std::size_t too_near = 0;       ///< closer than min_range_m
  std::size_t out_of_band = 0;    ///< outside the height band
  std::size_t out_of_tree = 0;    ///< end voxel outside the tree's key range
  std::size_t truncated = 0;      ///< beyond max_range_m: free space only
  std::size_t rays = 0;           ///< rays cast after de-duplication
  std::size_t occupied_cells = 0; ///< voxels updated as hits
  std::size_t free_cells = 0;     ///< voxels updated as misses
};

namespace detail {

/// Open-addressing set of OcTree keys packed into 48 bits: OctoMap's KeySet
/// (a std::unordered_set) allocates a node per key and dominates the cost of
/// collecting a frame's free cells. Cleared in O(size), not O(capacity).
class PackedKeySet {
 public:
  static std::uint64_t pack(const octomap::OcTreeKey& k) noexcept {
    return (std::uint64_t(k[0]) << 32) | (std::uint64_t(k[1]) << 16) | std::uint64_t(k[2]);
  }
  static octomap::OcTreeKey unpack(std::uint64_t v) noexcept {
    return {static_cast<octomap::key_type>(v >> 32), static_cast<octomap::key_type>(v >> 16),
            static_cast<octomap::key_type>(v)};
  }
  /// True when the key was not in the set yet.
  bool insert(std::uint64_t key) {
    if (2 * (keys_.size() + 1) > slots_.size()) grow();
    std::size_t i = slot(key);
    while (slots_[i] != kEmpty) {
      if (slots_[i] == key) return false;
      i = (i + 1) & mask_;
    }
    slots_[i] = key;
    keys_.push_back(key);
    return true;
  }
  [[nodiscard]] bool contains(std::uint64_t key) const noexcept {
    if (slots_.empty()) return false;
    for (std::size_t i = slot(key); slots_[i] != kEmpty; i = (i + 1) & mask_) {
      if (slots_[i] == key) return true;
    }
    return false;
  }
  void clear() noexcept {
    for (std::uint64_t key : keys_) {
      std::size_t i = slot(key);
      while (slots_[i] != key) i = (i + 1) & mask_;
      slots_[i] = kEmpty;
    }
    keys_.clear();
  }
  [[nodiscard]] const std::vector<std::uint64_t>& keys() const noexcept { return keys_; }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
  [[nodiscard]] std::size_t slot(std::uint64_t key) const noexcept {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_) & mask_;
  }
  void grow() {
    const std::size_t capacity = slots_.empty() ? 1024 : 2 * slots_.size();
    slots_.assign(capacity, kEmpty);
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    for (std::uint64_t key : keys_) {
      std::size_t i = slot(key);
      while (slots_[i] != kEmpty) i = (i + 1) & mask_;
      slots_[i] = key;
    }
  }

  std::vector<std::uint64_t> slots_;
  std::vector<std::uint64_t> keys_;
  std::size_t mask_ = 0;
  unsigned shift_ = 64;
};

}  // namespace detail

/// Inserts clouds into an octomap::OcTree after a reduction step: NaN/inf,
/// too-near and (optionally) out-of-band returns are dropped, returns that
/// end in one voxel share one ray, and the free cells of all rays are
/// collected in an open-addressing set before one lazy update per cell and
/// one updateInnerOccupancy(). The cells updated are those of OctoMap's
/// insertPointCloud (free = every voxel a ray crosses, minus the hit voxels,
/// each updated once) but for the rays de-duplication drops; the remaining
/// cost is OctoMap's own: the ray walk (computeRayKeys) and one tree
/// descent per updated cell. Owns its buffers: after a few frames no
/// allocation happens per frame.
class OctomapInserter {
 public:
  /// \throw travkit::Error when params fail validate().
  explicit OctomapInserter(const OctomapInsertParams& params = {}) : params_(params) { params_.validate(); }

  [[nodiscard]] const OctomapInsertParams& params() const noexcept { return params_; }

  /// Inserts `cloud`, given in the sensor frame, taken at T_map_sensor
  /// (e.g. HybridPose's T_map_base * T_base_sensor). Returns this frame's counts.
  template <class Cloud>
  const OctomapInsertStats& insert(octomap::OcTree& tree, const Cloud& cloud, const Eigen::Isometry3d& T_map_sensor) {
    stats_ = {};
    stats_.input_points = cloud_size(cloud);
    occupied_.clear();
    free_.clear();
    truncated_ends_.clear();
    const Eigen::Matrix3f R = T_map_sensor.linear().cast<float>();
    const Eigen::Vector3f t = T_map_sensor.translation().cast<float>();
    const octomap::point3d origin(t.x(), t.y(), t.z());
    const bool limited = params_.max_range_m > 0.0;
    const auto max_range_sq = static_cast<float>(params_.max_range_m * params_.max_range_m);
    const auto min_range_sq = static_cast<float>(params_.min_range_m * params_.min_range_m);
    const auto max_range = static_cast<float>(params_.max_range_m);
    for_each_point(cloud, [&](std::size_t, float x, float y, float z) {
      if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) {
        ++stats_.non_finite;
        return;
      }
      const Eigen::Vector3f p_sensor(x, y, z);
      const float range_sq = p_sensor.squaredNorm();
      if (range_sq < min_range_sq) {
        ++stats_.too_near;
        return;
      }
      const Eigen::Vector3f p = R * p_sensor + t;
      if (params_.use_height_band && !(double(p.z()) >= params_.band_min_z_m && double(p.z()) <= params_.band_max_z_m)) {
        ++stats_.out_of_band;
        return;
      }
      const bool cut = limited && range_sq > max_range_sq;
      const Eigen::Vector3f end = cut ? Eigen::Vector3f(t + (p - t) * (max_range / std::sqrt(range_sq))) : p;
      octomap::OcTreeKey key;
      if (!tree.coordToKeyChecked(octomap::point3d(end.x(), end.y(), end.z()), key)) {
        ++stats_.out_of_tree;
        return;
      }
      stats_.truncated += cut ? 1 : 0;
      const std::uint64_t packed = detail::PackedKeySet::pack(key);
      if (cut) {
        if (!params_.deduplicate || truncated_ends_.insert(packed)) cast(tree, origin, end);
      } else if (occupied_.insert(packed) || !params_.deduplicate) {
        cast(tree, origin, end);
      }
    });
    for (std::uint64_t key : free_.keys()) {
      if (occupied_.contains(key)) continue;
      tree.updateNode(detail::PackedKeySet::unpack(key), false, true);
      ++stats_.free_cells;
    }
    for (std::uint64_t key : occupied_.keys()) tree.updateNode(detail::PackedKeySet::unpack(key), true, true);
    stats_.occupied_cells = occupied_.keys().size();
    tree.updateInnerOccupancy();
    if (params_.prune) tree.prune();
    return stats_;
  }

  [[nodiscard]] const OctomapInsertStats& stats() const noexcept { return stats_; }

 private:
  void cast(octomap::OcTree& tree, const octomap::point3d& origin, const Eigen::Vector3f& end) {
    ++stats_.rays;
    if (!tree.computeRayKeys(origin, octomap::point3d(end.x(), end.y(), end.z()), ray_)) return;
    for (const octomap::OcTreeKey& k : ray_) free_.insert(detail::PackedKeySet::pack(k));
  }

  OctomapInsertParams params_;
  OctomapInsertStats stats_;
  detail::PackedKeySet occupied_;
  detail::PackedKeySet free_;
  detail::PackedKeySet truncated_ends_;
  octomap::KeyRay ray_;
};

/// One-shot OctomapInserter(params).insert(tree, cloud, T_map_sensor).
/// \throw travkit::Error when params fail validate().
template <class Cloud>
OctomapInsertStats insert_reduced(octomap::OcTree& tree, const Cloud& cloud, const Eigen::Isometry3d& T_map_sensor,
                                  const OctomapInsertParams& params = {}) {
  OctomapInserter inserter(params);
  return inserter.insert(tree, cloud, T_map_sensor);
}

}  // namespace travkit::adapters
