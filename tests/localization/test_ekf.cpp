#include "travkit/localization/ekf.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "ekf_test_helpers.hpp"
#include "travkit/localization/chi_square.hpp"
#include "travkit/localization/models/component_measurement.hpp"
#include "travkit/localization/models/constant_velocity.hpp"
#include "travkit/localization/models/range_bearing_measurement.hpp"
#include "travkit/localization/models/uav_model.hpp"
#include "travkit/localization/models/uav_observation.hpp"
#include "travkit/localization/models/unicycle_model.hpp"

using travkit::localization::chi_square_quantile;
using travkit::localization::Ekf;
using travkit::localization::EkfStatus;
using travkit::localization::mahalanobis_squared_gate;
using travkit::localization::NoInput;
namespace models = travkit::localization::models;

namespace {

constexpr int kRuns = 1000;
constexpr int kSteps = 100;

/// Run-averaged NEES and NIS per step, and the two-sided 95% bounds of a
/// run average of chi-square(dof) values.
struct Consistency {
  std::vector<double> nees = std::vector<double>(kSteps, 0.0);
  std::vector<double> nis = std::vector<double>(kSteps, 0.0);
  int nees_dof = 0;
  int nis_dof = 0;

  static std::pair<double, double> bounds(int dof) {
    const double total = double(kRuns) * dof;
    return {chi_square_quantile(0.025, total) / kRuns, chi_square_quantile(0.975, total) / kRuns};
  }
  static double fraction_inside(const std::vector<double>& values, int dof) {
    const auto [lo, hi] = bounds(dof);
    int inside = 0;
    for (double v : values) inside += (v >= lo && v <= hi) ? 1 : 0;
    return double(inside) / double(values.size());
  }
  static double mean(const std::vector<double>& values) {
    double sum = 0.0;
    for (double v : values) sum += v;
    return sum / double(values.size());
  }
  void report(const char* name) const {
    if (std::getenv("TRAVKIT_PRINT_STEPS") != nullptr) {
      for (int k = 0; k < kSteps; ++k) std::printf("  step %d NEES %.3f NIS %.3f\n", k, nees[std::size_t(k)], nis[std::size_t(k)]);
    }
    const auto nees_b = bounds(nees_dof), nis_b = bounds(nis_dof);
    std::printf("%s: NEES mean %.3f (dof %d, 95%% bounds per step [%.3f, %.3f], %.0f%% of steps inside); "
                "NIS mean %.3f (dof %d, bounds [%.3f, %.3f], %.0f%% inside)\n",
                name, mean(nees), nees_dof, nees_b.first, nees_b.second, 100.0 * fraction_inside(nees, nees_dof),
                mean(nis), nis_dof, nis_b.first, nis_b.second, 100.0 * fraction_inside(nis, nis_dof));
  }
};

}  // namespace

TEST_CASE("linear constant-velocity EKF is consistent over 1000 seeded runs (NEES and NIS)", "[localization][ekf]") {
  using Model = models::ConstantVelocityModel<2>;
  Model model;
  model.acceleration_density = 0.5;
  models::ComponentMeasurement<4, 0, 1> position;
  const double dt = 0.1;
  const Eigen::Matrix2d R = 0.1 * 0.1 * Eigen::Matrix2d::Identity();
  Eigen::Matrix4d P0 = Eigen::Vector4d(0.5, 0.5, 0.2, 0.2).cwiseAbs2().asDiagonal();
  const Eigen::Vector4d x0(1.0, -2.0, 0.5, 0.3);
  travkit_test::Gaussian gauss(20240611);
  Consistency c;
  c.nees_dof = 4;
  c.nis_dof = 2;
  for (int run = 0; run < kRuns; ++run) {
    Eigen::Vector4d truth = x0 + gauss.draw<4>(P0);
    Ekf<4> ekf(x0, P0);
    for (int k = 0; k < kSteps; ++k) {
      truth = model.f(truth, NoInput{}, dt) + gauss.draw<4>(model.Q(truth, NoInput{}, dt));
      const Eigen::Vector2d z = truth.head<2>() + gauss.draw<2>(R);
      REQUIRE(ekf.predict(model, dt, NoInput{}) == EkfStatus::kOk);
      const auto result = ekf.update(position, z, R);
      REQUIRE(result.accepted());
      const Eigen::Vector4d e = truth - ekf.state();
      c.nees[std::size_t(k)] += e.dot(ekf.covariance().ldlt().solve(e)) / kRuns;
      c.nis[std::size_t(k)] += result.mahalanobis_squared / kRuns;
    }
  }
  c.report("constant velocity");
  // Each step's run average is a chi-square(1000 dof) / 1000 draw, so 95% of
  // the steps fall inside their bounds; for 100 steps 90% is the binomial
  // 1% quantile (a correct filter fails this one seed in a hundred).
  CHECK(Consistency::fraction_inside(c.nees, c.nees_dof) >= 0.9);
  CHECK(Consistency::fraction_inside(c.nis, c.nis_dof) >= 0.9);
  CHECK(Consistency::mean(c.nees) == Approx(4.0).epsilon(0.05));
  CHECK(Consistency::mean(c.nis) == Approx(2.0).epsilon(0.05));
}

