#pragma once
// PointCloud2 -> LaserScan with pointcloud_to_laserscan's parameter names,
// units and output conventions, through pff::Filter: the logic of the ROS 1
// node pff_node (ros/travkit_ros), kept free of ROS so a ROS 2
// node can use it as it is (docs/ros.md).
#include <cmath>
#include <optional>

#include <Eigen/Geometry>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/pff/filter.hpp"
#include "travkit/pff/floor_calibration.hpp"

namespace travkit::ros {

/// pointcloud_to_laserscan's parameters where they apply, plus PFF's. Its
/// defaults where they are finite; heights are measured from the floor in
/// the base frame (pointcloud_to_laserscan: in target_frame, or the cloud's
/// frame), so a cloud in a sensor frame needs the sensor's pose in `pff`.
struct CloudToScanParams {
  double min_height = 0.05;        ///< [m] above the floor: lower points are no obstacle (PFF's ground clearance)
  double max_height = 0.40;        ///< [m] above the floor: higher points cannot touch the robot (PFF's h_r)
  double angle_min = -kPi<double>;  ///< [rad] first beam, counter-clockwise from the base's +x
  double angle_max = kPi<double>;   ///< [rad] last beam at most here; angle_max - angle_min <= 2 pi
  double angle_increment = kPi<double> / 180;  ///< [rad] between beams (PFF's bin width R)
  double scan_time = 1.0 / 30.0;   ///< [s] written into the scan, as pointcloud_to_laserscan does
  double range_min = 0.05;         ///< [m] horizontal distance, >= 1e-4 (pointcloud_to_laserscan allows 0)
  double range_max = 30.0;         ///< [m] horizontal distance, finite (pointcloud_to_laserscan: unbounded)
  bool use_inf = true;             ///< a beam with no return reads +inf; false: range_max + inf_epsilon
  double inf_epsilon = 1.0;        ///< [m] see use_inf, >= 0
  /// PFF's own: the sensor's pose in the base frame (T_base_sensor, z = the
  /// sensor's height above the floor), the floor band and the stair rule.
  /// Its height, angle and range fields are overwritten by the ones above.
  pff::PffParams pff;
  /// Take the sensor's height, roll and pitch from the floor in the data
  /// (pff::FloorTracker, one cheap update per frame, a RANSAC fit when
  /// lost) instead of pff.T_base_sensor; its x, y and yaw stay.
  bool auto_floor = false;
  pff::FloorTrackerParams floor;   ///< the tracker's parameters (up and forward in the sensor frame...)

  /// The filter's parameters: `pff` with the fields above, the field of view
  /// centred on +x (the scan is turned back to angle_min afterwards).
  [[nodiscard]] pff::PffParams filter_params() const {
    pff::PffParams p = pff;
    p.robot_height_m = static_cast<float>(max_height);
    p.min_obstacle_height_m = static_cast<float>(min_height);
    p.fov_deg = static_cast<float>(rad_to_deg(angle_max - angle_min));
    p.fov_deg = p.fov_deg > 360.0f ? 360.0f : p.fov_deg;  // 2 pi in double may round above 360 in float
    p.resolution_deg = static_cast<float>(rad_to_deg(angle_increment));
    p.range_min_m = static_cast<float>(range_min);
    p.range_max_m = static_cast<float>(range_max);
    p.no_return = pff::NoReturn::kInfinity;
    return p;
  }

  /// [rad] the middle of [angle_min, angle_max]: PFF's bins are centred on
  /// +x, so the filter works in the base frame turned by this much.
  [[nodiscard]] double centre_angle() const noexcept { return 0.5 * (angle_min + angle_max); }

  /// \throw travkit::Error naming the first parameter out of its range,
  ///        with pointcloud_to_laserscan's name.
  void validate() const {
    using travkit::detail::throw_error;
    if (!(std::isfinite(angle_min) && std::isfinite(angle_max) && angle_max > angle_min))
      throw_error("angle_min = ", angle_min, " and angle_max = ", angle_max, " rad must be finite with angle_min < angle_max");
    if (!(angle_max - angle_min <= 2.0 * kPi<double> + 1e-6))
      throw_error("angle_max - angle_min = ", angle_max - angle_min, " rad must be at most 2 pi");
    if (!(std::isfinite(angle_increment) && angle_increment > 0.0 && angle_increment <= angle_max - angle_min))
      throw_error("angle_increment = ", angle_increment, " rad must be in (0, angle_max - angle_min]");
    if (!(std::isfinite(min_height) && std::isfinite(max_height) && max_height > 0.0))
      throw_error("min_height = ", min_height, " and max_height = ", max_height, " m must be finite, max_height > 0");
    if (!(min_height >= double(pff.floor_tolerance_m) && min_height <= max_height))
      throw_error("min_height = ", min_height, " m must be in [floor_tolerance = ", pff.floor_tolerance_m,
                  ", max_height = ", max_height, "]: lower points are floor, not obstacles");
    if (!(range_min >= double(pff::PffParams::kMinRangeM) && range_min < range_max && std::isfinite(range_max)))
      throw_error("range_min = ", range_min, " and range_max = ", range_max, " m must satisfy ",
                  pff::PffParams::kMinRangeM, " <= range_min < range_max < inf");
    if (!(std::isfinite(inf_epsilon) && inf_epsilon >= 0.0))
      throw_error("inf_epsilon = ", inf_epsilon, " m must be finite and >= 0");
    if (!(std::isfinite(scan_time) && scan_time >= 0.0)) throw_error("scan_time = ", scan_time, " s must be finite and >= 0");
    filter_params().validate();
    if (auto_floor) floor.validate();
  }
};

/// The converter: one Filter (rebuilt only when auto_floor moves the floor
/// by more than 2 mm or 0.1 deg), an optional FloorTracker, and the scan in
/// pointcloud_to_laserscan's conventions.
class CloudToScan {
 public:
  /// \throw travkit::Error when params.validate() does.
  explicit CloudToScan(const CloudToScanParams& params)
      : params_((params.validate(), params)), filter_(params_for(params.pff.T_base_sensor)),
        tracker_(params.auto_floor ? params.floor : pff::FloorTrackerParams{}) {}

