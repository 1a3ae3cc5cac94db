#pragma once
// Parameter reading shared by the nodes: typed reads that fail loudly on a
// wrong type, the sensor pose, PFF's stair-rule parameters and the elevator
// detector's, and a check that names private parameters nobody reads (typos).
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <ros/ros.h>

#include "travkit/core/pose.hpp"
#include "travkit/floors/elevator_params.hpp"
#include "travkit/pff/params.hpp"

namespace travkit_ros {

/// Thrown for a parameter the node cannot use; main() reports it and exits 2.
struct ParameterError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Reads the node's private parameters, remembering each name it asked for.
class Parameters {
 public:
  explicit Parameters(const ::ros::NodeHandle& private_nh) : nh_(private_nh) {}

  /// The value of ~name, or `fallback` when unset.
  /// \throw ParameterError when it is set with another type.
  template <class T>
  T get(const std::string& name, const T& fallback) {
    known_.insert(name);
    if (!nh_.hasParam(name)) return fallback;
    T value{};
    if (!nh_.getParam(name, value)) {
      throw ParameterError("parameter ~" + name + " has the wrong type (expected " + type_name(value) + ")");
    }
    return value;
  }
  float get_float(const std::string& name, float fallback) {
    return static_cast<float>(get<double>(name, double(fallback)));
  }
  /// \throw ParameterError for a negative value.
  std::uint32_t get_count(const std::string& name, std::uint32_t fallback) {
    const int value = get<int>(name, static_cast<int>(fallback));
    if (value < 0) throw ParameterError("parameter ~" + name + " = " + std::to_string(value) + " must be >= 0");
    return static_cast<std::uint32_t>(value);
  }

  /// Whether ~name is set at all.
  [[nodiscard]] bool is_set(const std::string& name) const { return nh_.hasParam(name); }