TEST_CASE("nonlinear unicycle EKF with range-bearing fixes is consistent over 1000 seeded runs", "[localization][ekf]") {
  models::UnicycleModel model;
  model.speed_sigma = 0.1;
  model.yaw_rate_sigma = 0.05;
  const std::vector<Eigen::Vector2d> landmarks = {{9.0, -4.0}, {-7.0, 9.0}, {12.0, 11.0}};
  const double dt = 0.1;
  const Eigen::Matrix2d R = Eigen::Vector2d(0.1, 0.02).cwiseAbs2().asDiagonal();
  const Eigen::Matrix3d P0 = Eigen::Vector3d(0.1, 0.1, 0.05).cwiseAbs2().asDiagonal();
  const Eigen::Vector3d x0(0.0, 0.0, 0.3);
  const Eigen::Vector2d u_true(1.0, 0.1);
  const Eigen::Matrix2d U = Eigen::Vector2d(model.speed_sigma, model.yaw_rate_sigma).cwiseAbs2().asDiagonal();
  travkit_test::Gaussian gauss(77);
  Consistency c;
  c.nees_dof = 3;
  c.nis_dof = 2;
  for (int run = 0; run < kRuns; ++run) {
    Eigen::Vector3d truth = x0 + gauss.draw<3>(P0);
    Ekf<3> ekf(x0, P0);
    for (int k = 0; k < kSteps; ++k) {
      truth = model.f(truth, u_true, dt);
      const Eigen::Vector2d u_measured = u_true + gauss.draw<2>(U);
      REQUIRE(ekf.predict(model, dt, u_measured) == EkfStatus::kOk);
      // One landmark per step, in turn: NIS per step is chi-square(2).
      models::RangeBearingMeasurement<3> sensor;
      sensor.landmark = landmarks[std::size_t(k) % landmarks.size()];
      Eigen::Vector2d z = sensor.h(truth) + gauss.draw<2>(R);
      z(1) = travkit::wrap_to_pi(z(1));
      const auto result = ekf.update(sensor, z, R);
      REQUIRE(result.accepted());
      Eigen::Vector3d e = truth - ekf.state();
      e(2) = travkit::wrap_to_pi(e(2));
      c.nees[std::size_t(k)] += e.dot(ekf.covariance().ldlt().solve(e)) / kRuns;
      c.nis[std::size_t(k)] += result.mahalanobis_squared / kRuns;
    }
  }
  c.report("unicycle + range-bearing");
  CHECK(Consistency::fraction_inside(c.nees, c.nees_dof) >= 0.9);
  CHECK(Consistency::fraction_inside(c.nis, c.nis_dof) >= 0.9);
  CHECK(Consistency::mean(c.nees) == Approx(3.0).epsilon(0.05));
  CHECK(Consistency::mean(c.nis) == Approx(2.0).epsilon(0.05));
}

TEST_CASE("the gate on the squared Mahalanobis distance rejects injected outliers", "[localization][ekf]") {
  models::ConstantVelocityModel<2> model;
  model.acceleration_density = 0.05;
  models::ComponentMeasurement<4, 0, 1> position;
  const Eigen::Matrix2d R = 0.1 * 0.1 * Eigen::Matrix2d::Identity();
  const double gate = mahalanobis_squared_gate(2, 0.99);
  REQUIRE(gate == Approx(9.2103).epsilon(1e-4));  // chi-square(2) at 99%, a squared distance
  travkit_test::Gaussian gauss(5);
  Eigen::Vector4d truth(0.0, 0.0, 1.0, 0.0);
  Ekf<4> ekf(truth, 0.01 * Eigen::Matrix4d::Identity());
  int outliers = 0, outliers_rejected = 0, good = 0, good_rejected = 0;
  double worst_error = 0.0;
  for (int k = 0; k < 2000; ++k) {
    truth = model.f(truth, NoInput{}, 0.1) + gauss.draw<4>(model.Q(truth, NoInput{}, 0.1));
    REQUIRE(ekf.predict(model, 0.1, NoInput{}) == EkfStatus::kOk);
    Eigen::Vector2d z = truth.head<2>() + gauss.draw<2>(R);
    const bool outlier = k % 10 == 5;
    if (outlier) z += Eigen::Vector2d(3.0, -2.0);  // 30 sigma off
    const Eigen::Vector4d before = ekf.state();
    const auto result = ekf.update(position, z, R, gate);
    if (outlier) {
      ++outliers;
      if (result.status == EkfStatus::kRejectedGate) {
        ++outliers_rejected;
        REQUIRE(ekf.state() == before);
        REQUIRE(result.mahalanobis_squared > gate);
      }
    } else {
      ++good;
      if (!result.accepted()) ++good_rejected;
    }
    worst_error = std::max(worst_error, (ekf.state().head<2>() - truth.head<2>()).norm());
  }
  CHECK(outliers_rejected == outliers);
  CHECK(double(good_rejected) / good < 0.02);  // 1% expected
  CHECK(worst_error < 0.5);
  CHECK(ekf.rejected_updates() == std::size_t(outliers_rejected + good_rejected));
}

