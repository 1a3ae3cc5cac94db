// Paper 000's experiments in the simulator: the static Fig. 6 scene (chair,
// box, low table) and the Fig. 8 descending staircase, plus the tilt
// correction of paper 001 Sec. V-B. Every expected range comes from the
// scene's geometry (object boxes and cylinders read back by name), cast
// along the beam's own direction in 2D; never from the filter.
//
// A beam of PFF's scan is a bin: beam i at -theta/2 + i R takes every point
// whose direction lies in [beam - R/2, beam + R/2), and reports the nearest.
// So the expected range of a beam facing an object is bracketed by the
// object's distance over the bin's directions: at least the smallest of
// them, at most the distance along the beam's centre (the simulated VLP-16
// fires at multiples of 0.2 deg, so a column lies on every beam's centre).
// Noise-free sensors keep those brackets tight (1 cm margins).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/pff/filter.hpp"
#include "travkit/sensors/depth_camera.hpp"
#include "travkit/sensors/lidar2d.hpp"
#include "travkit/sensors/vlp16.hpp"
#include "travkit/sim/sim.hpp"

using travkit::LaserScan;
using travkit::deg_to_rad;
using travkit::make_pose;
using travkit::pff::BinAccumulator;
using travkit::pff::Filter;
using travkit::pff::PffParams;
using travkit::pff::StairWallPolicy;
using travkit::sim::Rect;
using travkit::sim::Scene;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- 2D geometry along a horizontal ray from o at angle a -----------------

Eigen::Vector2d direction(double a) { return {std::cos(a), std::sin(a)}; }

