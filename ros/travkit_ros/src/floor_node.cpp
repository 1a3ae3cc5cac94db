// floor_node: sensor_msgs/FluidPressure on `pressure` -> the current floor
// (`floor`, std_msgs/Int32), its height above the first floor found
// (`floor_height`, std_msgs/Float64) and every change of floor
// (`floor_events`, std_msgs/String, one line: floor_event_text.hpp), through
// travkit's barometric floor estimator. No Imu: the estimator works on
// pressure alone. Parameters and units: docs/ros.md.
#include <cstdio>
#include <optional>
#include <string>

#include <ros/ros.h>
#include <sensor_msgs/FluidPressure.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Int32.h>
#include <std_msgs/String.h>

#include "floor_event_text.hpp"
#include "node_params.hpp"
#include "travkit/floors/barometric_floor_estimator.hpp"
#include "travkit/ros/floors.hpp"

namespace {

using travkit::floors::SampleStatus;

struct Config {
  travkit::floors::FloorEstimatorParams estimator;
  int queue_size = 100;  ///< pressure messages are tiny; a burst from a bag must not lose samples
  double report_period_s = 0.0;
};

/// Every FloorEstimatorParams field under its own name and unit.
Config read_config(travkit_ros::Parameters& p) {
  Config c;
  travkit::floors::FloorEstimatorParams& e = c.estimator;
  e.low_pass_cutoff_hz = p.get<double>("low_pass_cutoff_hz", e.low_pass_cutoff_hz);
  e.window_s = p.get<double>("window_s", e.window_s);
  e.stairs_variance_pa2 = p.get<double>("stairs_variance_pa2", e.stairs_variance_pa2);
  e.min_floor_dwell_s = p.get<double>("min_floor_dwell_s", e.min_floor_dwell_s);
  e.noise_margin = p.get<double>("noise_margin", e.noise_margin);
  e.noise_time_constant_s = p.get<double>("noise_time_constant_s", e.noise_time_constant_s);
  e.new_floor_mahalanobis = p.get<double>("new_floor_mahalanobis", e.new_floor_mahalanobis);
  e.height_scale_sigma = p.get<double>("height_scale_sigma", e.height_scale_sigma);
  e.fast_cutoff_hz = p.get<double>("fast_cutoff_hz", e.fast_cutoff_hz);
  e.level_band_pa = p.get<double>("level_band_pa", e.level_band_pa);
  e.level_band_sigmas = p.get<double>("level_band_sigmas", e.level_band_sigmas);
  e.departure_pa = p.get<double>("departure_pa", e.departure_pa);
  e.min_transition_speed_mps = p.get<double>("min_transition_speed_mps", e.min_transition_speed_mps);
  e.min_turn_height_m = p.get<double>("min_turn_height_m", e.min_turn_height_m);
  e.ride_speed_mps = p.get<double>("ride_speed_mps", e.ride_speed_mps);
  e.ride_share = p.get<double>("ride_share", e.ride_share);
  e.ride_min_height_m = p.get<double>("ride_min_height_m", e.ride_min_height_m);
  e.speed_span_s = p.get<double>("speed_span_s", e.speed_span_s);
  e.ride_stop_s = p.get<double>("ride_stop_s", e.ride_stop_s);
  e.stairs_stop_min_s = p.get<double>("stairs_stop_min_s", e.stairs_stop_min_s);
  e.stairs_stop_max_s = p.get<double>("stairs_stop_max_s", e.stairs_stop_max_s);
  e.min_floor_sigma_pa = p.get<double>("min_floor_sigma_pa", e.min_floor_sigma_pa);
  e.floor_learning_s = p.get<double>("floor_learning_s", e.floor_learning_s);
  e.max_floors = p.get_count("max_floors", static_cast<std::uint32_t>(e.max_floors));
  e.drift_time_constant_s = p.get<double>("drift_time_constant_s", e.drift_time_constant_s);
  e.max_drift_rate_pa_per_s = p.get<double>("max_drift_rate_pa_per_s", e.max_drift_rate_pa_per_s);
  e.temperature_k = p.get<double>("temperature_k", e.temperature_k);
  e.max_history_rate_hz = p.get<double>("max_history_rate_hz", e.max_history_rate_hz);
  e.max_gap_s = p.get<double>("max_gap_s", e.max_gap_s);
  e.stuck_after_s = p.get<double>("stuck_after_s", e.stuck_after_s);
  e.min_pressure_pa = p.get<double>("min_pressure_pa", e.min_pressure_pa);
  e.max_pressure_pa = p.get<double>("max_pressure_pa", e.max_pressure_pa);
  e.validate();  // travkit::Error names the field and its range
  c.queue_size = p.get<int>("queue_size", c.queue_size);
  if (c.queue_size < 1) throw travkit_ros::ParameterError("parameter ~queue_size must be >= 1");
  c.report_period_s = p.get<double>("report_period", c.report_period_s);
  return c;
}

class FloorNode {
 public:
  FloorNode(::ros::NodeHandle& nh, const Config& config) : config_(config), estimator_(config.estimator) {
    // Latched: a node started after the last change still learns the floor.
    floor_publisher_ = nh.advertise<std_msgs::Int32>("floor", 100, /*latch=*/true);
    height_publisher_ = nh.advertise<std_msgs::Float64>("floor_height", 100, /*latch=*/true);
    event_publisher_ = nh.advertise<std_msgs::String>("floor_events", 100);
    subscriber_ =
        nh.subscribe("pressure", static_cast<std::uint32_t>(config.queue_size), &FloorNode::on_pressure, this);
  }

