// floor_node: sensor_msgs/FluidPressure on `pressure` -> the current floor
// (`floor`, std_msgs/Int32), its height above the first floor found
// (`floor_height`, std_msgs/Float64) and every change of floor
// (`floor_events`, std_msgs/String, one line: floor_event_text.hpp), through
// travkit's barometric floor estimator. With ~use_imu, also
// sensor_msgs/Imu on `imu`: its vertical acceleration and the same pressure
// feed travkit's elevator detector (paper 001 Sec. V-D), whose rides go out
// on `elevator_rides` (std_msgs/String, one line: elevator_ride_text.hpp).
// The pressure path does not depend on the Imu. Parameters and units:
// docs/ros.md.
#include <array>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Int32.h>
#include <std_msgs/String.h>

#include "elevator_feed.hpp"
#include "elevator_ride_text.hpp"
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

  // ~use_imu: the elevator detector on `imu` (and on the same pressure).
  bool use_imu = false;
  travkit::floors::ElevatorParams elevator;
  Eigen::Vector3d imu_up = Eigen::Vector3d::UnitZ();  ///< IMU axis that points up, for messages without orientation
  double imu_wait_s = 1.0;  ///< [s] stamp time one stream waits for the other (elevator_feed.hpp)
  int imu_queue_size = 1000;
};

/// Every ElevatorParams field as ~elevator_<field> (node_params.hpp), and
/// the Imu's own parameters; the names of those set are appended to `set`
/// for the warning when ~use_imu is false.
void read_elevator_config(travkit_ros::Parameters& p, Config& c, std::vector<std::string>& set) {
  travkit_ros::read_elevator_params(p, c.elevator, set);
  std::array<double, 3> up{c.imu_up.x(), c.imu_up.y(), c.imu_up.z()};
  const std::array<const char*, 3> axis_names{"imu_up_x", "imu_up_y", "imu_up_z"};
  for (std::size_t i = 0; i < 3; ++i) {
    up[i] = p.get<double>(axis_names[i], up[i]);
    if (p.is_set(axis_names[i])) set.push_back(axis_names[i]);
  }
  c.imu_up = {up[0], up[1], up[2]};
  c.imu_wait_s = p.get<double>("imu_wait_s", c.imu_wait_s);
  if (p.is_set("imu_wait_s")) set.push_back("imu_wait_s");
  c.imu_queue_size = p.get<int>("imu_queue_size", c.imu_queue_size);
  if (p.is_set("imu_queue_size")) set.push_back("imu_queue_size");
}

/// The checks of read_elevator_config's values, made only with ~use_imu.
void validate_elevator_config(const Config& c) {
  try {
    c.elevator.validate();
  } catch (const travkit::Error& e) {
    throw travkit_ros::ParameterError(std::string("parameter ~elevator_<field>: ") + e.what());
  }
  if (!c.imu_up.allFinite() || !(c.imu_up.norm() > 1e-6)) {
    throw travkit_ros::ParameterError("parameters ~imu_up_x, ~imu_up_y, ~imu_up_z = (" + std::to_string(c.imu_up.x()) +
                                      ", " + std::to_string(c.imu_up.y()) + ", " + std::to_string(c.imu_up.z()) +
                                      ") must be a finite, non-zero direction");
  }
  if (!(c.imu_wait_s >= 0.0 && c.imu_wait_s <= 10.0)) {
    throw travkit_ros::ParameterError("parameter ~imu_wait_s = " + std::to_string(c.imu_wait_s) +
                                      " must be in [0, 10] s");
  }
  if (c.imu_queue_size < 1) throw travkit_ros::ParameterError("parameter ~imu_queue_size must be >= 1");
}

