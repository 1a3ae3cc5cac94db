#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "travkit/core/angles.hpp"
#include "travkit/core/cloud_traits.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/core/seeded_random.hpp"
#include "travkit/pff/params.hpp"
#include "travkit/sensors/depth_camera.hpp"

namespace travkit::pff {

/// Where to look for the floor and how to fit it. All directions are in the
/// cloud's own frame (the sensor frame); distances in metres, angles in degrees.
struct FloorCalibrationParams {
  /// Roughly "up" in the sensor frame: +z for a LiDAR mounted upright,
  /// (0, -1, 0) for a camera's optical frame (y down). The floor's normal
  /// must lie within max_tilt_deg of it.
  Eigen::Vector3f up_in_sensor{0.0f, 0.0f, 1.0f};
  /// The sensor direction that becomes the base's +x once levelled (the
  /// scan's 0 rad): +x for a LiDAR, (0, 0, 1) for an optical frame. It must
  /// not be parallel to up_in_sensor.
  Eigen::Vector3f forward_in_sensor{1.0f, 0.0f, 0.0f};
  float max_tilt_deg = 30.0f;    ///< [deg] largest angle between the floor's normal and up, in (0, 80]
  /// [deg] with a gravity vector, the normal must lie this close to it: an
  /// accelerometer at rest knows up to a degree or two, a ramp is a few more.
  float gravity_tolerance_deg = 8.0f;
  float min_height_m = 0.02f;    ///< [m] the floor is at least this far below the sensor, > 0
  float max_height_m = 4.0f;     ///< [m] and at most this far, > min_height_m
  float min_range_m = 0.2f;      ///< [m] nearer points (the robot itself, dust) are not used, >= 0
  float max_range_m = 12.0f;     ///< [m] farther points are not used: their noise and the floor's slope grow with range
  float inlier_distance_m = 0.03f;  ///< [m] a point this close to a plane supports it, > 0
  std::uint32_t iterations = 600;   ///< RANSAC hypotheses, in [1, 100000]
  std::uint32_t max_samples = 8000; ///< points the fit uses at most (every k-th valid one), in [16, 10^7]
  /// The floor is the lowest horizontal plane with at least this share of
  /// the best plane's support: a table top or a bed can hold more points
  /// than the visible floor, but the robot drives on what lies beneath.
  float lowest_plane_share = 0.3f;
  std::uint32_t min_inliers = 30;   ///< fewer supporting points is "no floor found", >= 3
  std::uint64_t seed = 1;           ///< RANSAC draws: the same cloud and seed give the same plane