  /// The transition still open when the data stops, reported as tentative
  /// by the estimator; printed at shutdown since nobody may be listening.
  void finish() {
    if (const auto event = estimator_.finish()) {
      std::printf("floor_node: at shutdown, tentative: %s\n", travkit_ros::floor_event_text(*event).c_str());
    }
    const travkit::floors::FloorEstimatorStats& s = estimator_.stats();
    std::printf("floor_node: %zu samples used, %zu not finite, %zu out of range, %zu out of order, %zu stuck; "
                "%zu changes of floor, %zu floors\n",
                s.accepted, s.rejected_not_finite, s.rejected_out_of_range, s.rejected_time, s.stuck, s.transitions,
                estimator_.mixture().floors().size());
  }

 private:
  void on_pressure(const sensor_msgs::FluidPressure::ConstPtr& message) {
    const travkit::ros::PressureSample sample = travkit::ros::pressure_sample(*message);
    const travkit::floors::FloorEstimate estimate = estimator_.update(sample.t_s, sample.pressure_pa);
    // The estimator's guard has already left its state untouched; the log
    // is for whoever must fix the producer. One call site per cause, so a
    // flood of one kind does not hide the other under the throttle.
    switch (estimate.status) {
      case SampleStatus::kRejectedNotFinite:
        ROS_ERROR_THROTTLE(1.0, "floor_node: dropped a pressure sample: stamp %.9f s or pressure %g Pa is not finite",
                           sample.t_s, sample.pressure_pa);
        return;
      case SampleStatus::kRejectedOutOfRange:
        ROS_ERROR_THROTTLE(1.0, "floor_node: dropped a pressure sample: %g Pa is outside [%g, %g] Pa",
                           sample.pressure_pa, config_.estimator.min_pressure_pa, config_.estimator.max_pressure_pa);
        return;
      case SampleStatus::kRejectedTime:
        ROS_ERROR_THROTTLE(1.0, "floor_node: dropped a pressure sample: stamp %.9f s is not after the previous one",
                           sample.t_s);
        return;
      case SampleStatus::kSensorStuck:
        ROS_WARN_THROTTLE(10.0, "floor_node: the pressure has not changed for %g s: the sensor looks stuck",
                          config_.estimator.stuck_after_s);
        return;
      case SampleStatus::kAccepted:
      case SampleStatus::kAcceptedAfterGap:
        break;
    }
    if (estimate.transition) {
      event_.data = travkit_ros::floor_event_text(*estimate.transition);
      event_publisher_.publish(event_);
      ROS_INFO("floor_node: %s", event_.data.c_str());
    }
    if (estimate.floor) {
      floor_.data = *estimate.floor;
      height_.data = estimator_.height_above_first_m(*estimate.floor);
      floor_publisher_.publish(floor_);
      height_publisher_.publish(height_);
    }
    if (config_.report_period_s > 0.0) {
      const travkit::floors::FloorEstimatorStats& s = estimator_.stats();
      ROS_INFO_THROTTLE(config_.report_period_s,
                        "floor_node: %zu samples, %zu dropped, %zu changes of floor, %zu floors; now %s",
                        s.accepted, s.rejected_not_finite + s.rejected_out_of_range + s.rejected_time + s.stuck,
                        s.transitions, estimator_.mixture().floors().size(),
                        estimate.floor ? ("on floor " + std::to_string(*estimate.floor)).c_str() : "between floors");
    }
  }

  Config config_;
  travkit::floors::BarometricFloorEstimator estimator_;
  std_msgs::Int32 floor_;
  std_msgs::Float64 height_;
  std_msgs::String event_;
  ::ros::Publisher floor_publisher_, height_publisher_, event_publisher_;
  ::ros::Subscriber subscriber_;
};

}  // namespace

int main(int argc, char** argv) {
  ::ros::init(argc, argv, "floor_node");
  ::ros::NodeHandle nh;
  ::ros::NodeHandle private_nh("~");
  std::optional<FloorNode> node;
  const auto build = [&](const Config& config) { node.emplace(nh, config); };
  if (!travkit_ros::start_node("floor_node", private_nh, read_config, build)) return 2;
  ::ros::spin();
  node->finish();
  return 0;
}
