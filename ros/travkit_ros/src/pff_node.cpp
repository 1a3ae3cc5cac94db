// pff_node: sensor_msgs/PointCloud2 on `cloud_in` -> sensor_msgs/LaserScan
// on `scan`, in place of pointcloud_to_laserscan, through travkit's PFF
// (travkit::ros::CloudToScan). With ~target_frame the sensor's pose comes
// from tf for each cloud (tf_sensor_pose.hpp). Parameters and their units:
// docs/ros.md.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>

#include "node_params.hpp"
#include "stats_topic.hpp"
#include "tf_sensor_pose.hpp"
#include "travkit/ros/cloud_to_scan.hpp"
#include "travkit/ros/floors.hpp"
#include "travkit/ros/laser_scan.hpp"
#include "travkit/ros/pointcloud2.hpp"

namespace {

struct Config {
  travkit::ros::CloudToScanParams scan;
  std::string output_frame_id;  ///< "" = target_frame (or <cloud>_footprint, see scan_frame), or the cloud's frame without one
  std::string target_frame;     ///< "" = the sensor pose from the parameters; else from tf
  double transform_tolerance_s = 0.01;  ///< [s] the longest a tf lookup waits
  /// With ~target_frame and the sensor off its origin: broadcast the scan's
  /// frame (the floor under the sensor, target_frame's axes) on tf.
  bool publish_scan_frame = true;
  bool use_imu = false;
  double imu_max_age_s = 0.5;
  int queue_size = 2;
  double report_period_s = 0.0;
  double diagnostics_period_s = 1.0;  ///< [s] wall time between ~stats messages; 0 = every frame
};

Config read_config(travkit_ros::Parameters& p) {
  Config c;
  travkit::ros::CloudToScanParams& s = c.scan;
  c.target_frame = p.get<std::string>("target_frame", "");
  c.transform_tolerance_s = p.get<double>("transform_tolerance", c.transform_tolerance_s);
  if (!std::isfinite(c.transform_tolerance_s) || c.transform_tolerance_s < 0.0) {
    throw travkit_ros::ParameterError("parameter ~transform_tolerance = " + std::to_string(c.transform_tolerance_s) +
                                      " must be >= 0 [s]");
  }
  if (!c.target_frame.empty() && !travkit_ros::kHaveTf2) {
    throw travkit_ros::ParameterError(
        "parameter ~target_frame = '" + c.target_frame +
        "' needs tf, and this pff_node was built without tf2_ros (Debian: libtf2-ros-dev; rebuild after installing "
        "it), or give the sensor's pose in the base frame with ~sensor_x, ~sensor_y, ~sensor_height, ~sensor_roll, "
        "~sensor_pitch, ~sensor_yaw instead");
  }
  const int concurrency = p.get<int>("concurrency_level", 1);
  if (concurrency != 1) ROS_WARN("pff_node: ~concurrency_level = %d: one cloud is filtered at a time", concurrency);
  s.min_height = p.get<double>("min_height", s.min_height);
  s.max_height = p.get<double>("max_height", s.max_height);
  s.angle_min = p.get<double>("angle_min", s.angle_min);
  s.angle_max = p.get<double>("angle_max", s.angle_max);
  s.angle_increment = p.get<double>("angle_increment", s.angle_increment);
  s.scan_time = p.get<double>("scan_time", s.scan_time);
  s.range_min = p.get<double>("range_min", s.range_min);
  s.range_max = p.get<double>("range_max", s.range_max);
  s.use_inf = p.get<bool>("use_inf", s.use_inf);
  s.inf_epsilon = p.get<double>("inf_epsilon", s.inf_epsilon);
  s.pff.T_base_sensor = travkit_ros::read_sensor_pose(p, 0.40);
  travkit_ros::read_stair_params(p, s.pff);
  s.pff.intensity_field = p.get<std::string>("intensity_field", "");
  s.auto_floor = p.get<bool>("auto_floor", false);
  if (s.auto_floor && !c.target_frame.empty()) {
    throw travkit_ros::ParameterError("parameters ~auto_floor and ~target_frame exclude each other: the sensor's pose "
                                      "comes either from the floor or from tf");
  }
  c.output_frame_id = p.get<std::string>("output_frame_id", "");
  c.publish_scan_frame = p.get<bool>("publish_scan_frame", c.publish_scan_frame);
  c.use_imu = p.get<bool>("use_imu", false);
  c.imu_max_age_s = p.get<double>("imu_max_age", c.imu_max_age_s);
  c.queue_size = p.get<int>("queue_size", c.queue_size);
  if (c.queue_size < 1) throw travkit_ros::ParameterError("parameter ~queue_size must be >= 1");
  c.report_period_s = p.get<double>("report_period", c.report_period_s);
  c.diagnostics_period_s = travkit_ros::read_diagnostics_period(p);
  return c;
}

class CloudToScanNode {
 public:
  CloudToScanNode(::ros::NodeHandle& nh, ::ros::NodeHandle& private_nh, const Config& config)
      : config_(config), converter_(config.scan), T_base_sensor_(config.scan.pff.T_base_sensor),
        stats_(private_nh, config.diagnostics_period_s) {
    if (!config.target_frame.empty()) {
      tf_ = std::make_unique<travkit_ros::TfSensorPose>(config.target_frame, config.transform_tolerance_s);
    }
    publisher_ = nh.advertise<sensor_msgs::LaserScan>("scan", 10);
    subscriber_ = nh.subscribe("cloud_in", static_cast<std::uint32_t>(config.queue_size), &CloudToScanNode::on_cloud, this);
    if (config.use_imu) imu_subscriber_ = nh.subscribe("imu", 50, &CloudToScanNode::on_imu, this);
  }