TEST_CASE("non-finite inputs and model outputs are refused and reported, never absorbed", "[localization][ekf]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  models::UnicycleModel model;
  Ekf<3> ekf(Eigen::Vector3d(1.0, 2.0, 0.5), 0.01 * Eigen::Matrix3d::Identity());
  const Eigen::Vector3d x = ekf.state();
  const Eigen::Matrix3d P = ekf.covariance();
  auto unchanged = [&] { return ekf.state() == x && ekf.covariance() == P; };

  CHECK(ekf.predict(model, 0.1, Eigen::Vector2d(nan, 0.0)) == EkfStatus::kRejectedNonFinite);
  CHECK(unchanged());
  CHECK(ekf.predict(model, 0.1, Eigen::Vector2d(inf, 0.0)) == EkfStatus::kRejectedNonFinite);
  CHECK(ekf.predict(model, -0.1, Eigen::Vector2d(1.0, 0.0)) == EkfStatus::kRejectedTimeStep);
  CHECK(ekf.predict(model, nan, Eigen::Vector2d(1.0, 0.0)) == EkfStatus::kRejectedTimeStep);
  CHECK(unchanged());
  CHECK(ekf.rejected_predictions() == 4);

  models::RangeBearingMeasurement<3> sensor;
  sensor.landmark = {4.0, 2.0};
  const Eigen::Matrix2d R = Eigen::Vector2d(0.1, 0.02).cwiseAbs2().asDiagonal();
  CHECK(ekf.update(sensor, Eigen::Vector2d(nan, 0.0), R).status == EkfStatus::kRejectedNonFinite);
  Eigen::Matrix2d R_bad = R;
  R_bad(0, 1) = inf;
  CHECK(ekf.update(sensor, Eigen::Vector2d(3.0, 0.0), R_bad).status == EkfStatus::kRejectedNonFinite);
  CHECK(ekf.update(sensor, Eigen::Vector2d(3.0, 0.0), -Eigen::Matrix2d::Identity()).status ==
        EkfStatus::kRejectedSingular);
  sensor.landmark = {1.0, 2.0};  // at the robot: the Jacobian divides by zero range
  CHECK(ekf.update(sensor, Eigen::Vector2d(0.0, 0.0), R).status == EkfStatus::kRejectedNonFinite);
  CHECK(unchanged());
  CHECK(ekf.rejected_updates() == 4);

  // The filter still works afterwards.
  sensor.landmark = {4.0, 2.0};
  CHECK(ekf.predict(model, 0.1, Eigen::Vector2d(1.0, 0.0)) == EkfStatus::kOk);
  CHECK(ekf.update(sensor, sensor.h(ekf.state()), R).accepted());
  CHECK(ekf.state().allFinite());
  CHECK_THROWS_AS(Ekf<3>(Eigen::Vector3d(nan, 0, 0), Eigen::Matrix3d::Identity()), travkit::Error);
  CHECK_THROWS_AS(Ekf<3>(Eigen::Vector3d::Zero(), -Eigen::Matrix3d::Identity()), travkit::Error);
}

TEST_CASE("update wraps angle innovations and state through the model", "[localization][ekf]") {
  models::RangeBearingMeasurement<3> sensor;
  sensor.landmark = {-5.0, 0.01};  // almost straight behind: the bearing sits at +-pi
  Ekf<3> ekf(Eigen::Vector3d(0.0, 0.0, 3.1), 0.01 * Eigen::Matrix3d::Identity());
  const Eigen::Matrix2d R = Eigen::Vector2d(0.1, 0.02).cwiseAbs2().asDiagonal();
  // The true yaw is -3.1 (0.08 rad from 3.1 across the cut).
  const Eigen::Vector2d z = sensor.h(Eigen::Vector3d(0.0, 0.0, -3.1));
  const auto result = ekf.update(sensor, z, R);
  REQUIRE(result.accepted());
  CHECK(std::abs(result.innovation(1)) < 0.1);  // not ~2 pi
  CHECK(ekf.state()(2) >= -travkit::kPi<double>);
  CHECK(ekf.state()(2) < travkit::kPi<double>);
  CHECK(std::abs(travkit::angle_difference(ekf.state()(2), -3.1)) <
        std::abs(travkit::angle_difference(3.1, -3.1)));
}

