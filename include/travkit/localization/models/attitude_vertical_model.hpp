#pragma once
// The attitude and vertical channel of the AMCL-EKF hybrid (paper 002,
// Sec. 3): roll, pitch and height of a ground robot from its IMU, the part
// of the 6-DOF pose a 2D localiser cannot see.
#include <cmath>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/localization/attitude_height_estimate.hpp"
#include "travkit/localization/models/component_measurement.hpp"

namespace travkit::localization::models {

/// Index of each component of the attitude/vertical state.
enum AttitudeVerticalIndex : int { kAvRoll, kAvPitch, kAvGyroBiasX, kAvGyroBiasY, kAvZ, kAvVz };

/// State (roll, pitch [rad], gyro biases about x and y [rad/s], z [m],
/// vz [m/s]); input one IMU sample (gyro wx, wy, wz [rad/s], specific force
/// fx, fy, fz [m/s^2], body frame, REP-103/145: a level IMU at rest reads
/// f = (0, 0, +g)). Roll and pitch integrate the bias-corrected rates through
/// the Z-Y-X Euler kinematics; z and vz integrate the vertical acceleration
/// a_z = (R f)_z - g, which needs no yaw. Yaw is left to the planar localiser.
/// The noise is the IMU's white noise (densities) mapped through df/du plus
/// a random walk of the biases. Roll/pitch fixes (accelerometer tilt, the
/// IMU's own fusion) and height fixes (barometer, floor contact) correct it.
struct AttitudeVerticalModel {
  static constexpr int kStateDim = 6;
  using State = Eigen::Matrix<double, 6, 1>;
  using Input = Eigen::Matrix<double, 6, 1>;
  using Matrix = Eigen::Matrix<double, 6, 6>;

  double gravity = 9.81;                 ///< [m/s^2]
  double gyro_noise_density = 2e-3;      ///< [rad/s/sqrt(Hz)] white gyro noise, >= 0
  double accel_noise_density = 2e-2;     ///< [m/s^2/sqrt(Hz)] white accelerometer noise, >= 0
  double gyro_bias_random_walk = 1e-4;   ///< [rad/s/sqrt(s)] drift of the gyro biases, >= 0

  /// \throw travkit::Error naming the first negative or non-finite field.
  void validate() const {
    const auto check = [](double v, const char* name) {
      if (!(v >= 0.0) || !std::isfinite(v))
        travkit::detail::throw_error("AttitudeVerticalModel: ", name, " = ", v, " must be finite and >= 0");
    };
    check(gravity, "gravity");
    check(gyro_noise_density, "gyro_noise_density");
    check(accel_noise_density, "accel_noise_density");
    check(gyro_bias_random_walk, "gyro_bias_random_walk");
  }

  /// The vertical acceleration [m/s^2] in the map frame.
  [[nodiscard]] double vertical_acceleration(const State& x, const Input& u) const {
    const double sr = std::sin(x(kAvRoll)), cr = std::cos(x(kAvRoll));
    const double sp = std::sin(x(kAvPitch)), cp = std::cos(x(kAvPitch));
    return -sp * u(3) + cp * sr * u(4) + cp * cr * u(5) - gravity;
  }

  [[nodiscard]] State f(const State& x, const Input& u, double dt) const {
    const double sr = std::sin(x(kAvRoll)), cr = std::cos(x(kAvRoll)), tp = std::tan(x(kAvPitch));
    const double p = u(0) - x(kAvGyroBiasX), q = u(1) - x(kAvGyroBiasY), r = u(2);
    const double a_z = vertical_acceleration(x, u);
    State next = x;
    next(kAvRoll) += dt * (p + sr * tp * q + cr * tp * r);
    next(kAvPitch) += dt * (cr * q - sr * r);
    next(kAvZ) += dt * x(kAvVz) + 0.5 * dt * dt * a_z;
    next(kAvVz) += dt * a_z;
    return next;
  }

