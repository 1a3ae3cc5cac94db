#pragma once
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"

namespace travkit::pff {

/// What a beam with nothing in its angle bin reports (REP-117 allows both
/// +inf and NaN; some 2D SLAM packages want a finite value instead).
enum class NoReturn {
  kInfinity,          ///< +inf: "nothing within range_max" (REP-117)
  kRangeMaxPlusOne,   ///< range_max_m + 1 m: finite, still above range_max so never an obstacle
  kNaN,               ///< NaN: "no valid measurement"
};

/// Where the virtual wall of a hole bin goes when no floor was seen before
/// the hole in that bin (the sensor cannot see the floor in front of it).
enum class StairWallPolicy {
  kAtFloorCrossing,  ///< where the rays to the hole points first cross the floor plane z = 0 (may lie past the edge)
  kFixedDistance,    ///< at fixed_wall_distance_m, "directly in front of the robot" (paper 000)
};

/// Parameters of the Point-cloud Fast Filter (paper 000, Sec. III). Heights
/// are in the base frame (z = 0 on the floor); horizontal distances and
/// angles are measured in the base frame around its z axis, which is also
/// the frame of the output scan.
struct PffParams {
  // Vertical filter (Fig. 3a).
  float robot_height_m = 0.40f;          ///< h_r [m]: points above it cannot touch the robot
  Pose3d T_base_sensor = make_pose(0.0, 0.0, 0.40);  ///< sensor pose; its z is the paper's h_f [m]
  float floor_tolerance_m = 0.03f;       ///< [m] points with -hole_depth_m <= z <= this are floor
  float min_obstacle_height_m = 0.05f;   ///< [m] ground clearance: lower points are not obstacles
  float hole_depth_m = 0.08f;            ///< [m] points deeper than this below the floor are holes

  // Horizontal filter (Fig. 3b) and angle bins (Fig. 5).
  float fov_deg = 360.0f;                ///< theta [deg] in (0, 360], centred on +x of the base
  float resolution_deg = 0.4f;           ///< R [deg] width of one angle bin, > 0
  float range_min_m = 0.05f;             ///< [m] horizontal distance, >= kMinRangeM: nearer points are dropped
  float range_max_m = 30.0f;             ///< [m] horizontal distance: points at or beyond it are dropped (core/range_reading.hpp)

  // Stairs and holes (Fig. 4).
  bool detect_holes = true;              ///< false skips the virtual-wall stage entirely
  /// Hole points a bin needs before it gets a wall (noise vote). 2 lets a
  /// hole seen by one VLP-16 ring close a 0.4 deg bin (two 0.2 deg columns);
  /// a single stray return never does.
  std::uint32_t min_hole_points = 2;
  /// [deg] ground that falls away this steeply is still ground: a hole
  /// point must lie deeper than hole_depth_m + d tan(ground_slope_deg) at
  /// horizontal distance d. Covers ramps and uneven yards up to this slope
  /// and the far rings of a LiDAR, which meet slightly uneven ground centimetres
  /// lower than the near ones; a step of a staircase (17 cm) at 1 m still
  /// counts. In [0, 45).
  float ground_slope_deg = 5.0f;
  /// [m] without a floor return before the hole in a bin (the floor there is
  /// nearer than the lowest ray reaches, or hidden), the depth is the only
  /// evidence, and a height error or a slope puts real ground 10-15 cm
  /// below the assumed floor exactly there: such a bin gets a wall only when
  /// its hole points lie deeper than this. A stairwell in front (steps
  /// below 0.2 m) still does. >= hole_depth_m.
  float blind_hole_depth_m = 0.20f;
  /// A ray that crosses the floor plane nearer than any floor return of the
  /// frame crossed it where the sensor sees no floor (inside its minimum
  /// range, under its mount): its missing floor is no evidence, and what it
  /// returned may be a reflection in a polished floor. true: such points do
  /// not vote; false: they do, as in the paper.
  bool skip_blind_zone_rays = true;
  /// Without floor seen before the hole, the paper puts the wall "directly
  /// in front of the robot": the safe default, since the floor crossing may
  /// lie past the real edge when the floor is hidden.
  StairWallPolicy wall_policy = StairWallPolicy::kFixedDistance;
  float fixed_wall_distance_m = 0.5f;    ///< [m] wall distance for StairWallPolicy::kFixedDistance

  // Output.
  NoReturn no_return = NoReturn::kInfinity;
  std::string intensity_field;           ///< PointCloud2View field copied into intensities ("" = none)

  /// Builds the parameters for a sensor looking along +x of the base at
  /// `height_m` above the floor, the paper's h_f.
  static PffParams with_sensor_height(float height_m) {
    PffParams p;
    p.T_base_sensor = make_pose(0.0, 0.0, double(height_m));
    return p;
  }

  [[nodiscard]] float sensor_height_m() const noexcept { return static_cast<float>(T_base_sensor.translation().z()); }

