#pragma once
// A brute-force PFF written from the documented rules, point by point and in
// the plainest way, for the filter's tests to compare against. It shares
// only the sensor-to-base transform and the exact (double atan2) binning.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "travkit/pff/angle_bins.hpp"
#include "travkit/pff/params.hpp"
#include "travkit/pff/point_transform.hpp"

namespace reference {

struct Result {
  std::vector<float> ranges;  // +inf where nothing
  std::uint64_t invalid = 0, range = 0, height = 0, fov = 0, floor = 0, obstacle = 0, hole = 0;
  std::uint32_t wall_bins = 0;
};

inline Result run(const std::vector<Eigen::Vector3f>& cloud, const travkit::pff::PffParams& p,
                  const travkit::pff::PointTransform& t) {
  const travkit::pff::AngleBins bins(p.fov_deg, p.resolution_deg);
  const float inf = std::numeric_limits<float>::infinity();
  Result r;
  std::vector<float> nearest(bins.size(), inf);
  struct Hole {
    float d2, z, crossing_d2;
  };
  std::vector<std::vector<Hole>> holes(bins.size());
  std::vector<std::vector<float>> floors(bins.size());
  const Eigen::Vector3f s = t.translation();
  for (const Eigen::Vector3f& q : cloud) {
    if (!q.allFinite()) { ++r.invalid; continue; }
    const Eigen::Vector3f b = t.apply(q.x(), q.y(), q.z());
    const float d2 = b.x() * b.x() + b.y() * b.y();
    if (!(d2 >= p.range_min_m * p.range_min_m && d2 < p.range_max_m * p.range_max_m)) { ++r.range; continue; }
    const float z = b.z();
    const bool obstacle = z >= p.min_obstacle_height_m && z <= p.robot_height_m;
    const bool floor = z >= -p.hole_depth_m && z <= p.floor_tolerance_m;
    const bool hole = z < -p.hole_depth_m;
    if (!obstacle && !floor && !hole) { ++r.height; continue; }
    if (floor && !p.detect_holes) { ++r.floor; continue; }
    const std::uint32_t bin = bins.exact_bin_of(b.x(), b.y());
    if (bin == travkit::pff::AngleBins::kOutside) { ++r.fov; continue; }
    if (obstacle) {
      ++r.obstacle;
      if (d2 < nearest[bin]) nearest[bin] = d2;
    } else if (floor) {
      ++r.floor;
      floors[bin].push_back(d2);
    } else {
      ++r.hole;
      if (!p.detect_holes) continue;
      // The sensor stands above the scan origin: the ray's floor crossing
      // is the point scaled by h / (h - z).
      float c2 = d2;
      if (s.z() > 0.0f) {
        const float k = s.z() / (s.z() - z);
        c2 = k * k * d2;
      }
      holes[bin].push_back({d2, z, c2});
    }
  }
  if (p.detect_holes) {
    // Rays crossing the floor plane nearer than the frame's nearest floor
    // return cross it where the sensor sees no floor: they do not vote.
    float nearest_floor = inf;
    bool any_floor = false;
    for (const auto& bin_floors : floors) {
      for (float f : bin_floors) {
        nearest_floor = std::min(nearest_floor, f);
        any_floor = true;
      }
    }
    if (!any_floor || !p.skip_blind_zone_rays) nearest_floor = 0.0f;
    const double slope = std::tan(double(p.ground_slope_deg) * 3.14159265358979323846 / 180.0);
    for (std::uint32_t bin = 0; bin < bins.size(); ++bin) {
      if (holes[bin].empty()) continue;
      // The floor border before every point below the band, then the
      // points deeper than ground falling away at the slope from there.
      const auto border_before = [&](float crossing) {
        float border = -1.0f;
        for (float f : floors[bin]) {
          if (f < crossing) border = std::max(border, f);
        }
        return border;
      };
      float crossing_all = inf;
      for (const Hole& h : holes[bin]) crossing_all = std::min(crossing_all, h.crossing_d2);
      if (crossing_all == inf) continue;
      const float first_border = border_before(crossing_all);
      const double from = first_border > 0.0f ? std::sqrt(double(first_border)) : 0.0;
      std::uint32_t votes = 0, deep = 0;
      float crossing = inf;
      for (const Hole& h : holes[bin]) {
        if (h.crossing_d2 < nearest_floor) continue;
        const double allowance = double(p.hole_depth_m) + std::max(0.0, std::sqrt(double(h.d2)) - from) * slope;
        if (-double(h.z) <= allowance) continue;
        ++votes;
        if (-h.z > p.blind_hole_depth_m) ++deep;
        crossing = std::min(crossing, h.crossing_d2);
      }
      if (votes < p.min_hole_points) continue;
      const float border = border_before(crossing);
      float wall = border;
      if (wall < 0.0f && deep < p.min_hole_points) continue;  // no floor seen, too shallow to believe
      if (wall < 0.0f) {
        wall = p.wall_policy == travkit::pff::StairWallPolicy::kFixedDistance
                   ? p.fixed_wall_distance_m * p.fixed_wall_distance_m
                   : crossing;
      }
      wall = std::max(wall, p.range_min_m * p.range_min_m);
      if (wall < nearest[bin]) {
        nearest[bin] = wall;
        ++r.wall_bins;
      }
    }
  }
  r.ranges.resize(bins.size());
  for (std::uint32_t bin = 0; bin < bins.size(); ++bin) r.ranges[bin] = nearest[bin] < inf ? std::sqrt(nearest[bin]) : inf;
  return r;
}

}  // namespace reference