/// Every FloorEstimatorParams field under its own name and unit, then the
/// elevator detector's.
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
  c.use_imu = p.get<bool>("use_imu", c.use_imu);
  std::vector<std::string> set;
  read_elevator_config(p, c, set);
  if (c.use_imu) {
    validate_elevator_config(c);
  } else {
    for (const std::string& name : set) {
      ROS_WARN("floor_node: parameter ~%s is set but ~use_imu is false: ignored", name.c_str());
    }
  }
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
    if (config.use_imu) {
      feed_.emplace(config.elevator, config.imu_wait_s);
      ride_publisher_ = nh.advertise<std_msgs::String>("elevator_rides", 100);
      imu_subscriber_ =
          nh.subscribe("imu", static_cast<std::uint32_t>(config.imu_queue_size), &FloorNode::on_imu, this);
    }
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
    if (!feed_) return;
    // Samples still waiting for the other stream; a ride they end is not published.
    feed_->flush([this](const travkit_ros::FedSample& fed) {
      count(fed);
      if (fed.ride) {
        std::printf("floor_node: at shutdown, elevator ride: %s\n", travkit_ros::elevator_ride_text(*fed.ride).c_str());
      }
    });
    const travkit::floors::ElevatorStats& e = feed_->detector().stats();
    std::printf("floor_node: elevator detector: %zu Imu samples used, %zu not finite, %zu out of range, "
                "%zu out of order, %zu stuck; %zu rides; candidates dropped: %zu moving, %zu by shape, "
                "%zu too low, %zu by the barometer\n",
                e.accepted, imu_counts_.not_finite, imu_counts_.out_of_range, imu_counts_.out_of_order,
                imu_counts_.stuck, e.rides, e.dropped_moving, e.dropped_shape, e.dropped_low, e.dropped_barometer);
  }

 private:
  void on_pressure(const sensor_msgs::FluidPressure::ConstPtr& message) {
    const travkit::ros::PressureSample sample = travkit::ros::pressure_sample(*message);
    // The elevator detector gets every sample, bad ones too: its barometer
    // has its own guard, and the estimator's log below already names them.
    if (feed_) feed_->push_pressure(sample.t_s, sample.pressure_pa, [this](const auto& fed) { on_fed(fed); });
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

  void on_imu(const sensor_msgs::Imu::ConstPtr& message) {
    const travkit::ros::ImuSample sample = travkit::ros::imu_sample(*message);
    feed_->push_acceleration(sample.t_s, sample.vertical_acceleration_mps2(config_.imu_up),
                             [this](const auto& fed) { on_fed(fed); });
  }

  struct ImuCounts {
    std::size_t not_finite = 0, out_of_range = 0, out_of_order = 0, stuck = 0;
  };

  void count(const travkit_ros::FedSample& fed) {
    if (fed.is_pressure) return;
    switch (fed.status) {
      case SampleStatus::kRejectedNotFinite: ++imu_counts_.not_finite; break;
      case SampleStatus::kRejectedOutOfRange: ++imu_counts_.out_of_range; break;
      case SampleStatus::kRejectedTime: ++imu_counts_.out_of_order; break;
      case SampleStatus::kSensorStuck: ++imu_counts_.stuck; break;
      case SampleStatus::kAccepted:
      case SampleStatus::kAcceptedAfterGap: break;
    }
  }

  /// A sample as it reached the elevator detector, in stamp order with the
  /// other stream (elevator_feed.hpp). As for pressure, one log call site
  /// per cause; pressure refusals are logged by on_pressure already.
  void on_fed(const travkit_ros::FedSample& fed) {
    count(fed);
    if (fed.is_pressure) return;
    switch (fed.status) {
      case SampleStatus::kRejectedNotFinite:
        ROS_ERROR_THROTTLE(1.0, "floor_node: dropped an Imu sample: stamp %.9f s or vertical acceleration %g m/s^2 "
                           "is not finite", fed.t_s, fed.value);
        return;
      case SampleStatus::kRejectedOutOfRange:
        ROS_ERROR_THROTTLE(1.0, "floor_node: dropped an Imu sample: vertical acceleration %g m/s^2 is outside "
                           "+-%g m/s^2", fed.value, config_.elevator.max_abs_acceleration_mps2);
        return;
      case SampleStatus::kRejectedTime:
        ROS_ERROR_THROTTLE(1.0, "floor_node: dropped an Imu sample: stamp %.9f s is not after the previous one",
                           fed.t_s);
        return;
      case SampleStatus::kSensorStuck:
        ROS_WARN_THROTTLE(10.0, "floor_node: the vertical acceleration has not changed for %g s: the Imu looks stuck",
                          config_.elevator.stuck_after_s);
        return;
      case SampleStatus::kAccepted:
      case SampleStatus::kAcceptedAfterGap:
        break;
    }
    if (fed.ride) {
      ride_.data = travkit_ros::elevator_ride_text(*fed.ride);
      ride_publisher_.publish(ride_);
      ROS_INFO("floor_node: elevator ride: %s", ride_.data.c_str());
    }
    if (config_.report_period_s > 0.0) {
      const travkit::floors::ElevatorStats& e = feed_->detector().stats();
      ROS_INFO_THROTTLE(config_.report_period_s, "floor_node: elevator detector: %zu Imu samples, %zu dropped, "
                        "%zu rides", e.accepted, e.rejected, e.rides);
    }
  }

  Config config_;
  travkit::floors::BarometricFloorEstimator estimator_;
  std::optional<travkit_ros::ElevatorFeed> feed_;  ///< only with ~use_imu
  ImuCounts imu_counts_;
  std_msgs::String ride_;
  std_msgs::Int32 floor_;
  std_msgs::Float64 height_;
  std_msgs::String event_;
  ::ros::Publisher floor_publisher_, height_publisher_, event_publisher_, ride_publisher_;
  ::ros::Subscriber subscriber_, imu_subscriber_;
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
