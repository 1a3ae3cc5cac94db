// EKF predict + update for a 15-state model with a 6-D measurement (issue 7
// target: < 5 us), beside a 3-state unicycle baseline.
#include <benchmark/benchmark.h>

#include <cmath>

#include "travkit/localization/ekf.hpp"
#include "travkit/localization/models/component_measurement.hpp"
#include "travkit/localization/models/range_bearing_measurement.hpp"
#include "travkit/localization/models/unicycle_model.hpp"

namespace {

/// A 15-state inertial-style model: position, roll/pitch/yaw, velocity,
/// body rates and acceleration, with nonlinear attitude kinematics.
struct FifteenStateModel {
  static constexpr int kStateDim = 15;
  using State = Eigen::Matrix<double, 15, 1>;
  using Matrix = Eigen::Matrix<double, 15, 15>;
  using Input = travkit::localization::NoInput;

  [[nodiscard]] State f(const State& x, const Input&, double dt) const {
    State n = x;
    n.segment<3>(0) += dt * x.segment<3>(6) + 0.5 * dt * dt * x.segment<3>(12);
    const double sr = std::sin(x(3)), cr = std::cos(x(3)), tp = std::tan(x(4)), cp = std::cos(x(4));
    const double p = x(9), q = x(10), r = x(11);
    n(3) += dt * (p + sr * tp * q + cr * tp * r);
    n(4) += dt * (cr * q - sr * r);
    n(5) += dt * (sr * q + cr * r) / cp;
    n.segment<3>(6) += dt * x.segment<3>(12);
    return n;
  }
  [[nodiscard]] Matrix J_f_x(const State& x, const Input&, double dt) const {
    Matrix F = Matrix::Identity();
    F.block<3, 3>(0, 6).diagonal().setConstant(dt);
    F.block<3, 3>(0, 12).diagonal().setConstant(0.5 * dt * dt);
    F.block<3, 3>(6, 12).diagonal().setConstant(dt);
    const double sr = std::sin(x(3)), cr = std::cos(x(3)), sp = std::sin(x(4)), cp = std::cos(x(4)), tp = sp / cp;
    const double q = x(10), r = x(11);
    F(3, 3) += dt * (cr * tp * q - sr * tp * r);
    F(3, 4) = dt * (sr * q + cr * r) / (cp * cp);
    F(3, 9) = dt;
    F(3, 10) = dt * sr * tp;
    F(3, 11) = dt * cr * tp;
    F(4, 3) = dt * (-sr * q - cr * r);
    F(4, 10) = dt * cr;
    F(4, 11) = -dt * sr;
    F(5, 3) = dt * (cr * q - sr * r) / cp;
    F(5, 4) = dt * (sr * q + cr * r) * sp / (cp * cp);
    F(5, 10) = dt * sr / cp;
    F(5, 11) = dt * cr / cp;
    return F;
  }
  [[nodiscard]] Matrix Q(const State&, const Input&, double dt) const {
    Matrix q = Matrix::Zero();
    q.diagonal().setConstant(1e-4 * dt);
    q.diagonal().tail<6>().setConstant(1e-2 * dt);
    return q;
  }
};

void BM_Ekf_Predict15Update6(benchmark::State& state) {
  using Pose = travkit::localization::models::ComponentMeasurement<15, 0, 1, 2, 3, 4, 5>;
  Pose pose;
  pose.is_angle = {false, false, false, true, true, true};
  const FifteenStateModel model;
  FifteenStateModel::State x0 = FifteenStateModel::State::Zero();
  x0.segment<3>(6) << 1.0, 0.2, 0.0;
  x0.segment<3>(9) << 0.01, -0.02, 0.1;
  travkit::localization::Ekf<15> ekf(x0, 0.1 * FifteenStateModel::Matrix::Identity());
  const Eigen::Matrix<double, 6, 6> R = 1e-4 * Eigen::Matrix<double, 6, 6>::Identity();
  Eigen::Matrix<double, 6, 1> z;
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ekf.predict(model, 0.01, {}));
    z = pose.h(ekf.state());
    z(0) += 1e-3 * double(k % 7 - 3);
    ++k;
    auto result = ekf.update(pose, z, R, 30.0);
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_Ekf_Predict15Update6);

void BM_Ekf_Predict3Update2_Baseline(benchmark::State& state) {
  const travkit::localization::models::UnicycleModel model;
  travkit::localization::models::RangeBearingMeasurement<3> sensor;
  sensor.landmark = {5.0, 3.0};
  travkit::localization::Ekf<3> ekf(Eigen::Vector3d::Zero(), 0.01 * Eigen::Matrix3d::Identity());
  const Eigen::Matrix2d R = Eigen::Vector2d(0.1, 0.02).cwiseAbs2().asDiagonal();
  for (auto _ : state) {
    benchmark::DoNotOptimize(ekf.predict(model, 0.01, Eigen::Vector2d(0.5, 0.1)));
    auto result = ekf.update(sensor, sensor.h(ekf.state()), R);
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_Ekf_Predict3Update2_Baseline);

}  // namespace