/// Distance at which the ray enters the rectangle (o outside it), or nullopt.
std::optional<double> enter_rect(const Eigen::Vector2d& o, double a, const Rect& r) {
  const Eigen::Vector2d d = direction(a);
  double t0 = 0.0, t1 = kInf;
  const double lo[2] = {r.x_min, r.y_min}, hi[2] = {r.x_max, r.y_max};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < lo[k] || o[k] > hi[k]) return std::nullopt;
      continue;
    }
    double ta = (lo[k] - o[k]) / d[k], tb = (hi[k] - o[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return std::nullopt;
  return t0;
}

/// Distance at which the ray leaves the rectangle (o inside it).
double exit_rect(const Eigen::Vector2d& o, double a, const Rect& r) {
  const Eigen::Vector2d d = direction(a);
  double t = kInf;
  if (d.x() > 1e-12) t = std::min(t, (r.x_max - o.x()) / d.x());
  if (d.x() < -1e-12) t = std::min(t, (r.x_min - o.x()) / d.x());
  if (d.y() > 1e-12) t = std::min(t, (r.y_max - o.y()) / d.y());
  if (d.y() < -1e-12) t = std::min(t, (r.y_min - o.y()) / d.y());
  return t;
}

/// Distance at which the ray enters the disk (o outside it), or nullopt.
std::optional<double> enter_circle(const Eigen::Vector2d& o, double a, const Eigen::Vector2d& c, double radius) {
  const Eigen::Vector2d d = direction(a), oc = c - o;
  const double along = oc.dot(d);
  const double miss2 = oc.squaredNorm() - along * along;
  if (along <= 0.0 || miss2 > radius * radius) return std::nullopt;
  return along - std::sqrt(radius * radius - miss2);
}

Rect footprint(const Scene& scene, const std::string& name) {
  const std::optional<std::uint32_t> id = scene.find(name);
  REQUIRE(id);
  const std::optional<Eigen::AlignedBox3d> box = scene.aabb(*id);
  REQUIRE(box);
  return {box->min().x(), box->max().x(), box->min().y(), box->max().y()};
}
Rect grown(const Rect& r, double margin) {
  return {r.x_min - margin, r.x_max + margin, r.y_min - margin, r.y_max + margin};
}

struct Disk {
  Eigen::Vector2d center;
  double radius;
};
Disk disk(const Scene& scene, const std::string& name) {
  const Rect r = footprint(scene, name);
  return {{0.5 * (r.x_min + r.x_max), 0.5 * (r.y_min + r.y_max)}, 0.5 * (r.x_max - r.x_min)};
}

/// The distance function over a beam's bin: the values at 9 directions
/// from beam - R/2 to beam + R/2 and at the centre. `all` is false when one
/// of the directions misses.
struct OverBin {
  bool all = true, centre_hits = false;
  double min = kInf, max = 0.0, centre = kInf;
};
OverBin over_bin(double beam, double increment, const std::function<std::optional<double>(double)>& distance) {
  OverBin r;
  for (int j = 0; j <= 8; ++j) {
    const std::optional<double> d = distance(beam - increment / 2 + increment * j / 8.0);
    if (!d) {
      r.all = false;
      continue;
    }
    r.min = std::min(r.min, *d);
    r.max = std::max(r.max, *d);
  }
  if (const std::optional<double> d = distance(beam)) {
    r.centre_hits = true;
    r.centre = *d;
  }
  return r;
}

/// Beam i's direction from the documented layout (-theta/2 + i R), in double.
double beam_angle(const PffParams& p, std::size_t i) {
  return deg_to_rad(-double(p.fov_deg) / 2.0 + double(i) * double(p.resolution_deg));
}

// ---- Fig. 6 ---------------------------------------------------------------

/// A VLP-16 on the top plate of a 40 cm robot: optical centre at 0.35 m, so
/// the housing's top (0.07 m tall) stays below h_r = 0.40. At this height
/// its -1 deg laser crosses z 0.30-0.34 (the low table top's edge) anywhere
/// from 0.6 to 2.9 m: PFF can see the top's full extent. (At 0.45 m no
/// laser meets the top's edge face; the nearest top point seen is on its
/// surface up to 0.35 m behind the edge, so the map would show the table
/// smaller than it is: see the 0.45 m test case.)
constexpr double kVlpHeight = 0.35;

std::vector<travkit::sim::LidarPoint> simulate_fig6(double sensor_height) {
  const travkit::sim::SceneWithInfo s = travkit::sim::fig6_static_scene();
  travkit::sim::Vlp16Simulator lidar(travkit::sensors::Vlp16Geometry::default_geometry(),
                                     travkit::sensors::Vlp16Params{}, travkit::sim::RangeNoise::none(), 1);
  std::vector<travkit::sim::LidarPoint> points;
  lidar.simulate(s.scene, s.robot_start.to_pose3(sensor_height), points);
  return points;
}
const std::vector<travkit::sim::LidarPoint>& fig6_cloud() {
  static const std::vector<travkit::sim::LidarPoint> cloud = simulate_fig6(kVlpHeight);
  return cloud;
}

/// PFF as in Fig. 6: theta = 180 deg, R = 0.4 deg, h_f = the sensor's height.
PffParams fig6_params(float robot_height, double sensor_height = kVlpHeight) {
  PffParams p = PffParams::with_sensor_height(float(sensor_height));
  p.robot_height_m = robot_height;
  p.fov_deg = 180.0f;
  p.resolution_deg = 0.4f;
  return p;
}

struct Fig6 {
  travkit::sim::SceneWithInfo s = travkit::sim::fig6_static_scene();
  Eigen::Vector2d origin{s.robot_start.x, s.robot_start.y};
  Rect top = footprint(s.scene, "table_top");
  std::vector<Rect> legs;
  Disk base = disk(s.scene, "chair_base");
  Disk pole = disk(s.scene, "chair_pole");
  Rect box = footprint(s.scene, "box");
  Fig6() {
    REQUIRE(s.robot_start.yaw == 0.0);
    for (int i = 0; i < 4; ++i) legs.push_back(footprint(s.scene, "table_leg_" + std::to_string(i)));
  }
  /// True when no direction of the bin meets a leg (grown by 1 cm).
  bool misses_legs(double beam, double increment) const {
    for (const Rect& leg : legs) {
      if (over_bin(beam, increment, [&](double a) { return enter_rect(origin, a, grown(leg, 0.01)); }).min < kInf)
        return false;
    }
    return true;
  }
};

}  // namespace

TEST_CASE("Fig. 6: with h_r = 0.40 PFF sees the low table top to its full extent", "[pff][paper][fig6]") {
  const Fig6 f;
  const PffParams p = fig6_params(0.40f);
  Filter filter(p);
  const LaserScan& scan = filter.process(fig6_cloud());
  REQUIRE(scan.ranges.size() == 451);
  const double inc = deg_to_rad(double(p.resolution_deg));
  std::size_t top_beams = 0, between_legs = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = beam_angle(p, i);
    const OverBin top = over_bin(a, inc, [&](double t) { return enter_rect(f.origin, t, f.top); });
    if (!top.all) continue;  // only beams whose whole bin faces the top
    ++top_beams;
    const bool under_top_between_legs = f.misses_legs(a, inc);
    between_legs += under_top_between_legs ? 1u : 0u;
    INFO("beam " << i << " at " << travkit::rad_to_deg(a) << " deg: range " << scan.ranges[i] << ", top edge "
                 << top.min << " - " << top.centre << (under_top_between_legs ? " (between the legs)" : ""));
    CHECK(double(scan.ranges[i]) >= top.min - 0.01);
    CHECK(double(scan.ranges[i]) <= top.centre + 0.01);
  }
  // The top spans -16.3 to -39.1 deg: 55 whole bins, 28 of them between the legs.
  CHECK(top_beams >= 50);
  CHECK(between_legs >= 20);
}

