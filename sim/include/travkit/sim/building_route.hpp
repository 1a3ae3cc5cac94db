#pragma once
// A walk through the simulated building: on each floor a tour of some rooms,
// between floors the stairs or the lift, timed by the barometer trace
// simulator (floors_trace_sim.hpp), so the pressure it makes, the height and
// the planar pose all follow one clock. The ground truth of every change of
// floor includes where it left one floor and arrived on the other.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/sim/building.hpp"
#include "travkit/sim/building_plan.hpp"
#include "travkit/sim/floors_trace_sim.hpp"
#include "travkit/sim/path.hpp"

namespace travkit::sim {

/// One change of floor of a route: by kStairs or kElevator to `to_level`.
struct RouteStep {
  MoveKind kind = MoveKind::kStairs;
  int to_level = 1;
};

/// Paper 001's pattern (Sec. VI: 18 traversals in 31 minutes over three
/// floors) on the simulated building: 18 changes from level 0, 10 by the
/// stairs (two straight past level 1) and 8 by the lift (two of two storeys).
[[nodiscard]] inline std::vector<RouteStep> paper_like_route_steps() {
  using K = MoveKind;
  return {{K::kStairs, 1},   {K::kStairs, 2},   {K::kElevator, 0}, {K::kElevator, 1}, {K::kStairs, 0},
          {K::kStairs, 2},   {K::kStairs, 1},   {K::kElevator, 2}, {K::kStairs, 1},   {K::kElevator, 0},
          {K::kStairs, 1},   {K::kElevator, 2}, {K::kStairs, 0},   {K::kElevator, 2}, {K::kElevator, 1},
          {K::kStairs, 2},   {K::kStairs, 1},   {K::kElevator, 0}};
}

/// The barometer of the route: the trace simulator's defaults with the
/// effects the real logs showed (tests/data/baro): 10 Hz with 10% timestamp
/// jitter, 3 Pa noise, 1 Pa steps, 1 hPa/h of weather drift and two runs of
/// missing samples. No accelerometer trace (imu_rate_hz 0): the mapping
/// runner reads the pressure only.
[[nodiscard]] inline FloorsTraceSpec route_barometer() {
  FloorsTraceSpec b;
  b.drift_pa_per_hour = 100.0;
  b.nan_runs = {{400.0, 5.0}, {1300.0, 8.0}};
  b.imu_rate_hz = 0.0;
  return b;
}

/// How the route is made.
struct BuildingRouteSpec {
  std::vector<RouteStep> steps = paper_like_route_steps();
  int start_level = 0;          ///< the walk starts at BuildingPlan::hub() on this level
  double walk_speed_mps = 0.55;  ///< [m/s] on the floors (a careful walk with the sensors), in (0, 3]
  int rooms_per_visit = 1;       ///< rooms toured per stay on a floor (in turn, so revisits see others), in [0, 10]
  /// Barometer, stairs and lift timing of floors_trace_sim; level_heights_m,
  /// start_level and moves are replaced by the building's and the route's.
  FloorsTraceSpec barometer = route_barometer();