  /// \throw travkit::Error naming the first field out of its range.
  void validate() const {
    using travkit::detail::throw_error;
    const auto unit = [](const Eigen::Vector3f& v) { return v.allFinite() && v.norm() > 1e-6f; };
    if (!unit(up_in_sensor)) throw_error("FloorCalibrationParams: up_in_sensor must be finite and non-zero");
    if (!unit(forward_in_sensor)) throw_error("FloorCalibrationParams: forward_in_sensor must be finite and non-zero");
    if (up_in_sensor.normalized().cross(forward_in_sensor.normalized()).norm() < 0.1f)
      throw_error("FloorCalibrationParams: forward_in_sensor is (nearly) parallel to up_in_sensor");
    if (!(max_tilt_deg > 0.0f && max_tilt_deg <= 80.0f))
      throw_error("FloorCalibrationParams: max_tilt_deg = ", max_tilt_deg, " must be in (0, 80]");
    if (!(gravity_tolerance_deg > 0.0f && gravity_tolerance_deg <= 80.0f))
      throw_error("FloorCalibrationParams: gravity_tolerance_deg = ", gravity_tolerance_deg, " must be in (0, 80]");
    if (!(min_height_m > 0.0f && min_height_m < max_height_m && std::isfinite(max_height_m)))
      throw_error("FloorCalibrationParams: min_height_m = ", min_height_m, " and max_height_m = ", max_height_m,
                  " must satisfy 0 < min < max < inf");
    if (!(min_range_m >= 0.0f && min_range_m < max_range_m && std::isfinite(max_range_m)))
      throw_error("FloorCalibrationParams: min_range_m = ", min_range_m, " and max_range_m = ", max_range_m,
                  " must satisfy 0 <= min < max < inf");
    if (!(inlier_distance_m > 0.0f && inlier_distance_m <= 1.0f))
      throw_error("FloorCalibrationParams: inlier_distance_m = ", inlier_distance_m, " must be in (0, 1]");
    if (iterations < 1 || iterations > 100000)
      throw_error("FloorCalibrationParams: iterations = ", iterations, " must be in [1, 100000]");
    if (max_samples < 16 || max_samples > 10000000)
      throw_error("FloorCalibrationParams: max_samples = ", max_samples, " must be in [16, 10^7]");
    if (!(lowest_plane_share > 0.0f && lowest_plane_share <= 1.0f))
      throw_error("FloorCalibrationParams: lowest_plane_share = ", lowest_plane_share, " must be in (0, 1]");
    if (min_inliers < 3) throw_error("FloorCalibrationParams: min_inliers = ", min_inliers, " must be >= 3");
  }
};

/// The floor plane n . p + offset = 0 in the sensor frame, with n the unit
/// normal pointing up (towards the sensor), and what it means for PFF.
struct FloorPlane {
  bool found = false;
  Eigen::Vector3f normal{0.0f, 0.0f, 1.0f};  ///< unit, sensor frame, pointing up
  float offset_m = 0.0f;      ///< the plane's offset; equals height_m, the sensor's distance above it
  float height_m = 0.0f;      ///< [m] the sensor above the floor: PFF's h_f
  float roll_deg = 0.0f;      ///< [deg] the sensor's roll relative to its nominal mounting (right side down > 0)
  float pitch_deg = 0.0f;     ///< [deg] its pitch relative to the nominal mounting (nose down > 0)
  float tilt_deg = 0.0f;      ///< [deg] angle between the normal and the nominal up
  std::uint32_t inliers = 0;  ///< points of the fit within inlier_distance_m of the plane
  std::uint32_t candidates = 0;  ///< points the fit looked at (below the sensor, within the ranges)
  float inlier_share = 0.0f;  ///< inliers / candidates
  float rms_m = 0.0f;         ///< [m] RMS distance of the inliers to the plane

  /// The levelled sensor pose for PffParams::T_base_sensor: the base's z is
  /// the floor's normal, its x the sensor's forward direction projected on
  /// the floor and turned by `yaw_rad`, its origin on the floor under the
  /// sensor (x, y = 0).
  [[nodiscard]] Pose3d T_base_sensor(const Eigen::Vector3f& forward_in_sensor, double yaw_rad = 0.0) const {
    Pose3d T = Pose3d::Identity();
    T.linear() = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                  level_rotation(normal, forward_in_sensor).cast<double>());
    T.translation() = Eigen::Vector3d(0.0, 0.0, double(height_m));
    return T;
  }

  /// Rows: the base's x, y, z axes in sensor coordinates (base_R_sensor).
  [[nodiscard]] static Eigen::Matrix3f level_rotation(const Eigen::Vector3f& up, const Eigen::Vector3f& forward) {
    const Eigen::Vector3f z = up.normalized();
    const Eigen::Vector3f x = (forward - forward.dot(z) * z).normalized();
    Eigen::Matrix3f R;
    R.row(0) = x.transpose();
    R.row(1) = z.cross(x).transpose();
    R.row(2) = z.transpose();
    return R;
  }
};

/// Plane fit from accumulated first and second moments (no stored points):
/// the normal is the covariance's eigenvector of least eigenvalue.
struct PlaneMoments {
  double n = 0.0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_outer = Eigen::Matrix3d::Zero();

  void add(const Eigen::Vector3f& p) noexcept {
    const Eigen::Vector3d q = p.cast<double>();
    n += 1.0;
    sum += q;
    sum_outer.noalias() += q * q.transpose();
  }