TEST_CASE("Fig. 6: from 0.45 m PFF still blocks the low table, but behind its edge", "[pff][paper][fig6]") {
  // Why the tests above mount the VLP-16 at 0.35 m: from 0.45 m its -3 deg
  // laser passes over the top's edge and comes down onto the top's surface
  // (z = 0.34) at (0.45 - 0.34) / tan 3 deg = 2.10 m, while the -5 deg laser
  // already passes under the top. The table is still an obstacle for
  // h_r = 0.40, but its edge is 0.1-0.35 m nearer than the scan shows it.
  const Fig6 f;
  const double height = 0.45;
  const PffParams p = fig6_params(0.40f, height);
  Filter filter(p);
  const LaserScan& scan = filter.process(simulate_fig6(height));
  const double inc = deg_to_rad(double(p.resolution_deg));
  const auto top_z = f.s.scene.aabb(*f.s.scene.find("table_top"))->max().z();
  const double on_surface = (height - top_z) / std::tan(deg_to_rad(3.0));
  std::size_t checked = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = beam_angle(p, i);
    const OverBin near_edge = over_bin(a, inc, [&](double t) { return enter_rect(f.origin, t, f.top); });
    const OverBin far_edge = over_bin(a, inc, [&](double t) -> std::optional<double> {
      if (!enter_rect(f.origin, t, f.top)) return std::nullopt;
      return exit_rect(f.origin, t, f.top);
    });
    if (!near_edge.all || !f.misses_legs(a, inc) || near_edge.max > on_surface - 0.05 || far_edge.min < on_surface + 0.05)
      continue;
    ++checked;
    INFO("beam " << i << " at " << travkit::rad_to_deg(a) << " deg: range " << scan.ranges[i] << ", edge "
                 << near_edge.centre << ", surface hit " << on_surface);
    CHECK(double(scan.ranges[i]) == Approx(on_surface).margin(0.01));
    CHECK(double(scan.ranges[i]) > near_edge.centre + 0.05);
  }
  CHECK(checked >= 15);
}

TEST_CASE("Fig. 6: with h_r = 0.25 PFF sees only the table's legs", "[pff][paper][fig6]") {
  const Fig6 f;
  const PffParams p = fig6_params(0.25f);
  Filter filter(p);
  const LaserScan& scan = filter.process(fig6_cloud());
  const double inc = deg_to_rad(double(p.resolution_deg));
  std::size_t between_legs = 0, leg_beams = 0;
  std::vector<int> beams_per_leg(4, 0);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = beam_angle(p, i);
    const OverBin top = over_bin(a, inc, [&](double t) { return enter_rect(f.origin, t, f.top); });
    if (!top.all && !top.centre_hits) continue;
    INFO("beam " << i << " at " << travkit::rad_to_deg(a) << " deg: range " << scan.ranges[i]);
    if (top.all && f.misses_legs(a, inc)) {
      // Under the top between the legs: the beam sees past the table, to the wall.
      ++between_legs;
      const OverBin wall = over_bin(a, inc, [&](double t) { return exit_rect(f.origin, t, f.s.area); });
      const double far_edge = exit_rect(f.origin, a, f.top);
      INFO("wall " << wall.min << " - " << wall.centre << ", table's far edge " << far_edge);
      CHECK(double(scan.ranges[i]) > far_edge + 1.0);
      CHECK(double(scan.ranges[i]) >= wall.min - 0.01);
      CHECK(double(scan.ranges[i]) <= wall.centre + 0.01);
      continue;
    }
    for (std::size_t l = 0; l < f.legs.size(); ++l) {
      const OverBin leg = over_bin(a, inc, [&](double t) { return enter_rect(f.origin, t, f.legs[l]); });
      if (!leg.centre_hits) continue;
      ++leg_beams;
      ++beams_per_leg[l];
      INFO("leg " << l << ": " << leg.min << " - " << leg.centre);
      CHECK(double(scan.ranges[i]) >= leg.min - 0.01);
      CHECK(double(scan.ranges[i]) <= leg.centre + 0.01);
    }
  }
  CHECK(between_legs >= 20);
  CHECK(leg_beams >= 4);
  for (int n : beams_per_leg) CHECK(n >= 1);  // each of the four legs is in the scan
}

