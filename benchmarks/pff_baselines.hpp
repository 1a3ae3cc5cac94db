#pragma once
// The two baselines PFF is measured against, shared by bench_pff (time) and
// pff_instructions (instruction counts), so both count the same code.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/point_traits.hpp"
#include "travkit/pff/params.hpp"

namespace bench {

/// Touches every coordinate once with independent accumulators: no filter
/// over the same cloud can be faster than this (the memory floor).
template <class Cloud>
float stream_read(const Cloud& cloud) {
  float sx = 0, sy = 0, sz = 0, tx = 0, ty = 0, tz = 0;
  std::size_t i = 0;
  for (; i + 1 < cloud.size(); i += 2) {
    sx += travkit::point_x(cloud[i]);
    sy += travkit::point_y(cloud[i]);
    sz += travkit::point_z(cloud[i]);
    tx += travkit::point_x(cloud[i + 1]);
    ty += travkit::point_y(cloud[i + 1]);
    tz += travkit::point_z(cloud[i + 1]);
  }
  if (i < cloud.size()) sx += travkit::point_x(cloud[i]);
  return sx + sy + sz + tx + ty + tz;
}

/// pointcloud_to_laserscan's loop, with the transform into the base frame
/// it gets from tf2: per point a NaN test, the height test, hypot and atan2
/// in double, and the minimum per bin. No stairs.
class NaiveScan {
 public:
  explicit NaiveScan(const travkit::pff::PffParams& p)
      : p_(p), R_(p.T_base_sensor.linear()), h_(p.T_base_sensor.translation().z()),
        angle_min_(-travkit::deg_to_rad(double(p.fov_deg)) / 2), increment_(travkit::deg_to_rad(double(p.resolution_deg))),
        ranges_(static_cast<std::size_t>(double(p.fov_deg) / double(p.resolution_deg)) + 1) {}

  template <class Cloud>
  const std::vector<double>& process(const Cloud& cloud) {
    std::fill(ranges_.begin(), ranges_.end(), std::numeric_limits<double>::infinity());
    for (const auto& q : cloud) {
      const Eigen::Vector3d s(double(travkit::point_x(q)), double(travkit::point_y(q)), double(travkit::point_z(q)));
      if (std::isnan(s.x()) || std::isnan(s.y()) || std::isnan(s.z())) continue;
      const Eigen::Vector3d b = R_ * s + Eigen::Vector3d(0, 0, h_);
      if (b.z() > double(p_.robot_height_m) || b.z() < double(p_.min_obstacle_height_m)) continue;
      const double range = std::hypot(b.x(), b.y());
      if (range < double(p_.range_min_m) || range > double(p_.range_max_m)) continue;
      const double angle = std::atan2(b.y(), b.x());
      if (angle < angle_min_ - increment_ / 2 || angle > -angle_min_ + increment_ / 2) continue;
      const auto index = static_cast<std::size_t>((angle - angle_min_) / increment_ + 0.5);
      if (index < ranges_.size() && range < ranges_[index]) ranges_[index] = range;
    }
    return ranges_;
  }

 private:
  travkit::pff::PffParams p_;
  Eigen::Matrix3d R_;
  double h_, angle_min_, increment_;
  std::vector<double> ranges_;
};

}  // namespace bench