  /// The plane through the points' centroid, normal oriented along `up`;
  /// false when fewer than 3 points or all on a line.
  bool fit(const Eigen::Vector3f& up, Eigen::Vector3f& normal, float& offset) const {
    if (n < 3.0) return false;
    const Eigen::Vector3d mean = sum / n;
    const Eigen::Matrix3d cov = sum_outer / n - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    if (eig.info() != Eigen::Success) return false;
    // Points on a line have two near-zero eigenvalues: no unique plane.
    if (!(eig.eigenvalues()(1) > 1e-9 * std::max(1.0, eig.eigenvalues()(2)))) return false;
    Eigen::Vector3d nd = eig.eigenvectors().col(0);
    if (nd.dot(up.cast<double>()) < 0.0) nd = -nd;
    normal = nd.cast<float>();
    offset = static_cast<float>(-nd.dot(mean));
    return normal.allFinite() && std::isfinite(offset);
  }
};

/// Finds the floor in one frame: RANSAC over horizontal-ish planes below
/// the sensor, the lowest well-supported one taken, then refined by least
/// squares on its inliers. The buffers are kept, so a calibrator reused on
/// frames of the same size allocates nothing after the first.
///
///     travkit::pff::FloorCalibrator calibrator;
///     const auto floor = calibrator.fit(cloud);
///     if (floor.found) params.T_base_sensor = floor.T_base_sensor({1, 0, 0});
class FloorCalibrator {
 public:
  /// \throw travkit::Error when params.validate() does.
  explicit FloorCalibrator(const FloorCalibrationParams& params = {}) : params_((params.validate(), params)) {}

  [[nodiscard]] const FloorCalibrationParams& params() const noexcept { return params_; }

  /// Any cloud travkit reads (cloud_traits.hpp). With `gravity_in_sensor`
  /// (an accelerometer at rest, pointing up, any unit) the normal is looked
  /// for within gravity_tolerance_deg of it instead of max_tilt_deg of
  /// up_in_sensor. Non-finite points are skipped.
  /// \throw travkit::Error for a zero or non-finite gravity vector.
  template <class Cloud>
  FloorPlane fit(const Cloud& cloud, const std::optional<Eigen::Vector3f>& gravity_in_sensor = std::nullopt) {
    const Eigen::Vector3f up = prior_up(gravity_in_sensor);
    const std::size_t n = cloud_size(cloud);
    // Every k-th point, so a 1M-point frame costs what max_samples do.
    const std::size_t stride = std::max<std::size_t>(1, (n + params_.max_samples - 1) / params_.max_samples);
    samples_.clear();
    samples_.reserve(std::min<std::size_t>(n, params_.max_samples) + 1);
    for_each_point(cloud, [&](std::size_t i, float x, float y, float z) {
      if (i % stride == 0) consider(Eigen::Vector3f(x, y, z), up);
    });
    return solve(up, gravity_in_sensor.has_value());
  }

  /// A depth image (row-major, `Depth` = std::uint16_t scaled by the
  /// intrinsics' depth_scale, or float metres) in the camera's optical
  /// frame: set up_in_sensor and forward_in_sensor for it (see
  /// FloorCalibrationParams). Every k-th pixel of every k-th row is used.
  template <class Depth>
  FloorPlane fit_depth(const Depth* depth, std::size_t width, std::size_t height,
                       const sensors::PinholeIntrinsics& camera,
                       const std::optional<Eigen::Vector3f>& gravity_in_sensor = std::nullopt) {
    static_assert(std::is_same_v<Depth, std::uint16_t> || std::is_same_v<Depth, float>,
                  "FloorCalibrator::fit_depth: depth pixels are std::uint16_t or float metres");
    camera.validate();
    if (depth == nullptr) travkit::detail::throw_error("FloorCalibrator::fit_depth: depth is null");
    if (width != camera.width || height != camera.height)
      travkit::detail::throw_error("FloorCalibrator::fit_depth: image is ", width, " x ", height, " but the intrinsics are ",
                          camera.width, " x ", camera.height);
    const Eigen::Vector3f up = prior_up(gravity_in_sensor);
    const float scale = std::is_same_v<Depth, float> ? 1.0f : camera.depth_scale;
    const std::size_t pixels = width * height;
    const auto step = static_cast<std::size_t>(
        std::max(1.0, std::ceil(std::sqrt(double(pixels) / double(params_.max_samples)))));
    samples_.clear();
    samples_.reserve(pixels / (step * step) + width + height);
    for (std::size_t v = 0; v < height; v += step) {
      for (std::size_t u = 0; u < width; u += step) {
        const float z = static_cast<float>(depth[v * width + u]) * scale;
        if (!(z > 0.0f && z >= camera.range_min_m && z <= camera.range_max_m)) continue;
        const float x = z * (float(u) - camera.cx) / camera.fx;
        const float y = z * (float(v) - camera.cy) / camera.fy;
        consider(Eigen::Vector3f(x, y, z), up);
      }
    }
    return solve(up, gravity_in_sensor.has_value());
  }