TEST_CASE("Fig. 6: PFF sees the chair's base and the box for h_r = 0.25 and 0.40", "[pff][paper][fig6]") {
  const Fig6 f;
  for (float robot_height : {0.25f, 0.40f}) {
    INFO("h_r = " << robot_height);
    const PffParams p = fig6_params(robot_height);
    Filter filter(p);
    const LaserScan& scan = filter.process(fig6_cloud());
    const double inc = deg_to_rad(double(p.resolution_deg));
    std::size_t base_beams = 0, box_beams = 0;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const double a = beam_angle(p, i);
      INFO("beam " << i << " at " << travkit::rad_to_deg(a) << " deg: range " << scan.ranges[i]);
      const OverBin base = over_bin(a, inc, [&](double t) { return enter_circle(f.origin, t, f.base.center, f.base.radius); });
      const OverBin pole = over_bin(a, inc, [&](double t) {
        return enter_circle(f.origin, t, f.pole.center, f.pole.radius + 0.01);
      });
      if (base.centre_hits && pole.min == kInf) {
        // Toward the base but past the pole: the range is the base's edge.
        ++base_beams;
        INFO("base edge " << base.min << " - " << base.centre);
        CHECK(double(scan.ranges[i]) >= base.min - 0.01);
        CHECK(double(scan.ranges[i]) <= base.centre + 0.01);
      }
      const OverBin box = over_bin(a, inc, [&](double t) { return enter_rect(f.origin, t, f.box); });
      if (box.all) {
        ++box_beams;
        INFO("box face " << box.min << " - " << box.centre);
        CHECK(double(scan.ranges[i]) >= box.min - 0.01);
        CHECK(double(scan.ranges[i]) <= box.centre + 0.01);
      }
    }
    // Base: 18.9 to 34.3 deg less the pole's 1.3 deg; box: +-5 deg.
    CHECK(base_beams >= 30);
    CHECK(box_beams >= 20);
  }
}

TEST_CASE("Fig. 6: a 2D LiDAR at 0.25 m sees only the chair's pole and misses the box", "[pff][paper][fig6][lidar2d]") {
  const Fig6 f;
  travkit::sensors::Lidar2dParams lidar = travkit::sensors::hokuyo_utm30lx();  // the paper's 2D LiDAR
  lidar.mount_height_m = 0.25f;
  LaserScan scan;
  travkit::sim::simulate_scan(f.s.scene, f.s.robot_start, lidar, nullptr, scan);
  std::size_t pole_beams = 0, base_only_beams = 0, box_beams = 0, between_legs = 0, leg_beams = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = double(lidar.angle_min_rad) + double(i) * double(lidar.angle_increment_rad);
    const double r = double(scan.ranges[i]);
    const double wall = exit_rect(f.origin, a, f.s.area);
    INFO("2D beam " << i << " at " << travkit::rad_to_deg(a) << " deg: range " << r << ", wall " << wall);
    if (const auto pole = enter_circle(f.origin, a, f.pole.center, f.pole.radius)) {
      ++pole_beams;
      CHECK(r == Approx(*pole).margin(1e-3));
    } else if (enter_circle(f.origin, a, f.base.center, f.base.radius) &&
               !enter_circle(f.origin, a, f.pole.center, f.pole.radius + 0.01)) {
      ++base_only_beams;  // over the base: nothing until the wall
      CHECK(r == Approx(wall).margin(1e-3));
    }
    if (enter_rect(f.origin, a, f.box)) {
      ++box_beams;  // over the box
      CHECK(r == Approx(wall).margin(1e-3));
    }
    if (enter_rect(f.origin, a, f.top)) {
      std::optional<double> leg;
      for (const Rect& l : f.legs)
        if (const auto d = enter_rect(f.origin, a, l)) leg = leg ? std::min(*leg, *d) : *d;
      if (leg) {
        ++leg_beams;
        CHECK(r == Approx(*leg).margin(1e-3));
      } else {
        ++between_legs;  // under the top: the table is invisible at 0.25 m
        CHECK(r == Approx(wall).margin(1e-3));
      }
    }
  }
  CHECK(pole_beams >= 2);
  CHECK(base_only_beams >= 50);
  CHECK(box_beams >= 30);
  CHECK(leg_beams >= 4);
  CHECK(between_legs >= 50);
}

