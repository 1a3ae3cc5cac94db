#pragma once
// The one-line text floor_node publishes on `floor_events`, free of ROS so
// the roscore test's reference program prints the very same characters from
// the library's own events (docs/ros.md, "floor_node").
#include <cstdio>
#include <string>

#include "travkit/floors/floor_estimate.hpp"

namespace travkit_ros {

/// `kind=stairs from=0 to=1 new=1 height_m=+3.412 t_start=... t_end=...
/// peak_speed_mps=0.310 average_speed_mps=0.254 tentative=0 after_gap=0
/// ended_by_gap=0 longest_gap_s=24.000 t_departure=... t_arrival=...`:
/// space-separated key=value pairs, in this order. Stamps carry nanoseconds
/// so the event can be matched with the pressure messages that bound it;
/// t_departure and t_arrival (the lag-corrected instants the height began
/// and stopped changing, FloorTransition) fall back to t_start and t_end.
inline std::string floor_event_text(const travkit::floors::FloorTransition& e) {
  const char* kind = e.kind == travkit::floors::TransitionKind::kElevator ? "elevator" : "stairs";
  char line[448];
  std::snprintf(line, sizeof line,
                "kind=%s from=%d to=%d new=%d height_m=%+.3f t_start=%.9f t_end=%.9f peak_speed_mps=%.3f "
                "average_speed_mps=%.3f tentative=%d after_gap=%d ended_by_gap=%d longest_gap_s=%.3f "
                "t_departure=%.9f t_arrival=%.9f",
                kind, e.from_floor, e.to_floor, e.new_floor ? 1 : 0, e.height_change_m, e.t_start_s, e.t_end_s,
                e.peak_speed_mps, e.average_speed_mps, e.tentative ? 1 : 0, e.after_gap ? 1 : 0,
                e.ended_by_gap ? 1 : 0, e.longest_gap_s, e.t_departure_s.value_or(e.t_start_s),
                e.t_arrival_s.value_or(e.t_end_s));
  return line;
}

}  // namespace travkit_ros