  /// The private parameters that are set but that no get() asked for.
  [[nodiscard]] std::vector<std::string> unknown() const {
    std::vector<std::string> names, out;
    ::ros::param::getParamNames(names);
    const std::string prefix = nh_.getNamespace() + "/";
    for (const std::string& full : names) {
      if (full.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string name = full.substr(prefix.size());
      if (name.find('/') == std::string::npos && known_.count(name) == 0) out.push_back(name);
    }
    return out;
  }

 private:
  static std::string type_name(double) { return "a number"; }
  static std::string type_name(int) { return "an integer"; }
  static std::string type_name(bool) { return "true or false"; }
  static std::string type_name(const std::string&) { return "a string"; }

  ::ros::NodeHandle nh_;
  std::set<std::string> known_;
};

/// The sensor's pose in the base frame: sensor_x, sensor_y, sensor_height
/// [m] and sensor_roll, sensor_pitch, sensor_yaw [rad], applied as
/// Rz(yaw) Ry(pitch) Rx(roll) (REP 103): pitch > 0 turns the sensor's +x
/// down towards the floor.
inline travkit::Pose3d read_sensor_pose(Parameters& p, double default_height_m) {
  return travkit::make_pose<double>(p.get<double>("sensor_x", 0.0), p.get<double>("sensor_y", 0.0),
                                    p.get<double>("sensor_height", default_height_m), p.get<double>("sensor_roll", 0.0),
                                    p.get<double>("sensor_pitch", 0.0), p.get<double>("sensor_yaw", 0.0));
}

/// PFF's floor band and stair rule, with pff::PffParams' defaults.
inline void read_stair_params(Parameters& p, travkit::pff::PffParams& pff) {
  pff.floor_tolerance_m = p.get_float("floor_tolerance", pff.floor_tolerance_m);
  pff.detect_holes = p.get<bool>("detect_stairs", pff.detect_holes);
  pff.hole_depth_m = p.get_float("hole_depth", pff.hole_depth_m);
  pff.min_hole_points = p.get_count("min_hole_points", pff.min_hole_points);
  pff.ground_slope_deg = p.get_float("ground_slope_deg", pff.ground_slope_deg);
  pff.blind_hole_depth_m = p.get_float("blind_hole_depth", pff.blind_hole_depth_m);
  pff.skip_blind_zone_rays = p.get<bool>("skip_blind_zone_rays", pff.skip_blind_zone_rays);
  const std::string policy = p.get<std::string>("wall_policy", "fixed");
  if (policy == "fixed") {
    pff.wall_policy = travkit::pff::StairWallPolicy::kFixedDistance;
  } else if (policy == "crossing") {
    pff.wall_policy = travkit::pff::StairWallPolicy::kAtFloorCrossing;
  } else {
    throw ParameterError("parameter ~wall_policy = '" + policy + "' must be 'fixed' or 'crossing'");
  }
  pff.fixed_wall_distance_m = p.get_float("fixed_wall_distance", pff.fixed_wall_distance_m);
}

/// Every ElevatorParams field as ~elevator_<field>, with its defaults; not
/// validated here. The names of those that are set are appended to `set`.
inline void read_elevator_params(Parameters& p, travkit::floors::ElevatorParams& e, std::vector<std::string>& set) {
  const auto get = [&](const char* field, double& value) {
    const std::string name = std::string("elevator_") + field;
    value = p.get<double>(name, value);
    if (p.is_set(name)) set.push_back(name);
  };
  get("smoothing_cutoff_hz", e.smoothing_cutoff_hz);
  get("baseline_time_constant_s", e.baseline_time_constant_s);
  get("activity_cutoff_hz", e.activity_cutoff_hz);
  get("activity_time_constant_s", e.activity_time_constant_s);
  get("max_activity_mps2", e.max_activity_mps2);
  get("pulse_threshold_mps2", e.pulse_threshold_mps2);
  get("min_pulse_s", e.min_pulse_s);
  get("max_pulse_s", e.max_pulse_s);
  get("settle_s", e.settle_s);
  get("max_ride_s", e.max_ride_s);
  get("min_ride_height_m", e.min_ride_height_m);
  get("pretrigger_s", e.pretrigger_s);
  get("max_sample_rate_hz", e.max_sample_rate_hz);
  get("max_gap_s", e.max_gap_s);
  get("stuck_after_s", e.stuck_after_s);
  get("max_abs_acceleration_mps2", e.max_abs_acceleration_mps2);
  get("baro_smoothing_cutoff_hz", e.baro_smoothing_cutoff_hz);
  get("baro_tolerance_m", e.baro_tolerance_m);
  get("baro_tolerance_ratio", e.baro_tolerance_ratio);
  get("baro_max_age_s", e.baro_max_age_s);
}

/// Per-message processing time, summed for the periodic and final reports.
struct Timing {
  std::uint64_t frames = 0;
  std::uint64_t dropped = 0;
  double total_ms = 0.0;
  double max_ms = 0.0;
  void add(double ms) {
    ++frames;
    total_ms += ms;
    max_ms = ms > max_ms ? ms : max_ms;
  }
  [[nodiscard]] double mean_ms() const { return frames == 0 ? 0.0 : total_ms / double(frames); }
};

/// The start-up every node shares: its private parameters read into a
/// config by `read(parameters)`, a warning for each private parameter that
/// nothing read (a typo), then the node built by `build(config)`, whose
/// constructor validates it. A parameter the node cannot use is reported on
/// the log and stderr, and false is returned: main() then exits with 2.
template <class Read, class Build>
bool start_node(const char* name, const ::ros::NodeHandle& private_nh, Read&& read, Build&& build) {
  try {
    Parameters parameters(private_nh);
    const auto config = read(parameters);
    for (const std::string& unknown : parameters.unknown()) {
      ROS_WARN("%s: parameter ~%s is not one of this node's (a typo?); ignored", name, unknown.c_str());
    }
    build(config);
    return true;
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", name, e.what());
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return false;
  }
}

}  // namespace travkit_ros
