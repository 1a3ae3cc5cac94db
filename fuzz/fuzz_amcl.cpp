// localization::Amcl::update on a small fixed map (a 4 m x 3 m room with a
// box, 0.1 m cells, 20 to 100 particles) with odometry poses, scan headers,
// ranges and sensor poses from the input, NaN, inf, 1e300 and denormals
// included. update() is documented never to throw for bad per-call data
// (any exception escaping it is a bug) and to skip it with a status,
// keeping the filter's state: when it does not run, the particles must be
// bit-identical to before and rejected_updates() must count the
// kOdometryRejected / kScanRejected skips. After every update that ran,
// the set holds min..max particles with finite weights summing to 1. Then
// a run of good
// input follows (odometry moving 0.3 m a step, scans simulated in the room):
// the filter must run on it (not be silently dead) and end with a finite
// estimate and covariance.
//
// Input: u8 flags (bit 0: omnidirectional motion model; bit 1: initialize
// from a mean x, y, yaw and covariance diagonal, six raw doubles, falling
// back to initialize_global when refused), then records of u8 op:
//  - bit 0: odometry x, y, yaw as raw doubles; else i16 dx, dy [mm] and
//    dyaw [mrad] are added to the last odometry;
//  - bit 1: scan header stamp (raw double), angle_min, angle_increment,
//    range_min, range_max (raw floats); else the last header;
//  - bit 2: u8 beam count (mod 65) and the ranges as raw floats; else a
//    scan cast in the room from the odometry pose (from the room's centre
//    when that is not inside the room);
//  - bit 3: T_base_sensor x, y, yaw as raw doubles; else the identity;
//  - bit 4: force_update() first.
// At most 48 records are run.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "fuzz_input.hpp"
#include "travkit/core/angles.hpp"
#include "travkit/localization/amcl.hpp"
#include "travkit/mapping/occupancy_grid.hpp"

namespace {

using travkit::LaserScan;
using travkit::Pose2;
using travkit::localization::Amcl;
using travkit::localization::AmclParams;
using travkit::localization::AmclStatus;
using travkit::mapping::OccupancyGrid;

constexpr int kWidth = 40, kHeight = 30;
constexpr double kResolution = 0.1;

bool wall(int i, int j) {
  const bool border = i == 0 || j == 0 || i == kWidth - 1 || j == kHeight - 1;
  const bool box = i >= 28 && i < 32 && j >= 18 && j < 22;
  return border || box;
}

OccupancyGrid room() {
  OccupancyGrid grid(kWidth, kHeight, kResolution, Pose2{-2.0, -1.5, 0.0});
  for (int j = 0; j < kHeight; ++j) {
    for (int i = 0; i < kWidth; ++i) grid.set_probability(i, j, wall(i, j) ? 1.0f : 0.0f);
  }
  return grid;
}

bool inside_room(const Pose2& p) {
  const bool in_box = p.x > 0.75 && p.x < 1.25 && p.y > 0.25 && p.y < 0.75;
  return std::isfinite(p.yaw) && p.x > -1.8 && p.x < 1.8 && p.y > -1.3 && p.y < 1.3 && !in_box;
}

/// Distance along (c, s) from (x, y) to the box [x0, x1] x [y0, y1] (slab
/// method); inside = true gives the exit distance from within.
double ray_box(double x, double y, double c, double s, double x0, double x1, double y0, double y1, bool inside) {
  double t_near = -std::numeric_limits<double>::infinity(), t_far = std::numeric_limits<double>::infinity();
  const double o[2] = {x, y}, d[2] = {c, s}, lo[2] = {x0, y0}, hi[2] = {x1, y1};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < lo[k] || o[k] > hi[k]) return std::numeric_limits<double>::infinity();
      continue;
    }
    const double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    t_near = std::max(t_near, std::min(a, b));
    t_far = std::min(t_far, std::max(a, b));
  }
  if (inside) return t_far;
  return t_near <= t_far && t_near >= 0.0 ? t_near : std::numeric_limits<double>::infinity();
}

/// 36 beams over the header's angles from `pose` (the room's centre when
/// that is not inside the room), cast at the room's inner walls and the box.
LaserScan simulated_scan(const Pose2& pose, const LaserScan& header) {
  LaserScan scan = header;
  scan.ranges.clear();
  const Pose2 at = inside_room(pose) ? pose : Pose2{};
  for (int k = 0; k < 36; ++k) {
    const double a = at.yaw + double(header.angle_min) + k * double(header.angle_increment);
    const double c = std::isfinite(a) ? std::cos(a) : 1.0, s = std::isfinite(a) ? std::sin(a) : 0.0;
    const double wall_m = ray_box(at.x, at.y, c, s, -1.9, 1.9, -1.4, 1.4, true);
    const double box_m = ray_box(at.x, at.y, c, s, 0.8, 1.2, 0.3, 0.7, false);
    scan.ranges.push_back(float(std::min(wall_m, box_m)));
  }
  return scan;
}