  /// \throw travkit::Error naming the first field out of its range.
  void validate() const {
    using travkit::detail::throw_error;
    if (!(walk_speed_mps > 0.0 && walk_speed_mps <= 3.0)) {
      throw_error("BuildingRouteSpec: walk_speed_mps = ", walk_speed_mps, " must be in (0, 3]");
    }
    if (rooms_per_visit < 0 || rooms_per_visit > 10) {
      throw_error("BuildingRouteSpec: rooms_per_visit = ", rooms_per_visit, " must be in [0, 10]");
    }
    for (const RouteStep& s : steps) {
      if (s.kind != MoveKind::kStairs && s.kind != MoveKind::kElevator) {
        throw_error("BuildingRouteSpec: a step's kind must be kStairs or kElevator");
      }
    }
  }
};

/// A true change of floor with where it happened: for the stairs the foot
/// of lane A (up) or the top of lane B (down) on each floor, for the lift
/// the car.
struct RouteTransition {
  MoveKind kind = MoveKind::kStairs;
  int from_level = 0, to_level = 0;
  double t_start_s = 0.0;   ///< [s] the first flight or the car starts
  double t_end_s = 0.0;     ///< [s] the last flight or the car stops
  double height_m = 0.0;    ///< [m] up positive
  Eigen::Vector2d from_xy;  ///< [m] where it left from_level
  Eigen::Vector2d to_xy;    ///< [m] where it arrived on to_level
};

/// [m] where a change of floor of `kind` from `from_level` to `to_level`
/// leaves the first floor and arrives on the second.
[[nodiscard]] inline std::pair<Eigen::Vector2d, Eigen::Vector2d> transition_places(MoveKind kind, int from_level,
                                                                                  int to_level) {
  if (kind == MoveKind::kElevator) return {BuildingPlan::lift_car(), BuildingPlan::lift_car()};
  return to_level > from_level ? std::pair{BuildingPlan::stairs_up(), BuildingPlan::stairs_down()}
                               : std::pair{BuildingPlan::stairs_down(), BuildingPlan::stairs_up()};
}

/// A piece of the planar motion, one per MotionSegment of the trace: the
/// polyline walked at constant speed from t0_s to t1_s (one point: standing).
struct RoutePiece {
  double t0_s = 0.0, t1_s = 0.0;
  std::vector<Eigen::Vector2d> path;  ///< [m]
  double yaw = 0.0;                   ///< [rad] heading while standing (the last one walked)
  bool on_floor = false;              ///< a tour or a stand on a level (else stairs, landing or ride)
};

/// The route: the trace (pressure, heights, motion), the planar pieces and the truth.
struct BuildingRoute {
  FloorsTrace trace;
  std::vector<RoutePiece> pieces;  ///< aligned with trace.segments
  std::vector<RouteTransition> transitions;
  std::vector<double> level_heights_m;