 private:
  Eigen::Vector3f prior_up(const std::optional<Eigen::Vector3f>& gravity) const {
    if (!gravity) return params_.up_in_sensor.normalized();
    if (!gravity->allFinite() || !(gravity->norm() > 0.0f))
      travkit::detail::throw_error("FloorCalibrator: gravity_in_sensor must be finite and non-zero");
    return gravity->normalized();
  }

  /// Keeps a point that could be floor: finite, within the ranges and below
  /// the sensor (the floor's normal is within 80 deg of up, so its points are
  /// below the sensor's horizontal plane once past the tilt).
  void consider(const Eigen::Vector3f& p, const Eigen::Vector3f& up) {
    if (!p.allFinite()) return;
    const float r2 = p.squaredNorm();
    if (r2 < params_.min_range_m * params_.min_range_m || r2 > params_.max_range_m * params_.max_range_m) return;
    if (p.dot(up) > -params_.min_height_m) return;
    samples_.push_back(p);
  }

  static std::uint32_t support(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& normal,
                               float offset, float band) noexcept {
    std::uint32_t count = 0;
    for (const Eigen::Vector3f& p : points) count += std::abs(normal.dot(p) + offset) <= band ? 1u : 0u;
    return count;
  }

  static float score(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& normal, float offset,
                     float band) noexcept {
    const float inv_band2 = 1.0f / (band * band);
    float total = 0.0f;
    for (const Eigen::Vector3f& p : points) {
      const float d = normal.dot(p) + offset;
      total += std::max(0.0f, 1.0f - d * d * inv_band2);
    }
    return total;
  }

  struct Fit {
    Eigen::Vector3f normal;
    float offset;
    std::uint32_t support;  ///< 0: none found
  };

  /// RANSAC over `points` for the best-supported plane whose normal lies
  /// within the cone (cos_cone) around `axis` and which lies between
  /// min_height_m and max_height_m below the sensor, then least squares on
  /// its inliers.
  Fit best_plane(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& axis, float cos_cone,
                 SeededRandom& random) const {
    Fit best{axis, 0.0f, 0};
    float best_score = 0.0f;
    const auto count = static_cast<std::uint32_t>(points.size());
    if (count < params_.min_inliers) return best;
    const float band = params_.inlier_distance_m;
    // Every other hypothesis takes its second and third point from near the
    // first in the cloud's order: drivers write points by column or row, so
    // these are near in space too and far more often on one surface than
    // three points drawn from the whole frame, where a floor holding a tenth
    // of the points is drawn three times once in a thousand tries.
    const std::uint32_t window = std::max<std::uint32_t>(8, count / 32);
    const auto near = [&](std::uint32_t i) {
      const std::uint32_t step = 1 + random.below(window);
      return random.below(2) == 0 ? (i >= step ? i - step : i + step) % count : (i + step) % count;
    };
    for (std::uint32_t it = 0; it < params_.iterations; ++it) {
      const std::uint32_t ia = random.below(count);
      const bool local = (it & 1u) != 0;
      const Eigen::Vector3f& a = points[ia];
      const Eigen::Vector3f& b = points[local ? near(ia) : random.below(count)];
      const Eigen::Vector3f& c = points[local ? near(ia) : random.below(count)];
      Eigen::Vector3f normal = (b - a).cross(c - a);
      const float length = normal.norm();
      if (!(length > 1e-6f)) continue;
      normal /= length;
      if (normal.dot(axis) < 0.0f) normal = -normal;
      if (normal.dot(axis) < cos_cone) continue;
      const float offset = -normal.dot(a);
      if (!(offset >= params_.min_height_m && offset <= params_.max_height_m)) continue;
      // MSAC: each inlier scores by how close it is, so a tight plane (the
      // floor, residuals of millimetres) beats a loose slab that holds more
      // points (the slope along a flight of stairs' nosings).
      const float s = score(points, normal, offset, band);
      if (s > best_score) {
        best_score = s;
        best = {normal, offset, 1};
      }
    }
    if (best.support == 0) return {axis, 0.0f, 0};
    // Least squares on the inliers, three times: the first pass (with a
    // wider band) moves the plane off the three points' noise, the next
    // ones fit the points it then holds.
    for (int pass = 0; pass < 3; ++pass) {
      PlaneMoments moments;
      const float pass_band = pass == 0 ? 2.0f * band : band;
      for (const Eigen::Vector3f& p : points) {
        if (std::abs(best.normal.dot(p) + best.offset) <= pass_band) moments.add(p);
      }
      Eigen::Vector3f refined;
      float refined_offset = 0.0f;
      if (!moments.fit(axis, refined, refined_offset) || refined.dot(axis) < cos_cone) break;
      best.normal = refined;
      best.offset = refined_offset;
    }
    best.support = support(points, best.normal, best.offset, band);
    if (best.support < params_.min_inliers) return {axis, 0.0f, 0};
    return best;
  }