TEST_CASE("Joseph form keeps the covariance symmetric positive definite with a near-exact sensor", "[localization][ekf]") {
  models::ConstantVelocityModel<2> model;
  models::ComponentMeasurement<4, 0, 1> position;
  Ekf<4> ekf(Eigen::Vector4d::Zero(), 1e6 * Eigen::Matrix4d::Identity());
  const Eigen::Matrix2d R = 1e-12 * Eigen::Matrix2d::Identity();
  for (int k = 0; k < 200; ++k) {
    REQUIRE(ekf.predict(model, 0.01, NoInput{}) == EkfStatus::kOk);
    REQUIRE(ekf.update(position, Eigen::Vector2d(0.01 * k, 0.0), R).accepted());
    REQUIRE(ekf.covariance() == ekf.covariance().transpose());
    REQUIRE(ekf.covariance().ldlt().vectorD().minCoeff() > 0.0);
  }
}

TEST_CASE("a noise matrix that is not a covariance is refused, never absorbed", "[localization][ekf]") {
  // Found by fuzz_ekf: R = diag(1e-312, 3e258, 7e-310, -2e-185, -2e-185, -2e-185)
  // in a UAV velocity update kept S positive definite, was accepted and left
  // P with a variance of -2.35e-185.
  models::UavModel uav;
  models::UavVelocityObservation velocity;
  velocity.printed_rotation = true;
  Ekf<10> drone;
  REQUIRE(drone.predict(uav, 0.05, Eigen::Vector4d(0.05, -0.1, 0.2, 0.3)) == EkfStatus::kOk);
  Eigen::Matrix<double, 6, 1> z;
  z << 0.4, 7.6e-322, 1.06e-314, 5.3e-315, -2.35e-185, 4.07e-312;
  Eigen::Matrix<double, 6, 1> r;
  r << 1.35675e-312, 3.3633675e258, 6.8565698e-310, -2.3535586e-185, -2.353439e-185, -2.3534383e-185;
  const auto x = drone.state();
  const auto P = drone.covariance();
  CHECK(drone.update(velocity, z, r.asDiagonal().toDenseMatrix()).status == EkfStatus::kRejectedSingular);
  CHECK((drone.state() == x && drone.covariance() == P));
  r.tail<3>().setZero();  // zero variances are a covariance; the result decides
  const auto zero_noise = drone.update(velocity, z, r.asDiagonal().toDenseMatrix());
  CHECK((zero_noise.accepted() || zero_noise.status == EkfStatus::kRejectedSingular));
  CHECK((drone.covariance().diagonal().array() >= 0.0).all());

  // An indefinite R with positive variances, and a negative one, are refused.
  models::RangeBearingMeasurement<3> sensor;
  sensor.landmark = {4.0, 2.0};
  Ekf<3> ekf(Eigen::Vector3d(1.0, 2.0, 0.5), 0.01 * Eigen::Matrix3d::Identity());
  const Eigen::Vector2d fix = sensor.h(ekf.state()) + Eigen::Vector2d(0.05, 0.01);
  Eigen::Matrix2d indefinite;
  indefinite << 0.01, 0.02, 0.02, 0.01;
  CHECK(ekf.update(sensor, fix, indefinite).status == EkfStatus::kRejectedSingular);
  CHECK(ekf.update(sensor, fix, Eigen::Vector2d(0.01, -1e-6).asDiagonal().toDenseMatrix()).status ==
        EkfStatus::kRejectedSingular);
  CHECK(ekf.rejected_updates() == 2);
  // A singular R (J J^T) and an asymmetric one with a positive definite
  // symmetric part are covariances as the update uses them.
  const Eigen::Vector2d j(0.1, 0.02);
  CHECK(ekf.update(sensor, fix, j * j.transpose() + 1e-3 * Eigen::Matrix2d::Identity()).accepted());
  Eigen::Matrix2d asymmetric;
  asymmetric << 0.01, 0.003, -0.003, 0.0004;
  CHECK(ekf.update(sensor, fix, asymmetric).accepted());
  CHECK(ekf.update(sensor, fix, j * j.transpose()).accepted());

  // A process model whose Q has a negative variance (parameters never validated).
  models::ConstantVelocityModel<1> bad;
  bad.acceleration_density = -1.0;
  Ekf<2> cv;
  CHECK(cv.predict(bad, 0.1, NoInput{}) == EkfStatus::kRejectedSingular);
  CHECK(cv.rejected_predictions() == 1);
  CHECK(cv.covariance() == Eigen::Matrix2d::Identity());
}