  /// The planar pose at t_s [s] (the first or last one outside the route).
  [[nodiscard]] Pose2 pose_at(double t_s) const {
    assert(!pieces.empty());
    const auto it = std::upper_bound(pieces.begin(), pieces.end(), t_s,
                                     [](double t, const RoutePiece& p) { return t < p.t1_s; });
    const RoutePiece& p = it == pieces.end() ? pieces.back() : *it;
    const double length = path_length(p.path);
    if (!(length > 0.0)) return {p.path.front().x(), p.path.front().y(), p.yaw};
    const double span = p.t1_s - p.t0_s;
    double s = length * std::clamp(span > 0.0 ? (t_s - p.t0_s) / span : 1.0, 0.0, 1.0);
    for (std::size_t k = 1; k < p.path.size(); ++k) {
      const Eigen::Vector2d d = p.path[k] - p.path[k - 1];
      const double l = d.norm();
      if (!(l > 0.0)) continue;
      if (s <= l || k + 1 == p.path.size()) {
        const Eigen::Vector2d q = p.path[k - 1] + d * std::min(1.0, s / l);
        return {q.x(), q.y(), std::atan2(d.y(), d.x())};
      }
      s -= l;
    }
    return {p.path.back().x(), p.path.back().y(), p.yaw};
  }
  /// [m] true height above level 0 at t_s.
  [[nodiscard]] double height_at(double t_s) const { return sim::height_at(trace, t_s); }
  /// The level whose floor is nearest the height at t_s: the floor a sensor
  /// there sees (on the stairs, the one it is closer to).
  [[nodiscard]] int nearest_level(double t_s) const {
    const double z = height_at(t_s);
    std::size_t best = 0;
    for (std::size_t k = 1; k < level_heights_m.size(); ++k) {
      if (std::abs(level_heights_m[k] - z) < std::abs(level_heights_m[best] - z)) best = k;
    }
    return static_cast<int>(best);
  }
  [[nodiscard]] double duration_s() const noexcept { return trace.duration_s; }
};

namespace building_parts {

/// From a place where a floor is entered (a stair end, the car, the hub) out to the corridor.
inline std::vector<Eigen::Vector2d> way_out(const Eigen::Vector2d& place) {
  using P = BuildingPlan;
  if (place == P::lift_car()) return {place, {place.x(), P::kCorridorY}};
  if (place == P::stairs_up() || place == P::stairs_down()) {
    return {place, {P::kFloorLandingX, place.y()}, {P::kFloorLandingX, P::kCorridorY}};
  }
  return {place};
}

/// A tour of `room` from the corridor and back to it.
inline std::vector<Eigen::Vector2d> room_tour(const BuildingRoom& room) {
  using P = BuildingPlan;
  const Rect& r = room.interior;
  if (room.north) {
    const double x0 = r.x_min + 1.2, x1 = r.x_max - 1.2, y0 = r.y_min + 1.4, y1 = r.y_max - 3.0;
    const double dx = std::clamp(room.door_x, x0, x1);
    return {{dx, P::kCorridorY}, {dx, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}, {dx, y0}, {dx, P::kCorridorY}};
  }
  const double y = 0.5 * (r.y_min + r.y_max);
  return {{room.door_x, P::kCorridorY}, {room.door_x, y}, {r.x_max - 0.6, y},
          {r.x_min + 0.6, y},           {room.door_x, y}, {room.door_x, P::kCorridorY}};
}

/// The polyline of a stair flight (see BuildingPlan: lane A climbs east from
/// a floor, lane B climbs west to the next one).
inline std::vector<Eigen::Vector2d> flight_path(bool up, bool from_floor) {
  using P = BuildingPlan;
  const double y = up == from_floor ? P::kLaneAY : P::kLaneBY;
  const Eigen::Vector2d floor_end(P::kStairLaneStartX, y), landing_end(P::kStairLaneEndX, y);
  return from_floor ? std::vector<Eigen::Vector2d>{floor_end, landing_end} : std::vector<Eigen::Vector2d>{landing_end, floor_end};
}

}  // namespace building_parts

/// Builds the route: per stay on a level a walk from where it arrived (the
/// hub at the start) out to the corridor, round `rooms_per_visit` rooms in
/// turn, and to the stairs or the lift of the next step (back to the hub
/// after the last); the barometer trace of the whole script; the planar
/// pieces over the trace's segments; the true transitions with their places.
/// \throw travkit::Error when spec fails validate(), a level is not the
///        building's, a step goes to the level it is on, or the trace
///        simulator refuses spec.barometer.
[[nodiscard]] inline BuildingRoute make_building_route(const Building& building, const BuildingRouteSpec& spec = {}) {
  using travkit::detail::throw_error;
  spec.validate();
  const int levels = static_cast<int>(building.floors.size());
  if (spec.start_level < 0 || spec.start_level >= levels) {
    throw_error("make_building_route: start_level = ", spec.start_level, " must be in [0, ", levels, ")");
  }
  BuildingRoute route;
  route.level_heights_m = building.level_heights_m();
  FloorsTraceSpec trace_spec = spec.barometer;
  trace_spec.level_heights_m = route.level_heights_m;
  trace_spec.start_level = spec.start_level;
  trace_spec.moves.clear();

  // The walks, one per stay on a level, and the script of moves.
  std::vector<std::vector<Eigen::Vector2d>> walks;
  std::vector<std::size_t> next_room(building.floors.size(), 0);
  int level = spec.start_level;
  Eigen::Vector2d at = BuildingPlan::hub();
  for (std::size_t k = 0; k <= spec.steps.size(); ++k) {
    const bool last = k == spec.steps.size();
    const BuildingFloor& floor = building.floors[static_cast<std::size_t>(level)];
    std::vector<Eigen::Vector2d> walk = building_parts::way_out(at);
    for (int r = 0; r < spec.rooms_per_visit && !floor.rooms.empty(); ++r) {
      std::size_t& n = next_room[static_cast<std::size_t>(level)];
      const std::vector<Eigen::Vector2d> tour = building_parts::room_tour(floor.rooms[n % floor.rooms.size()]);
      ++n;
      walk.insert(walk.end(), tour.begin(), tour.end());
    }
    Eigen::Vector2d leave = BuildingPlan::hub();
    if (!last) {
      const RouteStep& s = spec.steps[k];
      if (s.to_level < 0 || s.to_level >= levels || s.to_level == level) {
        throw_error("make_building_route: step ", k, " goes to level ", s.to_level, " from level ", level,
                    " (levels 0 to ", levels - 1, ")");
      }
      leave = transition_places(s.kind, level, s.to_level).first;
    }
    std::vector<Eigen::Vector2d> in = building_parts::way_out(leave);
    walk.insert(walk.end(), in.rbegin(), in.rend());
    trace_spec.moves.push_back({MoveKind::kWalk, std::max(path_length(walk), 0.1) / spec.walk_speed_mps, 0});
    walks.push_back(std::move(walk));
    if (last) break;
    trace_spec.moves.push_back({spec.steps[k].kind, 0.0, spec.steps[k].to_level});
    at = transition_places(spec.steps[k].kind, level, spec.steps[k].to_level).second;
    level = spec.steps[k].to_level;
  }
  route.trace = simulate_floors_trace(trace_spec);

  // The planar pieces, segment by segment.
  const std::vector<MotionSegment>& segments = route.trace.segments;
  std::size_t walk = 0;
  Eigen::Vector2d here = BuildingPlan::hub();
  double yaw = 0.0;
  const auto at_a_floor = [&](double z) {
    for (const double h : route.level_heights_m) {
      if (std::abs(h - z) < 1e-6) return true;
    }
    return false;
  };
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const MotionSegment& s = segments[k];
    RoutePiece piece{s.t0_s, s.t1_s, {here}, yaw, s.level >= 0};
    if (s.level >= 0 && s.walking) {
      assert(walk < walks.size() && (walks[walk].front() - here).norm() < 1e-9);
      piece.path = walks[walk++];
    } else if (!s.ride && s.z1_m != s.z0_m) {
      piece.path = building_parts::flight_path(s.z1_m > s.z0_m, at_a_floor(s.z0_m));
    } else if (!s.ride && s.level < 0 && k + 1 < segments.size()) {
      // A landing: round the end of the wall between the lanes to the next flight.
      const MotionSegment& n = segments[k + 1];
      const Eigen::Vector2d next = building_parts::flight_path(n.z1_m > n.z0_m, at_a_floor(n.z0_m)).front();
      const double turn_x = here.x() > 0.5 * (BuildingPlan::kStairLaneStartX + BuildingPlan::kStairLaneEndX)
                                ? BuildingPlan::kLandingTurnX
                                : BuildingPlan::kFloorLandingX;
      piece.path = {here, {turn_x, here.y()}, {turn_x, next.y()}, next};
    }
    for (std::size_t j = 1; j < piece.path.size(); ++j) {
      const Eigen::Vector2d d = piece.path[j] - piece.path[j - 1];
      if (d.norm() > 0.0) yaw = std::atan2(d.y(), d.x());
    }
    here = piece.path.back();
    route.pieces.push_back(std::move(piece));
  }

  for (const TruthTransition& t : route.trace.transitions) {
    const auto places = transition_places(t.kind, t.from_level, t.to_level);
    route.transitions.push_back({t.kind, t.from_level, t.to_level, t.t_start_s, t.t_end_s, t.height_m, places.first,
                                 places.second});
  }
  return route;
}

}  // namespace travkit::sim