  FloorPlane solve(const Eigen::Vector3f& up, bool with_gravity) {
    FloorPlane result;
    result.candidates = static_cast<std::uint32_t>(samples_.size());
    const float cos_tilt =
        std::cos(float(deg_to_rad(double(with_gravity ? params_.gravity_tolerance_deg : params_.max_tilt_deg))));
    SeededRandom random(params_.seed);
    Fit floor = best_plane(samples_, up, cos_tilt, random);
    if (floor.support == 0) return result;

    // The lowest plane with enough support: the points clearly below the
    // plane found are searched again, for a plane nearly parallel to it,
    // while one holds lowest_plane_share of the first plane's support. A
    // table top or a bed can hold more points than the floor around it,
    // but the robot drives on what lies beneath. Searching only below a
    // refined plane cannot return that plane tilted: its own points are gone.
    const auto needed = std::max(
        params_.min_inliers, static_cast<std::uint32_t>(std::ceil(params_.lowest_plane_share * float(floor.support))));
    const float cos_parallel = std::cos(float(deg_to_rad(10.0)));
    for (int level = 0; level < 8; ++level) {
      below_.clear();
      for (const Eigen::Vector3f& p : samples_) {
        if (floor.normal.dot(p) + floor.offset < -3.0f * params_.inlier_distance_m) below_.push_back(p);
      }
      const Fit lower = best_plane(below_, floor.normal, cos_parallel, random);
      if (lower.support < needed) break;
      floor = lower;
    }

    double sum_sq = 0.0;
    std::uint32_t inliers = 0;
    for (const Eigen::Vector3f& p : samples_) {
      const float distance = floor.normal.dot(p) + floor.offset;
      if (std::abs(distance) <= params_.inlier_distance_m) {
        ++inliers;
        sum_sq += double(distance) * double(distance);
      }
    }
    if (inliers < params_.min_inliers || !(floor.offset > 0.0f)) return result;
    return describe(floor.normal, floor.offset, inliers, result.candidates, std::sqrt(sum_sq / double(inliers)),
                    params_);
  }