// ---- Fig. 8 ---------------------------------------------------------------

namespace {

struct Stairs {
  travkit::sim::SceneWithInfo s = travkit::sim::stairs_scene();
  Rect hole;      // the stairwell, from the lower floor's footprint
  double edge_x;  // the near edge, facing a robot coming from -x
  Stairs() {
    hole = footprint(s.scene, "stairs_lower_floor");
    edge_x = hole.x_min;
    REQUIRE(edge_x == Approx(3.0));
    REQUIRE(s.scene.floor_height(edge_x - 0.01, 0.85) == Approx(0.0));
    REQUIRE(*s.scene.floor_height(edge_x + 0.01, 0.85) == Approx(-0.17));
  }
};

/// A noise-free cloud (optical frame) of a camera body at (x, y, height),
/// heading +x, pitched down, and the PFF parameters that match it (base =
/// the camera's footprint, heading +x).
std::vector<Eigen::Vector3f> camera_cloud(const Scene& scene, const travkit::sensors::PinholeIntrinsics& k, double x,
                                          double y, double height, double pitch_down_deg) {
  travkit::sim::DepthCameraSimulator camera(k, travkit::sim::RangeNoise::none(), 1);
  std::vector<Eigen::Vector3f> cloud;
  camera.cloud(scene,
               travkit::sim::world_optical_from_body(make_pose<double>(x, y, height, 0.0, deg_to_rad(pitch_down_deg), 0.0)),
               cloud);
  return cloud;
}
PffParams camera_params(float height, float pitch_down_deg) {
  PffParams p;
  p.T_base_sensor =
      make_pose<double>(0.0, 0.0, double(height), 0.0, deg_to_rad(double(pitch_down_deg)), 0.0) * travkit::sensors::T_body_optical();
  p.robot_height_m = 0.40f;
  p.fov_deg = 90.0f;
  p.resolution_deg = 0.4f;
  return p;
}

}  // namespace

TEST_CASE("Fig. 8: the virtual wall stands at the stair edge when the floor before it is seen", "[pff][paper][fig8][stairs]") {
  // An Astra 0.5 m up, pitched down 25 deg, 1.4 m before the edge, looking
  // across the stairwell: its rows sample the floor every ~8 mm up to the
  // edge, and it looks down onto the first treads (z = -0.17, -0.34, ...).
  const Stairs st;
  const Eigen::Vector2d o(1.6, 0.85);
  const travkit::sensors::PinholeIntrinsics k = travkit::sensors::astra_preset();
  const PffParams p = camera_params(0.5f, 25.0f);
  Filter filter(p);
  const LaserScan& scan = filter.process(camera_cloud(st.s.scene, k, o.x(), o.y(), 0.5, 25.0));
  const double inc = deg_to_rad(double(p.resolution_deg));
  // The edge segment x = 3.0, y in [0.6, 1.1]: clear of the box at y < 0.55
  // and of the stairwell's corner at y = 1.15.
  const Rect edge{st.edge_x, st.edge_x + 1e-6, 0.6, 1.1};
  std::size_t checked = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = beam_angle(p, i);
    const OverBin e = over_bin(a, inc, [&](double t) { return enter_rect(o, t, edge); });
    if (!e.all) continue;
    ++checked;
    INFO("beam " << i << " at " << travkit::rad_to_deg(a) << " deg: range " << scan.ranges[i] << ", edge "
                 << e.min << " - " << e.max);
    CHECK(filter.winners()[i] == BinAccumulator::kVirtualWall);
    // The wall is the farthest floor return before the edge: within 2 cm.
    CHECK(double(scan.ranges[i]) >= e.min - 0.02);
    CHECK(double(scan.ranges[i]) <= e.max + 0.002);
  }
  CHECK(checked >= 45);  // -10.1 to +10.1 deg
  // Walls stand only where a beam (within one bin) looks into the stairwell.
  std::size_t walls = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (filter.winners()[i] != BinAccumulator::kVirtualWall) continue;
    ++walls;
    const double a = beam_angle(p, i);
    const bool looks_in = enter_rect(o, a - inc, st.hole) || enter_rect(o, a, st.hole) || enter_rect(o, a + inc, st.hole);
    INFO("wall in beam " << i << " at " << travkit::rad_to_deg(a) << " deg");
    CHECK(looks_in);
  }
  CHECK(walls == filter.stats().wall_bins);
  CHECK(walls >= checked);
}