  [[nodiscard]] Matrix J_f_x(const State& x, const Input& u, double dt) const {
    const double sr = std::sin(x(kAvRoll)), cr = std::cos(x(kAvRoll));
    const double sp = std::sin(x(kAvPitch)), cp = std::cos(x(kAvPitch)), tp = sp / cp;
    const double q = u(1) - x(kAvGyroBiasY), r = u(2);
    const double daz_droll = cp * cr * u(4) - cp * sr * u(5);
    const double daz_dpitch = -cp * u(3) - sp * sr * u(4) - sp * cr * u(5);
    Matrix F = Matrix::Identity();
    F(kAvRoll, kAvRoll) += dt * (cr * tp * q - sr * tp * r);
    F(kAvRoll, kAvPitch) = dt * (sr * q + cr * r) / (cp * cp);
    F(kAvRoll, kAvGyroBiasX) = -dt;
    F(kAvRoll, kAvGyroBiasY) = -dt * sr * tp;
    F(kAvPitch, kAvRoll) = dt * (-sr * q - cr * r);
    F(kAvPitch, kAvGyroBiasY) = -dt * cr;
    F(kAvZ, kAvRoll) = 0.5 * dt * dt * daz_droll;
    F(kAvZ, kAvPitch) = 0.5 * dt * dt * daz_dpitch;
    F(kAvZ, kAvVz) = dt;
    F(kAvVz, kAvRoll) = dt * daz_droll;
    F(kAvVz, kAvPitch) = dt * daz_dpitch;
    return F;
  }

  /// df/du, the map of IMU noise into the state.
  [[nodiscard]] Eigen::Matrix<double, 6, 6> J_f_u(const State& x, const Input&, double dt) const {
    const double sr = std::sin(x(kAvRoll)), cr = std::cos(x(kAvRoll));
    const double sp = std::sin(x(kAvPitch)), cp = std::cos(x(kAvPitch)), tp = sp / cp;
    Eigen::Matrix<double, 6, 6> G = Eigen::Matrix<double, 6, 6>::Zero();
    G(kAvRoll, 0) = dt;
    G(kAvRoll, 1) = dt * sr * tp;
    G(kAvRoll, 2) = dt * cr * tp;
    G(kAvPitch, 1) = dt * cr;
    G(kAvPitch, 2) = -dt * sr;
    const Eigen::Vector3d daz_df(-sp, cp * sr, cp * cr);
    G.block<1, 3>(kAvZ, 3) = 0.5 * dt * dt * daz_df.transpose();
    G.block<1, 3>(kAvVz, 3) = dt * daz_df.transpose();
    return G;
  }

  [[nodiscard]] Matrix Q(const State& x, const Input& u, double dt) const {
    if (!(dt > 0.0)) return Matrix::Zero();
    // A sample averaged over dt has variance density^2 / dt.
    Eigen::Matrix<double, 6, 1> variances;
    variances.head<3>().setConstant(gyro_noise_density * gyro_noise_density / dt);
    variances.tail<3>().setConstant(accel_noise_density * accel_noise_density / dt);
    const Eigen::Matrix<double, 6, 6> G = J_f_u(x, u, dt);
    Matrix q = G * variances.asDiagonal() * G.transpose();
    q(kAvGyroBiasX, kAvGyroBiasX) += gyro_bias_random_walk * gyro_bias_random_walk * dt;
    q(kAvGyroBiasY, kAvGyroBiasY) += gyro_bias_random_walk * gyro_bias_random_walk * dt;
    return q;
  }

  void normalize(State& x) const {
    x(kAvRoll) = wrap_to_pi(x(kAvRoll));
    x(kAvPitch) = wrap_to_pi(x(kAvPitch));
  }
};

/// A roll/pitch fix (roll, pitch [rad]) for the attitude/vertical state.
using RollPitchObservation = ComponentMeasurement<6, kAvRoll, kAvPitch>;
/// A height fix (z [m]) for the attitude/vertical state.
using HeightObservation = ComponentMeasurement<6, kAvZ>;

[[nodiscard]] inline RollPitchObservation make_roll_pitch_observation() {
  RollPitchObservation model;
  model.is_angle = {true, true};
  return model;
}

/// The filter's z, roll and pitch with their covariance, for HybridPose.
[[nodiscard]] inline AttitudeHeightEstimate attitude_height_estimate(double stamp,
                                                                     const AttitudeVerticalModel::State& x,
                                                                     const AttitudeVerticalModel::Matrix& P) {
  AttitudeHeightEstimate e;
  e.stamp = stamp;
  e.z = x(kAvZ);
  e.roll = x(kAvRoll);
  e.pitch = x(kAvPitch);
  constexpr int kIndex[3] = {kAvZ, kAvRoll, kAvPitch};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) e.covariance(i, j) = P(kIndex[i], kIndex[j]);
  }
  return e;
}

}  // namespace travkit::localization::models