 public:
  /// Fills a FloorPlane's derived fields from a plane and its support.
  [[nodiscard]] static FloorPlane describe(const Eigen::Vector3f& normal, float offset, std::uint32_t inliers,
                                           std::uint32_t candidates, double rms_m,
                                           const FloorCalibrationParams& params) {
    FloorPlane plane;
    plane.found = true;
    plane.normal = normal.normalized();
    plane.offset_m = offset;
    plane.height_m = offset;
    plane.inliers = inliers;
    plane.candidates = candidates;
    plane.inlier_share = candidates > 0 ? float(inliers) / float(candidates) : 0.0f;
    plane.rms_m = static_cast<float>(rms_m);
    // Roll and pitch of the levelled base seen from the nominal one (the
    // base the sensor would have if mounted exactly as up/forward say).
    const Eigen::Matrix3f nominal = FloorPlane::level_rotation(params.up_in_sensor, params.forward_in_sensor);
    const Eigen::Vector3f up_in_nominal = nominal * plane.normal;  // the true up, in the nominal base
    plane.tilt_deg = static_cast<float>(rad_to_deg(std::acos(std::clamp(double(up_in_nominal.z()), -1.0, 1.0))));
    // For a sensor posed make_pose(.., roll r, pitch p, 0) on the nominal
    // base, the base's up in sensor coordinates is (-sin p, cos p sin r, cos p cos r).
    plane.pitch_deg = static_cast<float>(rad_to_deg(std::asin(std::clamp(-double(up_in_nominal.x()), -1.0, 1.0))));
    plane.roll_deg = static_cast<float>(rad_to_deg(std::atan2(double(up_in_nominal.y()), double(up_in_nominal.z()))));
    return plane;
  }

 private:
  FloorCalibrationParams params_;
  std::vector<Eigen::Vector3f> samples_;
  std::vector<Eigen::Vector3f> below_;
};

/// One-shot floor calibration of a cloud (see FloorCalibrator).
template <class Cloud>
[[nodiscard]] FloorPlane calibrate_floor(const Cloud& cloud, const FloorCalibrationParams& params = {},
                                         const std::optional<Eigen::Vector3f>& gravity_in_sensor = std::nullopt) {
  FloorCalibrator calibrator(params);
  return calibrator.fit(cloud, gravity_in_sensor);
}

/// PFF's parameters with the sensor pose from a found floor (height, roll
/// and pitch; heading from `yaw_rad`); unchanged when no floor was found.
[[nodiscard]] inline PffParams with_floor(PffParams params, const FloorPlane& floor,
                                          const Eigen::Vector3f& forward_in_sensor, double yaw_rad = 0.0) {
  if (floor.found) params.T_base_sensor = floor.T_base_sensor(forward_in_sensor, yaw_rad);
  return params;
}

/// Keeps the floor current over a stream of frames at a fraction of a full
/// fit's cost: each frame, the points within band_m of the last plane are
/// summed into a plane fit (one pass, no stored points, no allocation), and
/// the estimate moves towards it by `smoothing`. When the fit fails or its
/// support falls below min_support_share of what it was, a full RANSAC fit
/// (FloorCalibrator) runs again.
struct FloorTrackerParams {
  FloorCalibrationParams calibration;
  float band_m = 0.05f;            ///< [m] points this close to the last plane feed the update, > 0
  float smoothing = 0.3f;          ///< share of each frame's fit in the estimate, in (0, 1]
  float min_support_share = 0.5f;  ///< of the last full fit's inliers: below it the floor is searched again, in [0, 1]
  /// [deg] a frame's plane further than this from the estimate is not
  /// believed (a person stepping close, a ramp): the frame counts as lost.
  float max_step_deg = 5.0f;
  float max_step_m = 0.10f;        ///< [m] the same for the height
  std::uint32_t lost_frames = 3;   ///< consecutive lost frames before a full fit, >= 1

  void validate() const {
    using travkit::detail::throw_error;
    calibration.validate();
    if (!(band_m > 0.0f && band_m <= 1.0f)) throw_error("FloorTrackerParams: band_m = ", band_m, " must be in (0, 1]");
    if (!(smoothing > 0.0f && smoothing <= 1.0f))
      throw_error("FloorTrackerParams: smoothing = ", smoothing, " must be in (0, 1]");
    if (!(min_support_share >= 0.0f && min_support_share <= 1.0f))
      throw_error("FloorTrackerParams: min_support_share = ", min_support_share, " must be in [0, 1]");
    if (!(max_step_deg > 0.0f && max_step_deg <= 90.0f))
      throw_error("FloorTrackerParams: max_step_deg = ", max_step_deg, " must be in (0, 90]");
    if (!(max_step_m > 0.0f && std::isfinite(max_step_m)))
      throw_error("FloorTrackerParams: max_step_m = ", max_step_m, " must be finite and > 0");
    if (lost_frames < 1) throw_error("FloorTrackerParams: lost_frames = 0 must be >= 1");
  }
};