TEST_CASE("Fig. 8: when the floor before the edge is not seen the wall follows the policy", "[pff][paper][fig8][stairs]") {
  // The documented fallback (paper 000 Sec. III-B: "if the sensor cannot
  // perceive the floor, the points are replaced to build such a wall
  // directly in front of the robot"). A level Astra 0.5 m up and 0.8 m
  // before the edge: its lowest row looks 24.7 deg down and meets the floor
  // 1.09 m ahead, past the edge, so in the beams toward the stairwell it
  // sees hole points but no floor in front of them.
  const Stairs st;
  const Eigen::Vector2d o(2.2, 0.85);
  const double height = 0.5;
  const travkit::sensors::PinholeIntrinsics k = travkit::sensors::astra_preset();
  const std::vector<Eigen::Vector3f> cloud = camera_cloud(st.s.scene, k, o.x(), o.y(), height, 0.0);
  PffParams p = camera_params(float(height), 0.0f);
  const double inc = deg_to_rad(double(p.resolution_deg));
  // Beams toward the edge at y in [0.65, 0.95] (-14 to +7 deg): clear of
  // the box at y < 0.55 on the right, and of the stairwell's left wall,
  // whose inner face (y = 1.15) the rays at 13 deg and more meet less than
  // 8 cm below the floor, i.e. in the floor band.
  const Rect edge{st.edge_x, st.edge_x + 1e-6, 0.65, 0.95};
  const auto toward_stairwell = [&](std::size_t i) {
    return over_bin(beam_angle(p, i), inc, [&](double t) { return enter_rect(o, t, edge); }).all;
  };

  SECTION("kFixedDistance: the wall is fixed_wall_distance_m ahead") {
    p.wall_policy = StairWallPolicy::kFixedDistance;
    p.fixed_wall_distance_m = 0.5f;
    Filter filter(p);
    const LaserScan& scan = filter.process(cloud);
    std::size_t checked = 0;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      if (!toward_stairwell(i)) continue;
      ++checked;
      INFO("beam " << i << ": range " << scan.ranges[i]);
      CHECK(filter.winners()[i] == BinAccumulator::kVirtualWall);
      CHECK(scan.ranges[i] == Approx(0.5f).margin(1e-6));
    }
    CHECK(checked >= 45);
  }

  SECTION("kAtFloorCrossing: the wall is where the steepest ray into the hole crosses the floor plane") {
    p.wall_policy = StairWallPolicy::kAtFloorCrossing;
    Filter filter(p);
    const LaserScan& scan = filter.process(cloud);
    // From the camera model alone: the lowest row's pixel (u, h - 1) looks
    // along (1, -(u - cx)/fx, -(v - cy)/fy) in the camera body frame, so it
    // crosses z = 0 at horizontal distance height * sqrt(1 + rx^2) / ry. A
    // beam's wall is the smallest crossing among the pixels in its bin.
    const double ry = (double(k.height - 1) - double(k.cy)) / double(k.fy);
    std::size_t checked = 0;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      if (!toward_stairwell(i)) continue;
      const double a = beam_angle(p, i);
      double crossing = kInf;
      for (std::uint32_t u = 0; u < k.width; ++u) {
        const double rx = (double(u) - double(k.cx)) / double(k.fx);
        const double azimuth = std::atan2(-rx, 1.0);
        if (azimuth >= a - inc / 2 && azimuth < a + inc / 2)
          crossing = std::min(crossing, height * std::sqrt(1.0 + rx * rx) / ry);
      }
      REQUIRE(std::isfinite(crossing));
      ++checked;
      const double edge_distance = *enter_rect(o, a, edge);
      INFO("beam " << i << " at " << travkit::rad_to_deg(a) << " deg: range " << scan.ranges[i] << ", crossing "
                   << crossing << ", true edge " << edge_distance);
      CHECK(filter.winners()[i] == BinAccumulator::kVirtualWall);
      CHECK(double(scan.ranges[i]) == Approx(crossing).margin(2e-3));
      CHECK(double(scan.ranges[i]) > edge_distance);  // "the farthest the edge can be"
    }
    CHECK(checked >= 45);
  }
}

