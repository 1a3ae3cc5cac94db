#include "travkit/localization/models/attitude_vertical_model.hpp"

#include <catch2/catch.hpp>

#include "../ekf_test_helpers.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/localization/ekf.hpp"

using travkit::localization::models::AttitudeVerticalModel;
namespace m = travkit::localization::models;

TEST_CASE("attitude/vertical model: Jacobians match finite differences", "[localization][models]") {
  const AttitudeVerticalModel model;
  travkit_test::Gaussian gauss(8);
  for (int trial = 0; trial < 20; ++trial) {
    AttitudeVerticalModel::State x;
    for (int i = 0; i < 6; ++i) x(i) = 0.3 * gauss.normal();
    AttitudeVerticalModel::Input u;
    for (int i = 0; i < 6; ++i) u(i) = gauss.normal();
    u(5) += 9.81;
    const double dt = 0.01;
    const auto f_x = [&](const AttitudeVerticalModel::State& s) { return model.f(s, u, dt); };
    const auto f_u = [&](const AttitudeVerticalModel::Input& v) { return model.f(x, v, dt); };
    CHECK(model.J_f_x(x, u, dt).isApprox(travkit_test::numeric_jacobian(f_x, x), 1e-7));
    CHECK(model.J_f_u(x, u, dt).isApprox(travkit_test::numeric_jacobian(f_u, u), 1e-7));
  }
}

TEST_CASE("attitude/vertical model: a level IMU at rest stays put; gravity gives the vertical acceleration",
          "[localization][models]") {
  const AttitudeVerticalModel model;
  AttitudeVerticalModel::State x = AttitudeVerticalModel::State::Zero();
  AttitudeVerticalModel::Input at_rest;
  at_rest << 0.0, 0.0, 0.0, 0.0, 0.0, model.gravity;
  CHECK(model.f(x, at_rest, 0.01).isApprox(x));
  // Tilted at rest: the accelerometer reads R^T (0, 0, g) and a_z is zero.
  x(m::kAvRoll) = 0.2;
  x(m::kAvPitch) = -0.1;
  const Eigen::Matrix3d R = travkit::make_pose<double>(0, 0, 0, 0.2, -0.1, 0.7).linear();
  AttitudeVerticalModel::Input tilted;
  tilted << 0.0, 0.0, 0.0, R.transpose() * Eigen::Vector3d(0.0, 0.0, model.gravity);
  CHECK(model.vertical_acceleration(x, tilted) == Approx(0.0).margin(1e-12));
  // Rolling at 0.5 rad/s about body x from level: roll grows, pitch not.
  AttitudeVerticalModel::Input rolling = at_rest;
  rolling(0) = 0.5;
  const auto next = model.f(AttitudeVerticalModel::State::Zero(), rolling, 0.1);
  CHECK(next(m::kAvRoll) == Approx(0.05));
  CHECK(next(m::kAvPitch) == 0.0);
}

TEST_CASE("attitude/vertical EKF recovers roll, pitch, height and a gyro bias from a simulated IMU",
          "[localization][models]") {
  AttitudeVerticalModel model;
  travkit_test::Gaussian gauss(19);
  const double dt = 0.01, gyro_bias_x = 0.02, gyro_bias_y = -0.015;
  const double gyro_sigma = model.gyro_noise_density / std::sqrt(dt);
  const double accel_sigma = model.accel_noise_density / std::sqrt(dt);
  travkit::localization::Ekf<6> ekf(AttitudeVerticalModel::State::Zero(),
                                    Eigen::Matrix<double, 6, 1>(0.1, 0.1, 0.05, 0.05, 0.1, 0.1).cwiseAbs2().asDiagonal());
  const auto roll_pitch = m::make_roll_pitch_observation();
  const m::HeightObservation height;
  double worst_late = 0.0, sum_sq = 0.0;
  int late = 0;
  for (int k = 1; k <= 3000; ++k) {
    const double t = k * dt;
    // Rocking motion: roll 0.08 sin(1.3 t), pitch 0.05 sin(0.9 t), yaw still, z = 0.03 sin(0.5 t).
    const double roll = 0.08 * std::sin(1.3 * t), pitch = 0.05 * std::sin(0.9 * t);
    const double roll_rate = 0.104 * std::cos(1.3 * t), pitch_rate = 0.045 * std::cos(0.9 * t);
    const double z = 0.03 * std::sin(0.5 * t), z_acc = -0.0075 * std::sin(0.5 * t);
    const Eigen::Vector3d omega(roll_rate, std::cos(roll) * pitch_rate, -std::sin(roll) * pitch_rate);
    const Eigen::Matrix3d R = travkit::make_pose<double>(0, 0, 0, roll, pitch, 0.0).linear();
    const Eigen::Vector3d f = R.transpose() * Eigen::Vector3d(0.0, 0.0, z_acc + model.gravity);
    AttitudeVerticalModel::Input u;
    u << omega + Eigen::Vector3d(gyro_bias_x, gyro_bias_y, 0.0) + gyro_sigma * Eigen::Vector3d(gauss.normal(), gauss.normal(), gauss.normal()),
        f + accel_sigma * Eigen::Vector3d(gauss.normal(), gauss.normal(), gauss.normal());
    REQUIRE(ekf.predict(model, dt, u) == travkit::localization::EkfStatus::kOk);
    if (k % 10 == 0) {  // 10 Hz tilt from the accelerometer, 5 Hz height
      const Eigen::Vector2d z_rp(roll + 0.01 * gauss.normal(), pitch + 0.01 * gauss.normal());
      REQUIRE(ekf.update(roll_pitch, z_rp, 1e-4 * Eigen::Matrix2d::Identity()).accepted());
    }
    if (k % 20 == 0) {
      const Eigen::Matrix<double, 1, 1> z_h(z + 0.02 * gauss.normal());
      REQUIRE(ekf.update(height, z_h, Eigen::Matrix<double, 1, 1>(4e-4)).accepted());
    }
    if (t > 10.0) {
      const auto& s = ekf.state();
      worst_late = std::max({worst_late, std::abs(s(m::kAvRoll) - roll), std::abs(s(m::kAvPitch) - pitch)});
      sum_sq += 0.5 * ((s(m::kAvRoll) - roll) * (s(m::kAvRoll) - roll) + (s(m::kAvPitch) - pitch) * (s(m::kAvPitch) - pitch));
      ++late;
    }
  }
  CHECK(std::sqrt(sum_sq / late) < 0.005);  // rad RMS, half the fixes' sigma
  CHECK(worst_late < 0.02);
  CHECK(ekf.state()(m::kAvGyroBiasX) == Approx(gyro_bias_x).margin(0.005));
  CHECK(ekf.state()(m::kAvGyroBiasY) == Approx(gyro_bias_y).margin(0.005));
  CHECK(ekf.state()(m::kAvZ) == Approx(0.03 * std::sin(30.0 * 0.5)).margin(0.03));
  const auto e = m::attitude_height_estimate(30.0, ekf.state(), ekf.covariance());
  CHECK(e.z == ekf.state()(m::kAvZ));
  CHECK(e.covariance(1, 2) == ekf.covariance()(m::kAvRoll, m::kAvPitch));
  CHECK(e.covariance(0, 0) == ekf.covariance()(m::kAvZ, m::kAvZ));
}
