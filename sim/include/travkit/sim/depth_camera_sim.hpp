#pragma once
// A simulated structured-light depth camera (Kinect v1, Astra): one ray per
// pixel through the pinhole model of sensors/depth_camera.hpp.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/pose.hpp"
#include "travkit/sensors/depth_camera.hpp"
#include "travkit/sim/noise.hpp"
#include "travkit/sim/ray.hpp"
#include "travkit/sim/scene.hpp"

namespace travkit::sim {

/// The optical frame pose of a camera whose body frame (REP-103) sits at
/// T_world_body: T_world_body * sensors::T_body_optical().
[[nodiscard]] inline Pose3d world_optical_from_body(const Pose3d& T_world_body) noexcept {
  return T_world_body * sensors::T_body_optical();
}

/// Renders depth images from T_world_optical (z forward, x right, y down).
/// Pixel i looks along (ray_x[i], ray_y[i], 1) of sensors::DepthRays, the
/// directions back_project uses, so without noise a back-projected pixel is
/// the hit point to float precision. Noise acts on the depth z with
/// sigma(z) = sigma_m + k z^2; scaling z moves the point along its ray.
class DepthCameraSimulator {
 public:
  /// \throw travkit::Error when the intrinsics or the noise model fail validate().
  DepthCameraSimulator(const sensors::PinholeIntrinsics& intrinsics, const RangeNoise& noise, std::uint64_t seed)
      : rays_(intrinsics), noise_(noise, seed) {}

  [[nodiscard]] const sensors::DepthRays& rays() const noexcept { return rays_; }
  [[nodiscard]] const sensors::PinholeIntrinsics& intrinsics() const noexcept { return rays_.intrinsics(); }

  /// Row-major depth [m] along the optical z axis, width x height pixels: NaN
  /// where no surface is hit or the measured depth lies outside
  /// [range_min_m, range_max_m]. `depth_m` is resized only when its size differs.
  void render(const Scene& scene, const Pose3d& T_world_optical, std::vector<float>& depth_m) {
    const sensors::PinholeIntrinsics& k = rays_.intrinsics();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    if (depth_m.size() != rays_.size()) depth_m.resize(rays_.size());
    const Eigen::Matrix3d R_world_optical = T_world_optical.linear();
    Ray ray;
    ray.origin = T_world_optical.translation();
    for (std::size_t i = 0; i < rays_.size(); ++i) {
      const Eigen::Vector3d through(double(rays_.ray_x()[i]), double(rays_.ray_y()[i]), 1.0);
      const double length = through.norm();  // ray distance per metre of depth
      ray.direction = R_world_optical * (through / length);
      // range_max bounds z, so the cast may reach farther on oblique pixels.
      const std::optional<RayHit> hit = scene.cast(ray, double(k.range_max_m) * length);
      const double z = hit ? noise_.perturb(hit->distance / length) : std::numeric_limits<double>::quiet_NaN();
      const bool valid = z >= double(k.range_min_m) && z <= double(k.range_max_m);
      depth_m[i] = valid ? static_cast<float>(z) : nan;
    }
  }

  /// render() from the body pose, through the constant T_body_optical.
  void render_from_body(const Scene& scene, const Pose3d& T_world_body, std::vector<float>& depth_m) {
    render(scene, world_optical_from_body(T_world_body), depth_m);
  }

  /// The integer image a Kinect driver delivers: depth / depth_scale rounded
  /// to the nearest unit (millimetres by default), 0 for no return and for
  /// depths the 16 bits cannot hold.
  void render_mm(const Scene& scene, const Pose3d& T_world_optical, std::vector<std::uint16_t>& depth) {
    render(scene, T_world_optical, depth_m_);
    if (depth.size() != depth_m_.size()) depth.resize(depth_m_.size());
    const double scale = double(rays_.intrinsics().depth_scale);
    for (std::size_t i = 0; i < depth_m_.size(); ++i) {
      const double units = std::round(double(depth_m_[i]) / scale);
      // NaN fails the comparison and reads 0 like a missing return.
      depth[i] = units >= 1.0 && units <= 65535.0 ? static_cast<std::uint16_t>(units) : std::uint16_t{0};
    }
  }

  /// The organized cloud [m] in the optical frame, width x height points
  /// (307,200 at 640 x 480), NaN points kept where render() gives NaN.
  void cloud(const Scene& scene, const Pose3d& T_world_optical, std::vector<Eigen::Vector3f>& out) {
    render(scene, T_world_optical, depth_m_);
    sensors::back_project(rays_, depth_m_.data(), rays_.width(), rays_.height(), out);
  }

 private:
  sensors::DepthRays rays_;
  NoiseSource noise_;
  std::vector<float> depth_m_;  // scratch of render_mm and cloud, kept to reuse its memory
};

}  // namespace travkit::sim