TEST_CASE("Fig. 8: a 2D LiDAR at 0.25 m sees no obstacle at the stair edge", "[pff][paper][fig8][lidar2d]") {
  const Stairs st;
  travkit::sensors::Lidar2dParams lidar = travkit::sensors::hokuyo_utm30lx();
  lidar.mount_height_m = 0.25f;
  const travkit::Pose2 robot{1.6, 0.85, 0.0};
  LaserScan scan;
  travkit::sim::simulate_scan(st.s.scene, robot, lidar, nullptr, scan);
  const Eigen::Vector2d o(robot.x, robot.y);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = double(lidar.angle_min_rad) + double(i) * double(lidar.angle_increment_rad);
    const auto edge = enter_rect(o, a, Rect{st.edge_x, st.edge_x + 1e-6, 0.6, 1.1});
    if (!edge) continue;
    ++checked;
    const double wall = exit_rect(o, a, st.s.area);
    INFO("2D beam " << i << " at " << travkit::rad_to_deg(a) << " deg: range " << scan.ranges[i] << ", edge " << *edge
                    << ", room wall " << wall);
    CHECK(double(scan.ranges[i]) > *edge + 2.0);  // straight over the stairwell
    CHECK(double(scan.ranges[i]) == Approx(wall).margin(1e-3));
  }
  CHECK(checked >= 70);
}

// ---- Tilt correction (paper 001, Sec. V-B) --------------------------------

namespace {

/// A floor and a wide 1 m high block whose face is 3 m ahead of the origin.
Scene face_scene() {
  Scene scene;
  scene.add_plane({0.0, {}});
  scene.add_box(travkit::sim::Box::axis_aligned({3.0, -2.0, 0.0}, {3.2, 2.0, 1.0}));
  return scene;
}

std::vector<travkit::sim::LidarPoint> tilted_vlp16(const Scene& scene, double height, double roll_deg,
                                                   double pitch_deg) {
  travkit::sim::Vlp16Simulator lidar(travkit::sensors::Vlp16Geometry::default_geometry(),
                                     travkit::sensors::Vlp16Params{}, travkit::sim::RangeNoise::none(), 2);
  std::vector<travkit::sim::LidarPoint> points;
  lidar.simulate(scene, make_pose<double>(0.0, 0.0, height, deg_to_rad(roll_deg), deg_to_rad(pitch_deg), 0.0), points);
  return points;
}

/// An accelerometer at rest in the tilted sensor: +g along the world's up.
Eigen::Vector3f exact_gravity(double roll_deg, double pitch_deg) {
  const Eigen::Matrix3d R_world_sensor =
      make_pose<double>(0, 0, 0, deg_to_rad(roll_deg), deg_to_rad(pitch_deg), 0.0).linear();
  return (R_world_sensor.transpose() * Eigen::Vector3d(0, 0, 9.81)).cast<float>();
}

struct FaceCheck {
  std::size_t beams = 0, within = 0;
  double worst = 0.0;
};
/// The beams from -20 to +20 deg against the face x = 3.0.
FaceCheck check_face(const LaserScan& scan, const PffParams& p, double margin) {
  FaceCheck c;
  const double inc = deg_to_rad(double(p.resolution_deg));
  const Rect face{3.0, 3.2, -2.0, 2.0};
  for (int deg = -20; deg <= 20; deg += 2) {
    const auto i = scan.beam_index(float(deg_to_rad(double(deg))));
    REQUIRE(i);
    const OverBin f = over_bin(beam_angle(p, *i), inc, [&](double t) { return enter_rect({0.0, 0.0}, t, face); });
    REQUIRE(f.all);
    const double r = double(scan.ranges[*i]);
    ++c.beams;
    const double error = r < f.min ? f.min - r : (r > f.centre ? r - f.centre : 0.0);
    c.worst = std::max(c.worst, error);
    c.within += error <= margin ? 1u : 0u;
  }
  return c;
}

}  // namespace