  const travkit_ros::Timing& timing() const { return timing_; }

 private:
  void on_imu(const sensor_msgs::Imu::ConstPtr& message) { imu_ = travkit::ros::imu_sample(*message); }

  void on_cloud(const ::ros::MessageEvent<const sensor_msgs::PointCloud2>& event) {
    const sensor_msgs::PointCloud2::ConstPtr& message = event.getConstMessage();
    const auto start = std::chrono::steady_clock::now();
    try {
      if (tf_ && !use_tf_pose(*message)) {
        ++timing_.dropped;
        return;
      }
      const travkit::ros::PointCloud2MessageView cloud(*message);
      const double stamp = travkit::ros::stamp_to_seconds(message->header.stamp);
      const bool level = imu_ && std::abs(imu_->t_s - stamp) <= config_.imu_max_age_s;
      const travkit::LaserScan& scan =
          level ? converter_.process(cloud.view(), stamp, imu_->gravity_in_sensor()) : converter_.process(cloud.view(), stamp);
      travkit::ros::to_scan_message(scan, scan_frame(*message), out_);
      if (tf_ && broadcast_scan_frame()) {
        const Eigen::Vector3d t = T_base_sensor_.translation();
        tf_->broadcast_offset_frame(out_.header.frame_id, t.x(), t.y(), message->header.stamp);
      }
      publisher_.publish(out_);
      stats_.offer(message->header.stamp, converter_.stats(), event.getReceiptTime());
    } catch (const travkit::Error& e) {
      // A malformed cloud is the producer's bug: say so and keep running.
      ++timing_.dropped;
      ROS_ERROR_THROTTLE(1.0, "pff_node: dropped a cloud from frame '%s': %s",
                         message->header.frame_id.c_str(), e.what());
      return;
    }
    timing_.add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (config_.report_period_s > 0.0) {
      ROS_INFO_THROTTLE(config_.report_period_s,
                        "pff_node: %llu clouds (%llu dropped), %.2f ms mean, %.2f ms max; last: %llu points, "
                        "%u beams filled, %u virtual walls",
                        static_cast<unsigned long long>(timing_.frames), static_cast<unsigned long long>(timing_.dropped),
                        timing_.mean_ms(), timing_.max_ms, static_cast<unsigned long long>(converter_.stats().input_points),
                        converter_.stats().filled_bins, converter_.stats().wall_bins);
    }
  }

  /// The scan's frame: ~output_frame_id; else, with ~target_frame, that
  /// frame when the sensor is over its origin, or `<cloud frame>_footprint`
  /// (broadcast on tf) when it is not; else the cloud's frame.
  const std::string& scan_frame(const sensor_msgs::PointCloud2& message) {
    if (!config_.output_frame_id.empty()) return config_.output_frame_id;
    if (!tf_) return message.header.frame_id;
    if (!broadcast_scan_frame()) return tf_->target_frame();
    // Named once per sensor frame, not per cloud.
    if (footprint_source_ != message.header.frame_id) {
      footprint_source_ = message.header.frame_id;
      footprint_frame_ = footprint_source_ + "_footprint";
    }
    return footprint_frame_;
  }

