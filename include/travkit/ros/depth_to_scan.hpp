#pragma once
// depth Image + CameraInfo -> LaserScan with depthimage_to_laserscan's
// parameter names where they apply, through pff::DepthImageFilter: the
// logic of the ROS 1 node depth_pff_node (ros/travkit_ros), free of ROS.
#include <algorithm>
#include <cmath>
#include <optional>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/pff/depth_image_filter.hpp"
#include "travkit/ros/depth_image.hpp"
#include "travkit/sensors/depth_camera.hpp"

namespace travkit::ros {

/// depthimage_to_laserscan's range_min, range_max and scan_time, and PFF's
/// height band in place of its scan_height (a band of image rows): every
/// row takes part, and a pixel counts as an obstacle when its point lies
/// between min_height and max_height above the floor.
struct DepthToScanParams {
  double range_min = 0.45;      ///< [m] horizontal distance (depthimage_to_laserscan's default)
  double range_max = 10.0;      ///< [m] horizontal distance, finite
  double scan_time = 0.033;     ///< [s] written into the scan (depthimage_to_laserscan's default)
  double min_height = 0.05;     ///< [m] above the floor: lower points are no obstacle
  double max_height = 0.40;     ///< [m] above the floor: higher points cannot touch the robot
  /// [rad] beam spacing; 0 = the image's mean column spacing
  /// (horizontal field of view / width), as depthimage_to_laserscan's one beam per column.
  double angle_increment = 0.0;
  double depth_min = 0.0;       ///< [m] nearer depths are invalid (0 is always "no return")
  double depth_max = 20.0;      ///< [m] farther depths are invalid
  /// PFF's own: pff.T_base_sensor is the camera's *body* pose in the base
  /// frame (x forward, z up; z = its height above the floor); the optical
  /// rotation is added here. The stair rule, floor band and no-return policy
  /// as in pff::PffParams; heights, ranges and angles are overwritten.
  pff::PffParams pff;

  /// \throw travkit::Error naming the first parameter out of its range.
  void validate() const {
    using travkit::detail::throw_error;
    if (!(range_min >= double(pff::PffParams::kMinRangeM) && range_min < range_max && std::isfinite(range_max)))
      throw_error("range_min = ", range_min, " and range_max = ", range_max, " m must satisfy ",
                  pff::PffParams::kMinRangeM, " <= range_min < range_max < inf");
    if (!(std::isfinite(min_height) && std::isfinite(max_height) && min_height <= max_height && max_height > 0.0))
      throw_error("min_height = ", min_height, " and max_height = ", max_height, " m must be finite, min <= max, max > 0");
    if (!(std::isfinite(angle_increment) && angle_increment >= 0.0))
      throw_error("angle_increment = ", angle_increment, " rad must be finite and >= 0 (0: one beam per column)");
    if (!(depth_min >= 0.0 && depth_min < depth_max && std::isfinite(depth_max)))
      throw_error("depth_min = ", depth_min, " and depth_max = ", depth_max, " m must satisfy 0 <= min < max < inf");
    if (!(std::isfinite(scan_time) && scan_time >= 0.0)) throw_error("scan_time = ", scan_time, " s must be finite and >= 0");
    // The rest (heights against the floor band, the stair rule) does not
    // depend on the camera: checked now with nominal intrinsics, so a bad
    // value is reported at start-up rather than at the first image.
    filter_params(sensors::PinholeIntrinsics{}).validate();
  }

  /// The filter's parameters for a camera of intrinsics `k`: the field of
  /// view is the image's horizontal one, centred on +x of the base.
  [[nodiscard]] pff::PffParams filter_params(const sensors::PinholeIntrinsics& k) const {
    pff::PffParams p = pff;
    p.T_base_sensor = pff.T_base_sensor * sensors::T_body_optical();
    p.robot_height_m = static_cast<float>(max_height);
    p.min_obstacle_height_m = static_cast<float>(min_height);
    p.range_min_m = static_cast<float>(range_min);
    p.range_max_m = static_cast<float>(range_max);
    const double fov_deg = rad_to_deg(double(sensors::horizontal_fov_rad(k)));
    p.fov_deg = static_cast<float>(std::min(360.0, fov_deg));
    const double increment = angle_increment > 0.0 ? angle_increment : deg_to_rad(fov_deg) / double(k.width);
    p.resolution_deg = static_cast<float>(std::min(double(p.fov_deg), rad_to_deg(increment)));
    return p;
  }
};

/// The converter: builds its DepthImageFilter from the first CameraInfo and
/// again whenever the intrinsics change (a new calibration, another resolution).
class DepthToScan {
 public:
  /// \throw travkit::Error when params.validate() does.
  explicit DepthToScan(const DepthToScanParams& params) : params_((params.validate(), params)) {}

  /// One frame. \throw travkit::Error for a CameraInfo that gives invalid
  /// intrinsics, an image that is no depth image, is malformed or does not
  /// have CameraInfo's size (the node logs it and waits for the next frame).
  template <class ImageMessage, class CameraInfoMessage>
  const LaserScan& process(const ImageMessage& image, const CameraInfoMessage& info, double stamp) {
    const sensors::PinholeIntrinsics k =
        intrinsics_from_camera_info(info, float(params_.depth_min), float(params_.depth_max));
    if (!filter_ || !same(k, intrinsics_)) {
      filter_.emplace(params_.filter_params(k), k);
      intrinsics_ = k;
    }
    buffer_.assign(image);
    scan_ = buffer_.process(*filter_, stamp);
    scan_.scan_time = static_cast<float>(params_.scan_time);
    return scan_;
  }

  [[nodiscard]] const DepthToScanParams& params() const noexcept { return params_; }
  [[nodiscard]] const LaserScan& scan() const noexcept { return scan_; }
  /// Statistics of the last frame. Precondition: process() has run once.
  [[nodiscard]] const pff::FrameStats& stats() const noexcept { return filter_->stats(); }
  [[nodiscard]] bool ready() const noexcept { return filter_.has_value(); }
  /// The scan frame in the base frame (on the floor under the camera).
  [[nodiscard]] Pose3d T_base_scan() const noexcept {
    return pff::PointTransform::scan_origin_in_base(params_.pff.T_base_sensor);
  }

 private:
  static bool same(const sensors::PinholeIntrinsics& a, const sensors::PinholeIntrinsics& b) noexcept {
    return a.fx == b.fx && a.fy == b.fy && a.cx == b.cx && a.cy == b.cy && a.width == b.width &&
           a.height == b.height && a.depth_scale == b.depth_scale && a.range_min_m == b.range_min_m &&
           a.range_max_m == b.range_max_m;
  }

  DepthToScanParams params_;
  sensors::PinholeIntrinsics intrinsics_;
  std::optional<pff::DepthImageFilter> filter_;
  DepthImageBuffer buffer_;
  LaserScan scan_;
};

}  // namespace travkit::ros