TEST_CASE("tilt: a rolled or pitched VLP-16 levelled by its exact gravity places a face 3 m ahead within 1 cm", "[pff][paper][tilt]") {
  const Scene scene = face_scene();
  const PffParams p = PffParams::with_sensor_height(0.5f);  // the nominal, level mount
  for (double roll : {-10.0, 0.0, 10.0}) {
    for (double pitch : {-10.0, 0.0, 10.0}) {
      if (roll == 0.0 && pitch == 0.0) continue;
      INFO("roll " << roll << " deg, pitch " << pitch << " deg");
      const std::vector<travkit::sim::LidarPoint> cloud = tilted_vlp16(scene, 0.5, roll, pitch);
      Filter filter(p);
      const FaceCheck levelled = check_face(filter.process(cloud, 0.0, exact_gravity(roll, pitch)), p, 0.01);
      INFO("levelled: worst error " << levelled.worst << " m");
      CHECK(levelled.within == levelled.beams);
      CHECK(filter.stats().hole_points == 0);  // the floor came out flat
      // Without the IMU the tilted floor is read as obstacles or holes.
      Filter blind(p);
      blind.process(cloud);
      const FaceCheck raw = check_face(blind.scan(), p, 0.01);
      INFO("not levelled: worst error " << raw.worst << " m, " << raw.within << " of " << raw.beams << " beams within 1 cm");
      CHECK(blind.stats().obstacle_points + blind.stats().hole_points > filter.stats().obstacle_points);
      CHECK(raw.worst > 0.02);  // twice the tolerance: the ground slope allowance keeps walls off a floor tilted 10 deg
    }
  }
}

TEST_CASE("tilt: a noisy gravity reading degrades the levelling gracefully", "[pff][paper][tilt]") {
  // An attitude error delta tilts the levelled floor: a floor return at
  // distance d moves by d tan(delta) in height, while horizontal distances
  // change by a factor cos(delta) only. PFF is unaffected as long as the
  // floor in front of the obstacle stays inside the floor band and below
  // min_obstacle_height (5 cm): delta < atan(0.03 / 3) = 0.57 deg keeps it
  // within floor_tolerance up to the face 3 m ahead. Beyond ~0.95 deg
  // (0.05 / 3) floor returns before the face turn into false obstacles.
  const Scene scene = face_scene();
  const PffParams p = PffParams::with_sensor_height(0.5f);
  // Pitched nose down, so the floor in front of the face is seen from 1.1 m
  // on (the -15 deg laser then looks 25 deg down) and an error can lift it.
  const double roll = 10.0, pitch = 10.0;
  const std::vector<travkit::sim::LidarPoint> cloud = tilted_vlp16(scene, 0.5, roll, pitch);
  const Eigen::Vector3f exact = exact_gravity(roll, pitch);

  SECTION("an accelerometer with 0.03 m/s^2 of noise per axis (seeded)") {
    travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{}, 77);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::Vector3f noisy = exact + 0.03f * Eigen::Vector3d(noise.standard_normal(), noise.standard_normal(),
                                                                    noise.standard_normal())
                                                       .cast<float>();
      const double error_deg = travkit::rad_to_deg(std::acos(
          std::clamp(double(noisy.normalized().dot(exact.normalized())), -1.0, 1.0)));
      INFO("trial " << trial << ": attitude error " << error_deg << " deg");
      REQUIRE(error_deg < 0.5);  // the seed's draws stay inside the documented bound
      Filter filter(p);
      const FaceCheck c = check_face(filter.process(cloud, 0.0, noisy), p, 0.015);
      INFO("worst error " << c.worst << " m");
      CHECK(c.within == c.beams);
    }
  }

  SECTION("a 3 deg error: the floor ahead rises into the obstacle band before the face") {
    // The reading tilted by 3 deg about the sensor's level y axis, so the
    // floor ahead seems to climb: returns beyond 0.05 / tan(3 deg) = 0.95 m
    // rise above 5 cm.
    const Eigen::Matrix3f R_world_sensor =
        make_pose<float>(0, 0, 0, float(deg_to_rad(roll)), float(deg_to_rad(pitch)), 0).linear();
    const Eigen::Vector3f wrong =
        R_world_sensor.transpose() * Eigen::AngleAxisf(float(deg_to_rad(3.0)), Eigen::Vector3f::UnitY()) *
        Eigen::Vector3f(0, 0, 9.81f);
    Filter filter(p);
    const LaserScan& scan = filter.process(cloud, 0.0, wrong);
    const auto ahead = scan.beam_index(0.0f);
    REQUIRE(ahead);
    INFO("range ahead " << scan.ranges[*ahead]);
    CHECK(scan.ranges[*ahead] < 2.7f);
    CHECK(scan.ranges[*ahead] > 0.9f);
  }
}