LaserScan default_header() {
  LaserScan h;
  h.angle_min = -travkit::kPi<float>;
  h.angle_increment = travkit::deg_to_rad(10.0f);
  h.angle_max = h.angle_min + 35 * h.angle_increment;
  h.range_min = 0.05f;
  h.range_max = 8.0f;
  return h;
}

void check_set(const Amcl& amcl) {
  using travkit_fuzz::check;
  const auto& particles = amcl.particles();
  check(particles.size() >= amcl.params().min_particles && particles.size() <= amcl.params().max_particles);
  check(amcl.last_update().particles == particles.size());
  double total = 0.0;
  for (const auto& p : particles) {
    check(std::isfinite(p.weight) && p.weight >= 0.0);
    total += p.weight;
  }
  check(std::abs(total - 1.0) < 1e-6);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using travkit_fuzz::check;
  static const OccupancyGrid map = room();
  travkit_fuzz::Input in(data, size);
  const std::uint8_t flags = in.take<std::uint8_t>();
  AmclParams params;
  params.min_particles = 20;
  params.max_particles = 100;
  if ((flags & 1u) != 0) params.motion_model = travkit::localization::MotionModel::kOmni;
  Amcl amcl(map, params, 7);
  bool started = false;
  if ((flags & 2u) != 0) {
    const Pose2 mean{in.take<double>(), in.take<double>(), in.take<double>()};
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 3; ++k) covariance(k, k) = in.take<double>();
    try {
      amcl.initialize(mean, covariance);
      started = true;
    } catch (const travkit::Error&) {
      // A non-finite mean or a covariance that is not PSD: documented.
    }
  }
  if (!started) amcl.initialize_global();

  Pose2 odometry;
  Pose2 T_base_sensor;
  LaserScan header = default_header();
  LaserScan scan;
  std::size_t rejected = 0;
  double last_used_stamp = 0.0;  // scans older than the last one used are refused (kScanOutOfOrder)
  std::vector<travkit::localization::Particle> before;
  const auto step = [&](bool force) {
    if (force) amcl.force_update();
    before = amcl.particles();
    const bool ran = amcl.update(odometry, scan, T_base_sensor);
    const AmclStatus status = amcl.last_status();
    if (status == AmclStatus::kOdometryRejected || status == AmclStatus::kOdometryJump ||
        status == AmclStatus::kScanRejected || status == AmclStatus::kScanOutOfOrder) {
      ++rejected;
    }
    if (ran) last_used_stamp = std::max(last_used_stamp, scan.stamp);
    check(amcl.rejected_updates() == rejected);
    check(ran == (status == AmclStatus::kUpdated || status == AmclStatus::kMotionOnly));
    if (ran) {
      check_set(amcl);
    } else {
      const auto& after = amcl.particles();
      check(after.size() == before.size() &&
            (after.empty() || std::memcmp(after.data(), before.data(), after.size() * sizeof(after[0])) == 0));
    }
    return ran;
  };

  for (int record = 0; record < 48 && in.remaining() > 0; ++record) {
    const std::uint8_t op = in.take<std::uint8_t>();
    if ((op & 1u) != 0) {
      odometry = {in.take<double>(), in.take<double>(), in.take<double>()};
    } else {
      const double dx = in.take<std::int16_t>() * 1e-3, dy = in.take<std::int16_t>() * 1e-3;
      odometry = odometry * Pose2{dx, dy, in.take<std::int16_t>() * 1e-3};
    }
    if ((op & 2u) != 0) {
      header.stamp = in.take<double>();
      header.angle_min = in.take<float>();
      header.angle_increment = in.take<float>();
      header.range_min = in.take<float>();
      header.range_max = in.take<float>();
    }
    if ((op & 4u) != 0) {
      scan = header;
      scan.ranges.clear();
      const int n = in.take<std::uint8_t>() % 65;
      for (int k = 0; k < n; ++k) scan.ranges.push_back(in.take<float>());
    } else {
      scan = simulated_scan(odometry, header);
    }
    scan.angle_max = scan.angle_min + float(scan.ranges.empty() ? 0 : scan.ranges.size() - 1) * scan.angle_increment;
    T_base_sensor = (op & 8u) != 0 ? Pose2{in.take<double>(), in.take<double>(), in.take<double>()} : Pose2{};
    step((op & 16u) != 0);
  }

  // Good input after whatever came before: the filter must still run and
  // end with a finite estimate.
  header = default_header();
  T_base_sensor = Pose2{};
  int ran = 0;
  for (int k = 1; k <= 8; ++k) {
    odometry = Pose2{0.3 * k, 0.0, 0.05 * k};
    scan = simulated_scan(Pose2{0.0, 0.0, 0.0}, header);
    scan.stamp = std::max(last_used_stamp, 1000.0) + k;  // later than any scan used (or equal, near 1e308)
    if (step(false)) ++ran;
  }
  check(ran > 0);
  const auto& estimate = amcl.estimate();
  check(std::isfinite(estimate.pose.x) && std::isfinite(estimate.pose.y) && std::isfinite(estimate.pose.yaw));
  check(estimate.covariance.allFinite());
  return 0;
}
