#pragma once
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/sensors/spherical.hpp"

namespace travkit::sensors {

/// Paper 004's scanner: a 1D LiDAR (LiDAR-Lite v3) on two stepper motors
/// (0.9 deg full steps, A4988 micro-stepping). For every azimuth column the
/// elevation motor steps through its sweep, one reading per step, then
/// returns, and the azimuth motor steps once. Reading (a, e) points at
///   phi   = azimuth_start_deg   + a * azimuth_span_deg / azimuth_steps,
///   theta = elevation_start_deg - e * elevation_span_deg / elevation_steps,
/// theta from +z (Eq. 1), so elevation steps raise the beam. The defaults
/// sweep theta from 120 deg (30 deg below the horizon, the floor from about
/// 1.7 x the mount height on) up to 75 deg, and phi over the front half.
struct StepperLidarParams {
  /// Most readings per sweep on either axis: a full turn in 0.0055 deg
  /// steps, finer than any stepper resolves. More is a corrupt configuration
  /// (a tiny full_step_deg would otherwise let any count pass the microstep
  /// check), and StepperSliceMapper tabulates a sine and a cosine per step.
  static constexpr std::uint32_t kMaxSteps = 65536;

  float full_step_deg = 0.9f;           ///< [deg] motor full step, in (0, 90]
  std::uint32_t microstepping = 16;     ///< microsteps per full step: 1, 2, 4, 8 or 16
  std::uint32_t azimuth_steps = 800;    ///< readings per azimuth sweep, in [1, kMaxSteps]
  std::uint32_t elevation_steps = 400;  ///< readings per elevation sweep, in [1, kMaxSteps]
  float azimuth_span_deg = 180.f;       ///< [deg] in (0, 360]
  float elevation_span_deg = 45.f;      ///< [deg] in (0, 180]
  float azimuth_start_deg = -90.f;      ///< [deg] phi of column 0, finite; -90 centres 180 deg on +x
  float elevation_start_deg = 120.f;    ///< [deg] theta from +z of step 0, in [elevation_span_deg, 180]
  float range_min_m = 0.05f;            ///< [m] LiDAR-Lite v3 minimum, in [0, range_max_m)
  float range_max_m = 40.f;             ///< [m] LiDAR-Lite v3 maximum, finite
  float reading_time_s = 0.002f;        ///< [s] one distance reading (the LiDAR-Lite's 500 Hz), > 0
  float step_settle_s = 0.0011875f;     ///< [s] per reading for stepping and settling, >= 0

  /// \throw travkit::Error naming the first field out of range.
  void validate() const {
    using travkit::detail::throw_error;
    if (!(full_step_deg > 0.f && full_step_deg <= 90.f))
      throw_error("StepperLidarParams: full_step_deg = ", full_step_deg, " must be in (0, 90]");
    if (microstepping == 0 || microstepping > 16 || (microstepping & (microstepping - 1)) != 0)
      throw_error("StepperLidarParams: microstepping = ", microstepping, " must be one of 1, 2, 4, 8, 16");
    if (!(azimuth_span_deg > 0.f && azimuth_span_deg <= 360.f))
      throw_error("StepperLidarParams: azimuth_span_deg = ", azimuth_span_deg, " must be in (0, 360]");
    if (!(elevation_span_deg > 0.f && elevation_span_deg <= 180.f))
      throw_error("StepperLidarParams: elevation_span_deg = ", elevation_span_deg, " must be in (0, 180]");
    check_whole_microsteps("azimuth_steps", azimuth_steps, azimuth_span_deg);
    check_whole_microsteps("elevation_steps", elevation_steps, elevation_span_deg);
    if (!std::isfinite(azimuth_start_deg))
      throw_error("StepperLidarParams: azimuth_start_deg = ", azimuth_start_deg, " must be finite");
    if (!(elevation_start_deg >= elevation_span_deg && elevation_start_deg <= 180.f))
      throw_error("StepperLidarParams: elevation_start_deg = ", elevation_start_deg,
                  " must be in [elevation_span_deg = ", elevation_span_deg, ", 180]");
    if (!(range_min_m >= 0.f && range_min_m < range_max_m))
      throw_error("StepperLidarParams: range_min_m = ", range_min_m, " must be in [0, range_max_m = ", range_max_m,
                  ")");
    if (!std::isfinite(range_max_m)) throw_error("StepperLidarParams: range_max_m = ", range_max_m, " must be finite");
    if (!(reading_time_s > 0.f && std::isfinite(reading_time_s)))
      throw_error("StepperLidarParams: reading_time_s = ", reading_time_s, " must be finite and > 0");
    if (!(step_settle_s >= 0.f && std::isfinite(step_settle_s)))
      throw_error("StepperLidarParams: step_settle_s = ", step_settle_s, " must be finite and >= 0");
  }

  /// [deg] motor angle of one microstep (0.05625 at 0.9 deg / 16).
  [[nodiscard]] double microstep_deg() const noexcept { return double(full_step_deg) / double(microstepping); }