  [[nodiscard]] const CloudToScanParams& params() const noexcept { return params_; }

  /// A new sensor pose in the base frame for the clouds that follow (from a
  /// tf lookup, say): replaces params().pff.T_base_sensor without rebuilding
  /// the filter (pff::Filter::set_T_base_sensor: nothing is allocated).
  /// \throw travkit::Error for a pose PffParams::validate_sensor_pose
  ///        refuses, and with auto_floor, where the floor gives the pose.
  void set_T_base_sensor(const Pose3d& T_base_sensor) {
    if (params_.auto_floor) {
      travkit::detail::throw_error("CloudToScan::set_T_base_sensor: not with auto_floor, which takes the pose from the floor");
    }
    filter_.set_T_base_sensor(turned_to_centre(T_base_sensor));
    params_.pff.T_base_sensor = T_base_sensor;
    T_base_sensor_ = T_base_sensor;
  }

  /// Filters one cloud (any type pff::Filter reads, e.g. PointCloud2MessageView::view())
  /// stamped `stamp` [s]. The reference stays valid until the next call.
  template <class Cloud>
  const LaserScan& process(const Cloud& cloud, double stamp) {
    if (params_.auto_floor) track_floor(cloud);
    return finish(filter_.process(cloud, stamp));
  }

  /// The same, levelled by an accelerometer's gravity reading in the cloud's
  /// frame (pff::Filter::process); with auto_floor the floor wins.
  template <class Cloud>
  const LaserScan& process(const Cloud& cloud, double stamp, const Eigen::Vector3f& gravity_in_sensor) {
    if (params_.auto_floor) {
      track_floor(cloud);
      if (floor_used_) return finish(filter_.process(cloud, stamp));
    }
    return finish(filter_.process(cloud, stamp, gravity_in_sensor));
  }

  [[nodiscard]] const LaserScan& scan() const noexcept { return scan_; }
  [[nodiscard]] const pff::FrameStats& stats() const noexcept { return filter_.stats(); }
  /// The last floor the tracker gave (found = false before the first fit).
  [[nodiscard]] const pff::FloorPlane& floor() const noexcept { return tracker_.plane(); }
  /// The scan frame in the base frame: on the floor under the sensor, the base's axes.
  [[nodiscard]] Pose3d T_base_scan() const noexcept {
    return pff::PointTransform::scan_origin_in_base(T_base_sensor_);
  }

 private:
  pff::PffParams params_for(const Pose3d& T_base_sensor) {
    T_base_sensor_ = T_base_sensor;
    pff::PffParams p = params_.filter_params();
    p.T_base_sensor = turned_to_centre(T_base_sensor);
    return p;
  }

  /// The pose the filter uses: the base frame turned so that +x points at
  /// the middle of the scan (PFF's bins are centred on +x).
  [[nodiscard]] Pose3d turned_to_centre(const Pose3d& T_base_sensor) const {
    return Eigen::AngleAxisd(-params_.centre_angle(), Eigen::Vector3d::UnitZ()) * T_base_sensor;
  }

  template <class Cloud>
  void track_floor(const Cloud& cloud) {
    const pff::FloorPlane& plane = tracker_.update(cloud);
    if (!plane.found) return;
    if (floor_used_ && std::abs(plane.height_m - used_.height_m) <= kRebuildHeightM &&
        plane.normal.dot(used_.normal) >= std::cos(kRebuildAngleRad)) {
      return;
    }
    const Eigen::Matrix3d R = params_.pff.T_base_sensor.linear();
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    Pose3d T = plane.T_base_sensor(params_.floor.calibration.forward_in_sensor, yaw);
    T.translation().x() = params_.pff.T_base_sensor.translation().x();
    T.translation().y() = params_.pff.T_base_sensor.translation().y();
    filter_ = pff::Filter(params_for(T));
    used_ = plane;
    floor_used_ = true;
  }

  const LaserScan& finish(const LaserScan& filtered) {
    scan_ = filtered;
    const auto centre = static_cast<float>(params_.centre_angle());
    scan_.angle_min += centre;
    scan_.angle_max += centre;
    scan_.scan_time = static_cast<float>(params_.scan_time);
    if (!params_.use_inf) {
      const auto finite_no_return = static_cast<float>(params_.range_max + params_.inf_epsilon);
      for (float& r : scan_.ranges) {
        if (std::isinf(r)) r = finite_no_return;
      }
    }
    return scan_;
  }

  static constexpr float kRebuildHeightM = 0.002f;
  static constexpr float kRebuildAngleRad = 0.00175f;

  CloudToScanParams params_;
  Pose3d T_base_sensor_ = Pose3d::Identity();
  pff::Filter filter_;
  pff::FloorTracker tracker_;
  pff::FloorPlane used_;
  bool floor_used_ = false;
  LaserScan scan_;
};

}  // namespace travkit::ros
