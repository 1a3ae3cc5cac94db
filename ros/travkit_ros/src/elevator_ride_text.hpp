#pragma once
// The one-line text floor_node publishes on `elevator_rides`, free of ROS so
// the roscore test's reference program prints the very same characters from
// the library's own rides (docs/ros.md, "floor_node").
#include <cstdio>
#include <string>

#include "travkit/floors/elevator_ride.hpp"

namespace travkit_ros {

/// `t_start=1700000020.123456789 t_end=1700000031.987654321 height_m=+11.002
/// barometric_height_m=+10.874`: space-separated key=value pairs, in this
/// order. Stamps [s] with nanoseconds, as the Imu messages carried them;
/// heights [m], up positive, 3 decimals; `barometric_height_m=none` when the
/// barometer was not fresh at both ends (the ride is then unchecked).
inline std::string elevator_ride_text(const travkit::floors::ElevatorRide& ride) {
  char barometric[32] = "none";
  if (ride.barometric_height_m) std::snprintf(barometric, sizeof barometric, "%+.3f", *ride.barometric_height_m);
  char line[160];
  std::snprintf(line, sizeof line, "t_start=%.9f t_end=%.9f height_m=%+.3f barometric_height_m=%s", ride.t_start_s,
                ride.t_end_s, ride.height_m, barometric);
  return line;
}

}  // namespace travkit_ros