  /// PFF measures ranges from the floor under the sensor (its stair rule
  /// follows the sensor's rays), not from target_frame's origin: a sensor
  /// off that origin needs a frame of its own, which the node broadcasts.
  bool broadcast_scan_frame() const {
    const Eigen::Vector3d t = T_base_sensor_.translation();
    return config_.publish_scan_frame && std::hypot(t.x(), t.y()) > kFootprintToleranceM;
  }

  /// Looks up the cloud's pose in ~target_frame and hands it to the filter
  /// when it changed (no rebuild: CloudToScan::set_T_base_sensor). False,
  /// with a throttled error naming both frames, when tf has none in time.
  bool use_tf_pose(const sensor_msgs::PointCloud2& message) {
    const std::optional<travkit::Pose3d> T = tf_->lookup(message.header.frame_id, message.header.stamp, tf_error_);
    if (!T) {
      ROS_ERROR_THROTTLE(1.0, "pff_node: dropped a cloud: no transform from '%s' to target_frame '%s' at %u.%09u "
                         "within transform_tolerance = %.3f s: %s",
                         message.header.frame_id.c_str(), tf_->target_frame().c_str(), message.header.stamp.sec,
                         message.header.stamp.nsec, config_.transform_tolerance_s, tf_error_.c_str());
      return false;
    }
    if (T->matrix() == T_base_sensor_.matrix()) return true;
    converter_.set_T_base_sensor(*T);
    T_base_sensor_ = *T;
    const Eigen::Vector3d t = T->translation();
    if (std::hypot(t.x(), t.y()) <= kFootprintToleranceM) return true;
    if (broadcast_scan_frame()) {
      ROS_INFO_THROTTLE(10.0, "pff_node: the sensor (frame '%s') is %.3f m, %.3f m from target_frame '%s''s origin: "
                        "the scans are in frame '%s', the floor under the sensor, broadcast on tf",
                        message.header.frame_id.c_str(), t.x(), t.y(), tf_->target_frame().c_str(),
                        scan_frame(message).c_str());
    } else if (config_.output_frame_id.empty()) {
      ROS_WARN_THROTTLE(10.0, "pff_node: the sensor (frame '%s') is %.3f m, %.3f m from target_frame '%s''s origin; "
                        "the scan's ranges are measured from the floor under the sensor: publish that frame (a "
                        "static transform from '%s' with translation %.3f %.3f 0) and name it in ~output_frame_id, "
                        "or set ~publish_scan_frame",
                        message.header.frame_id.c_str(), t.x(), t.y(), tf_->target_frame().c_str(),
                        tf_->target_frame().c_str(), t.x(), t.y());
    }
    return true;
  }

  static constexpr double kFootprintToleranceM = 1e-3;

  Config config_;
  travkit::ros::CloudToScan converter_;
  std::unique_ptr<travkit_ros::TfSensorPose> tf_;  ///< with ~target_frame only
  travkit::Pose3d T_base_sensor_;                   ///< the pose the filter has
  std::string tf_error_;
  std::string footprint_source_, footprint_frame_;  ///< the cloud frame and its scan frame's name
  std::optional<travkit::ros::ImuSample> imu_;
  travkit_ros::StatsTopic stats_;
  sensor_msgs::LaserScan out_;
  travkit_ros::Timing timing_;
  ::ros::Publisher publisher_;
  ::ros::Subscriber subscriber_;
  ::ros::Subscriber imu_subscriber_;
};

}  // namespace

int main(int argc, char** argv) {
  ::ros::init(argc, argv, "pff_node");
  ::ros::NodeHandle nh;
  ::ros::NodeHandle private_nh("~");
  std::optional<CloudToScanNode> node;
  const auto build = [&](const Config& config) { node.emplace(nh, private_nh, config); };
  if (!travkit_ros::start_node("pff_node", private_nh, read_config, build)) return 2;
  ::ros::spin();
  const travkit_ros::Timing& t = node->timing();
  std::printf("pff_node: %llu clouds, %llu dropped, processing %.3f ms mean, %.3f ms max\n",
              static_cast<unsigned long long>(t.frames), static_cast<unsigned long long>(t.dropped), t.mean_ms(), t.max_ms);
  return 0;
}
