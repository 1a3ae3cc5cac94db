// depth_pff_node: a depth sensor_msgs/Image on `image` and its
// sensor_msgs/CameraInfo -> sensor_msgs/LaserScan on `scan`, in place of
// depthimage_to_laserscan, through travkit's PFF (travkit::ros::DepthToScan).
// As there, the CameraInfo topic is `camera_info` next to the image topic
// (image:=/camera/depth/image_raw reads /camera/depth/camera_info); each
// image uses the latest CameraInfo. Parameters and units: docs/ros.md.
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>

#include <ros/names.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>

#include "node_params.hpp"
#include "stats_topic.hpp"
#include "travkit/ros/depth_to_scan.hpp"
#include "travkit/ros/laser_scan.hpp"

namespace {

struct Config {
  travkit::ros::DepthToScanParams scan;
  std::string output_frame_id = "camera_depth_frame";
  int queue_size = 2;
  double report_period_s = 0.0;
  double diagnostics_period_s = 1.0;  ///< [s] wall time between ~stats messages; 0 = every frame
};

Config read_config(travkit_ros::Parameters& p) {
  Config c;
  travkit::ros::DepthToScanParams& s = c.scan;
  if (p.get<int>("scan_height", 1) != 1) {
    ROS_WARN("depth_pff_node: ~scan_height is replaced by the height band ~min_height..~max_height above the "
             "floor: every image row takes part; ignored");
  }
  s.range_min = p.get<double>("range_min", s.range_min);
  s.range_max = p.get<double>("range_max", s.range_max);
  s.scan_time = p.get<double>("scan_time", s.scan_time);
  s.min_height = p.get<double>("min_height", s.min_height);
  s.max_height = p.get<double>("max_height", s.max_height);
  s.angle_increment = p.get<double>("angle_increment", s.angle_increment);
  s.depth_min = p.get<double>("depth_min", s.depth_min);
  s.depth_max = p.get<double>("depth_max", s.depth_max);
  s.pff.T_base_sensor = travkit_ros::read_sensor_pose(p, 0.30);
  travkit_ros::read_stair_params(p, s.pff);
  c.output_frame_id = p.get<std::string>("output_frame_id", c.output_frame_id);
  c.queue_size = p.get<int>("queue_size", c.queue_size);
  if (c.queue_size < 1) throw travkit_ros::ParameterError("parameter ~queue_size must be >= 1");
  c.report_period_s = p.get<double>("report_period", c.report_period_s);
  c.diagnostics_period_s = travkit_ros::read_diagnostics_period(p);
  return c;
}

class DepthToScanNode {
 public:
  DepthToScanNode(::ros::NodeHandle& nh, ::ros::NodeHandle& private_nh, const Config& config)
      : config_(config), converter_(config.scan), stats_(private_nh, config.diagnostics_period_s) {
    publisher_ = nh.advertise<sensor_msgs::LaserScan>("scan", 10);
    const std::string image_topic = nh.resolveName("image");
    const std::string info_topic = ::ros::names::parentNamespace(image_topic) + "/camera_info";
    info_subscriber_ = nh.subscribe(info_topic, 2, &DepthToScanNode::on_info, this);
    image_subscriber_ =
        nh.subscribe(image_topic, static_cast<std::uint32_t>(config.queue_size), &DepthToScanNode::on_image, this);
    ROS_INFO("depth_pff_node: depth from %s, intrinsics from %s", image_topic.c_str(), info_topic.c_str());
  }

  const travkit_ros::Timing& timing() const { return timing_; }

 private:
  void on_info(const sensor_msgs::CameraInfo::ConstPtr& message) { info_ = message; }

  void on_image(const ::ros::MessageEvent<const sensor_msgs::Image>& event) {
    const sensor_msgs::Image::ConstPtr& message = event.getConstMessage();
    if (!info_) {
      ROS_WARN_THROTTLE(2.0, "depth_pff_node: no CameraInfo yet; image dropped");
      ++timing_.dropped;
      return;
    }
    const auto start = std::chrono::steady_clock::now();
    try {
      const double stamp = travkit::ros::stamp_to_seconds(message->header.stamp);
      const travkit::LaserScan& scan = converter_.process(*message, *info_, stamp);
      travkit::ros::to_scan_message(scan, config_.output_frame_id, out_);
      publisher_.publish(out_);
      stats_.offer(message->header.stamp, converter_.stats(), event.getReceiptTime());
    } catch (const travkit::Error& e) {
      ++timing_.dropped;
      ROS_ERROR_THROTTLE(1.0, "depth_pff_node: dropped an image: %s", e.what());
      return;
    }
    timing_.add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (config_.report_period_s > 0.0) {
      ROS_INFO_THROTTLE(config_.report_period_s, "depth_pff_node: %llu images (%llu dropped), %.2f ms mean, %.2f ms max",
                        static_cast<unsigned long long>(timing_.frames), static_cast<unsigned long long>(timing_.dropped),
                        timing_.mean_ms(), timing_.max_ms);
    }
  }

  Config config_;
  travkit::ros::DepthToScan converter_;
  sensor_msgs::CameraInfo::ConstPtr info_;
  travkit_ros::StatsTopic stats_;
  sensor_msgs::LaserScan out_;
  travkit_ros::Timing timing_;
  ::ros::Publisher publisher_;
  ::ros::Subscriber info_subscriber_;
  ::ros::Subscriber image_subscriber_;
};

}  // namespace

int main(int argc, char** argv) {
  ::ros::init(argc, argv, "depth_pff_node");
  ::ros::NodeHandle nh;
  ::ros::NodeHandle private_nh("~");
  std::optional<DepthToScanNode> node;
  const auto build = [&](const Config& config) { node.emplace(nh, private_nh, config); };
  if (!travkit_ros::start_node("depth_pff_node", private_nh, read_config, build)) return 2;
  ::ros::spin();
  const travkit_ros::Timing& t = node->timing();
  std::printf("depth_pff_node: %llu images, %llu dropped, processing %.3f ms mean, %.3f ms max\n",
              static_cast<unsigned long long>(t.frames), static_cast<unsigned long long>(t.dropped), t.mean_ms(), t.max_ms);
  return 0;
}
