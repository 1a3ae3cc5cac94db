#include "travkit/localization/models/uav_observation.hpp"

#include <catch2/catch.hpp>

#include "../ekf_test_helpers.hpp"
#include "travkit/localization/ekf.hpp"

using travkit::localization::models::UavVelocityObservation;
namespace m = travkit::localization::models;

TEST_CASE("UAV observation of paper 003 eq. 10: values, both rotation senses, Jacobians", "[localization][models][uav]") {
  travkit_test::Gaussian gauss(11);
  for (bool printed : {false, true}) {
    UavVelocityObservation model;
    model.printed_rotation = printed;
    for (int trial = 0; trial < 10; ++trial) {
      m::UavModel::State x;
      for (int i = 0; i < 10; ++i) x(i) = gauss.normal();
      x(m::kUavYaw) = 3.0 * gauss.normal();
      const auto numeric =
          travkit_test::numeric_jacobian([&](const m::UavModel::State& s) { return model.h(s); }, x);
      CHECK(model.J_h_x(x).isApprox(numeric, 1e-7));
    }
  }
  m::UavModel::State x = m::UavModel::State::Zero();
  x(m::kUavVx) = 2.0;  // flying along world +x
  x(m::kUavVz) = 0.3;
  x(m::kUavRoll) = 0.05;
  x(m::kUavPitch) = -0.02;
  x(m::kUavYaw) = 0.5 * travkit::kPi<double>;  // facing world +y
  x(m::kUavYawRate) = 0.1;
  UavVelocityObservation rep103;
  const auto z = rep103.h(x);
  CHECK(z(0) == Approx(0.0).margin(1e-12));  // +x of the world is the drone's right, -y
  CHECK(z(1) == Approx(-2.0));
  CHECK(z(2) == 0.3);
  CHECK(z(3) == 0.05);
  CHECK(z(4) == -0.02);
  CHECK(z(5) == 0.1);
  // Eq. 10 as printed, (vx cos psi - vy sin psi, vx sin psi + vy cos psi).
  UavVelocityObservation printed;
  printed.printed_rotation = true;
  CHECK(printed.h(x)(1) == Approx(2.0));
  // ... which is the REP-103 observation with psi clockwise.
  m::UavModel::State mirrored = x;
  mirrored(m::kUavYaw) = -x(m::kUavYaw);
  CHECK(printed.h(mirrored).isApprox(rep103.h(x)));
}

TEST_CASE("UAV EKF tracks a simulated flight from eq. 10 and pose fixes", "[localization][models][uav]") {
  const m::UavModel model;
  const UavVelocityObservation odometry;
  const auto pose_fix = m::make_uav_pose_observation();
  travkit_test::Gaussian gauss(42);
  m::UavModel::State truth = m::UavModel::State::Zero();
  truth(m::kUavZ) = 1.0;
  travkit::localization::Ekf<10> ekf(truth, 0.01 * m::UavModel::Matrix::Identity());
  Eigen::Matrix<double, 6, 1> sigma_odometry;
  sigma_odometry << 0.05, 0.05, 0.05, 0.01, 0.01, 0.02;
  const Eigen::Matrix<double, 6, 6> R_odometry = sigma_odometry.cwiseAbs2().asDiagonal();
  Eigen::Matrix<double, 6, 1> sigma_pose;
  sigma_pose << 0.05, 0.05, 0.05, 0.02, 0.02, 0.02;
  const Eigen::Matrix<double, 6, 6> R_pose = sigma_pose.cwiseAbs2().asDiagonal();
  const double dt = 0.02;
  double worst = 0.0;
  for (int k = 0; k < 1500; ++k) {
    const double t = k * dt;
    const Eigen::Vector4d u(0.05 * std::sin(0.5 * t), 0.08 * std::cos(0.3 * t), 0.2 * std::sin(0.7 * t), 0.3);
    truth = model.f(truth, u, dt);
    model.normalize(truth);
    REQUIRE(ekf.predict(model, dt, u) == travkit::localization::EkfStatus::kOk);
    Eigen::Matrix<double, 6, 1> noise;
    for (int i = 0; i < 6; ++i) noise(i) = sigma_odometry(i) * gauss.normal();
    REQUIRE(ekf.update(odometry, odometry.h(truth) + noise, R_odometry).accepted());
    if (k % 15 == 0) {  // PTAM at about 3 Hz
      for (int i = 0; i < 6; ++i) noise(i) = sigma_pose(i) * gauss.normal();
      REQUIRE(ekf.update(pose_fix, pose_fix.h(truth) + noise, R_pose).accepted());
    }
    worst = std::max(worst, (ekf.state().head<3>() - truth.head<3>()).norm());
  }
  CHECK(worst < 0.2);
  CHECK(std::abs(travkit::angle_difference(ekf.state()(m::kUavYaw), truth(m::kUavYaw))) < 0.05);
}