class FloorTracker {
 public:
  /// \throw travkit::Error when params.validate() does.
  explicit FloorTracker(const FloorTrackerParams& params = {})
      : params_((params.validate(), params)), calibrator_(params.calibration) {}

  /// Updates the estimate with one frame and returns it (found = false
  /// until a first full fit succeeds).
  template <class Cloud>
  const FloorPlane& update(const Cloud& cloud) {
    ++frames_;
    if (!plane_.found || lost_ >= params_.lost_frames) {
      refit(calibrator_.fit(cloud));
      return plane_;
    }
    const FloorCalibrationParams& c = params_.calibration;
    const float min_r2 = c.min_range_m * c.min_range_m, max_r2 = c.max_range_m * c.max_range_m;
    PlaneMoments moments;
    std::uint32_t candidates = 0;
    // The points the full fit would sample, so supports compare.
    const std::size_t n = cloud_size(cloud);
    const std::size_t stride = std::max<std::size_t>(1, (n + c.max_samples - 1) / c.max_samples);
    const Eigen::Vector3f normal = plane_.normal;
    const float offset = plane_.offset_m, band = params_.band_m;
    for_each_point(cloud, [&](std::size_t i, float x, float y, float z) {
      if (i % stride != 0) return;
      const Eigen::Vector3f p(x, y, z);
      const float r2 = p.squaredNorm();
      // NaN fails both range tests.
      if (!(r2 >= min_r2 && r2 <= max_r2)) return;
      const float distance = normal.dot(p) + offset;
      if (distance > offset - c.min_height_m) return;  // not below the sensor
      ++candidates;
      if (std::abs(distance) <= band) moments.add(p);
    });
    Eigen::Vector3f fitted;
    float fitted_offset = 0.0f;
    const bool fitted_ok = moments.fit(normal, fitted, fitted_offset);
    const float step_deg =
        fitted_ok ? float(rad_to_deg(std::acos(std::clamp(double(fitted.dot(normal)), -1.0, 1.0)))) : 180.0f;
    const auto support = static_cast<std::uint32_t>(moments.n);
    if (!fitted_ok || step_deg > params_.max_step_deg || std::abs(fitted_offset - offset) > params_.max_step_m ||
        double(support) < double(params_.min_support_share) * double(reference_support_) ||
        support < c.min_inliers) {
      ++lost_;
      if (lost_ >= params_.lost_frames) refit(calibrator_.fit(cloud));
      return plane_;
    }
    lost_ = 0;
    const float a = params_.smoothing;
    const Eigen::Vector3f blended = ((1.0f - a) * normal + a * fitted).normalized();
    const float blended_offset = (1.0f - a) * offset + a * fitted_offset;
    // The RMS of the band's points about the new plane, from the moments:
    // E[(n.p + d)^2] = n' E[p p'] n + 2 d n.E[p] + d^2.
    const Eigen::Vector3d nd = blended.cast<double>();
    const double second = nd.dot(moments.sum_outer * nd) / moments.n + 2.0 * double(blended_offset) *
                          nd.dot(moments.sum) / moments.n + double(blended_offset) * double(blended_offset);
    const double rms = std::sqrt(std::max(0.0, second));
    plane_ = FloorCalibrator::describe(blended, blended_offset, support, candidates, rms, c);
    return plane_;
  }

  [[nodiscard]] const FloorPlane& plane() const noexcept { return plane_; }
  [[nodiscard]] std::uint64_t full_fits() const noexcept { return full_fits_; }
  [[nodiscard]] std::uint64_t frames() const noexcept { return frames_; }

 private:
  void refit(const FloorPlane& fitted) {
    ++full_fits_;
    lost_ = 0;
    if (fitted.found) {
      plane_ = fitted;
      reference_support_ = fitted.inliers;
    } else {
      plane_.found = false;
    }
  }

  FloorTrackerParams params_;
  FloorCalibrator calibrator_;
  FloorPlane plane_;
  std::uint32_t reference_support_ = 0;
  std::uint32_t lost_ = 0;
  std::uint64_t frames_ = 0;
  std::uint64_t full_fits_ = 0;
};

}  // namespace travkit::pff