  /// The checks validate() makes of T_base_sensor alone, for a pose that
  /// changes while a filter runs (Filter::set_T_base_sensor).
  /// \throw travkit::Error for a non-finite entry or a rotation that is not orthonormal.
  static void validate_sensor_pose(const Pose3d& T_base_sensor) {
    if (!T_base_sensor.matrix().allFinite())
      detail::throw_error("PffParams: T_base_sensor has a non-finite entry");
    if (!T_base_sensor.linear().isUnitary(1e-3))
      detail::throw_error("PffParams: T_base_sensor's rotation is not orthonormal");
  }

  /// \throw travkit::Error naming the first field out of its range.
  void validate() const {
    using detail::throw_error;
    const auto finite = [](float v) { return std::isfinite(v); };
    if (!(robot_height_m > 0.0f) || !finite(robot_height_m))
      throw_error("PffParams: robot_height_m = ", robot_height_m, " must be finite and > 0");
    validate_sensor_pose(T_base_sensor);
    if (!(floor_tolerance_m >= 0.0f) || !finite(floor_tolerance_m))
      throw_error("PffParams: floor_tolerance_m = ", floor_tolerance_m, " must be finite and >= 0");
    if (!(min_obstacle_height_m >= floor_tolerance_m && min_obstacle_height_m <= robot_height_m))
      throw_error("PffParams: min_obstacle_height_m = ", min_obstacle_height_m, " must be in [floor_tolerance_m = ",
                  floor_tolerance_m, ", robot_height_m = ", robot_height_m, "]");
    if (!(hole_depth_m >= floor_tolerance_m) || !finite(hole_depth_m))
      throw_error("PffParams: hole_depth_m = ", hole_depth_m, " must be finite and >= floor_tolerance_m = ",
                  floor_tolerance_m);
    if (!(fov_deg > 0.0f && fov_deg <= 360.0f))
      throw_error("PffParams: fov_deg = ", fov_deg, " must be in (0, 360]");
    if (!(resolution_deg > 0.0f && resolution_deg <= fov_deg))
      throw_error("PffParams: resolution_deg = ", resolution_deg, " must be in (0, fov_deg = ", fov_deg, "]");
    // Both limits: a tiny fov with an equally tiny R has one bin, but narrower than
    // the fast angle's error, and bin positions (angle / R) overflow an int.
    if (double(fov_deg) / double(resolution_deg) > double(kMaxBins) - 1.0 ||
        double(resolution_deg) < 360.0 / double(kMaxBins - 1))
      throw_error("PffParams: resolution_deg = ", resolution_deg, " gives more than ", kMaxBins,
                  " bins; it must be >= ", 360.0 / double(kMaxBins - 1));
    // The filters compare squared distances: a minimum below ~1e-19 m would
    // square to 0 in float and let a point straight above the sensor through
    // with range 0, so the floor is a practical one, far below any sensor's.
    if (!(range_min_m >= kMinRangeM && range_min_m < range_max_m) || !finite(range_max_m))
      throw_error("PffParams: range_min_m = ", range_min_m, " and range_max_m = ", range_max_m,
                  " must satisfy ", kMinRangeM, " <= range_min_m < range_max_m < inf");
    if (!(ground_slope_deg >= 0.0f && ground_slope_deg < 45.0f))
      throw_error("PffParams: ground_slope_deg = ", ground_slope_deg, " must be in [0, 45)");
    if (!(blind_hole_depth_m >= hole_depth_m) || !finite(blind_hole_depth_m))
      throw_error("PffParams: blind_hole_depth_m = ", blind_hole_depth_m, " must be finite and >= hole_depth_m = ",
                  hole_depth_m);
    if (detect_holes && min_hole_points == 0)
      throw_error("PffParams: min_hole_points = 0 must be >= 1");
    if (wall_policy == StairWallPolicy::kFixedDistance &&
        !(fixed_wall_distance_m >= range_min_m && fixed_wall_distance_m < range_max_m))
      throw_error("PffParams: fixed_wall_distance_m = ", fixed_wall_distance_m,
                  " must be in [range_min_m, range_max_m): a wall at range_max would read as no return");
  }

  /// Result of validate_against_sensor.
  enum class SensorCheck { kOk, kFinerThanSensor };

  /// The paper requires R not to be finer than the sensor's own angular
  /// resolution (bins would then be empty between the sensor's rays). This is
  /// a warning, not an error: the scan is still correct, only sparser.
  [[nodiscard]] SensorCheck validate_against_sensor(float sensor_resolution_deg) const noexcept {
    return resolution_deg < sensor_resolution_deg ? SensorCheck::kFinerThanSensor : SensorCheck::kOk;
  }

  /// Upper bound on theta / resolution_deg (AngleBins::kMaxBins, 2^18): a
  /// typo (1e-9 deg) cannot ask for gigabytes of bins, and every bin stays
  /// wider than the fast angle's error margin.
  static constexpr std::uint32_t kMaxBins = 1u << 18;
  /// [m] smallest range_min_m: 0.1 mm, whose square is still a normal float.
  static constexpr float kMinRangeM = 1e-4f;
};

}  // namespace travkit::pff