 private:
  // A motor can only stop on microsteps: a reading every fractional microstep
  // would drift, so span / steps must be a whole number of them.
  void check_whole_microsteps(const char* field, std::uint32_t steps, float span_deg) const {
    if (steps > kMaxSteps)
      travkit::detail::throw_error("StepperLidarParams: ", field, " = ", steps, " must be <= kMaxSteps = ", kMaxSteps);
    const double per_reading = steps == 0 ? 0.0 : double(span_deg) / double(steps) / microstep_deg();
    if (!(std::round(per_reading) >= 1.0 && std::abs(per_reading - std::round(per_reading)) < 1e-6))
      travkit::detail::throw_error("StepperLidarParams: ", field, " = ", steps, " must be >= 1 and make span / steps",
                                   " a whole number of microsteps of ", microstep_deg(), " deg");
  }
};

/// One reading as the microcontroller sends it.
struct StepperReading {
  std::uint32_t azimuth_step = 0;    ///< column, in [0, azimuth_steps)
  std::uint32_t elevation_step = 0;  ///< row, in [0, elevation_steps)
  float range_m = 0.f;               ///< [m]
};

/// Beam angles of Eq. 1 [rad].
struct StepperAngles {
  float theta_rad;  ///< from +z
  float phi_rad;    ///< azimuth, counter-clockwise from +x
};

/// The scanner with validated params and the per-step increments cached.
class StepperLidar {
 public:
  /// \throw travkit::Error when the params fail validate().
  explicit StepperLidar(const StepperLidarParams& params) : params_(params) {
    params.validate();
    azimuth_increment_rad_ = deg_to_rad(double(params.azimuth_span_deg) / params.azimuth_steps);
    elevation_increment_rad_ = deg_to_rad(double(params.elevation_span_deg) / params.elevation_steps);
  }

  [[nodiscard]] const StepperLidarParams& params() const noexcept { return params_; }

  /// Angles of a step pair; steps beyond the sweep extrapolate the same lines.
  [[nodiscard]] StepperAngles angles(std::uint32_t azimuth_step, std::uint32_t elevation_step) const noexcept {
    const double theta = deg_to_rad(double(params_.elevation_start_deg)) - elevation_step * elevation_increment_rad_;
    const double phi = deg_to_rad(double(params_.azimuth_start_deg)) + azimuth_step * azimuth_increment_rad_;
    return {static_cast<float>(theta), static_cast<float>(phi)};
  }

  /// Index of a reading in acquisition order (elevation runs fastest).
  [[nodiscard]] std::uint64_t reading_index(std::uint32_t azimuth_step, std::uint32_t elevation_step) const noexcept {
    return std::uint64_t(azimuth_step) * params_.elevation_steps + elevation_step;
  }

  /// The reading in the scanner frame by Eq. 1 [m]. NaN for steps outside the
  /// sweep and for ranges that are non-finite or outside [range_min, range_max].
  [[nodiscard]] Eigen::Vector3f to_cartesian(const StepperReading& reading) const noexcept {
    const bool valid = reading.azimuth_step < params_.azimuth_steps &&
                       reading.elevation_step < params_.elevation_steps && reading.range_m >= params_.range_min_m &&
                       reading.range_m <= params_.range_max_m;
    if (!valid) return Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
    const StepperAngles a = angles(reading.azimuth_step, reading.elevation_step);
    return to_cartesian_polar(reading.range_m, a.theta_rad, a.phi_rad);
  }

 private:
  StepperLidarParams params_;
  double azimuth_increment_rad_ = 0.0;
  double elevation_increment_rad_ = 0.0;
};

/// What a scan costs and gives. Paper 004 found scan time linear in the
/// step counts (Fig. 2a); the model is
///   scan_time_s = azimuth_steps x elevation_steps x (reading_time_s + step_settle_s),
/// with the elevation motor's return folded into step_settle_s. The paper
/// reports one time, 17 min for 800 x 400 = 320,000 readings, so only the
/// sum is fitted: 1020 s / 320,000 = 3.1875 ms a reading, of which the
/// LiDAR-Lite v3 takes 2 ms (500 Hz) and stepping and settling 1.1875 ms.
struct ScanPlan {
  std::uint64_t readings = 0;             ///< azimuth_steps x elevation_steps
  double scan_time_s = 0.0;               ///< [s]
  double azimuth_resolution_deg = 0.0;    ///< [deg] between columns, azimuth_span / azimuth_steps
  double elevation_resolution_deg = 0.0;  ///< [deg] between rows, elevation_span / elevation_steps
};

/// \throw travkit::Error when the params fail validate().
[[nodiscard]] inline ScanPlan plan_scan(const StepperLidarParams& params) {
  params.validate();
  ScanPlan plan;
  plan.readings = std::uint64_t(params.azimuth_steps) * params.elevation_steps;
  plan.scan_time_s = double(plan.readings) * (double(params.reading_time_s) + double(params.step_settle_s));
  plan.azimuth_resolution_deg = double(params.azimuth_span_deg) / params.azimuth_steps;
  plan.elevation_resolution_deg = double(params.elevation_span_deg) / params.elevation_steps;
  return plan;
}

}  // namespace travkit::sensors
