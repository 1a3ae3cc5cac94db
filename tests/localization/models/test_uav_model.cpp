#include "travkit/localization/models/uav_model.hpp"

#include <catch2/catch.hpp>

#include "../ekf_test_helpers.hpp"

using travkit::localization::models::UavModel;
namespace m = travkit::localization::models;

TEST_CASE("UAV model of paper 003 eq. 11: Jacobian matches finite differences", "[localization][models][uav]") {
  const UavModel model;
  travkit_test::Gaussian gauss(3);
  for (int trial = 0; trial < 20; ++trial) {
    UavModel::State x;
    for (int i = 0; i < 10; ++i) x(i) = 0.5 * gauss.normal();
    x(m::kUavYaw) = 2.5 * gauss.normal();
    const Eigen::Vector4d u(0.1 * gauss.normal(), 0.1 * gauss.normal(), gauss.normal(), gauss.normal());
    const auto numeric =
        travkit_test::numeric_jacobian([&](const UavModel::State& s) { return model.f(s, u, 0.05); }, x);
    CHECK(model.J_f_x(x, u, 0.05).isApprox(numeric, 1e-7));
  }
}

TEST_CASE("UAV model: Euler step of eq. 11 and the physics of its terms", "[localization][models][uav]") {
  const UavModel model;
  UavModel::State hover = UavModel::State::Zero();
  hover(m::kUavZ) = 1.0;
  // Level hover with zero command stays put.
  CHECK(model.f(hover, Eigen::Vector4d::Zero(), 0.1).isApprox(hover));
  // x_{t+1} = x_t + dt * rate.
  UavModel::State x = hover;
  x(m::kUavVx) = 1.0;
  x(m::kUavYawRate) = 0.4;
  const Eigen::Vector4d u(0.0, 0.0, 0.5, 0.0);
  CHECK(model.f(x, u, 0.1).isApprox(x + 0.1 * model.rate(x, u)));
  CHECK(model.rate(x, u)(m::kUavX) == 1.0);
  CHECK(model.rate(x, u)(m::kUavVz) == Approx(model.vertical_gain * 0.5));
  CHECK(model.rate(x, u)(m::kUavYaw) == Approx(0.4));
  // Nose down (positive pitch) accelerates forward; positive roll to the right.
  UavModel::State tilted = hover;
  tilted(m::kUavPitch) = 0.1;
  CHECK(model.rate(tilted, Eigen::Vector4d(0.0, 0.1, 0.0, 0.0))(m::kUavVx) == Approx(model.gravity * std::tan(0.1)));
  tilted(m::kUavPitch) = 0.0;
  tilted(m::kUavRoll) = 0.1;
  tilted(m::kUavYaw) = 0.5 * travkit::kPi<double>;  // facing +y: right is +x
  const auto rate = model.rate(tilted, Eigen::Vector4d(0.1, 0.0, 0.0, 0.0));
  CHECK(rate(m::kUavVx) == Approx(model.gravity * std::tan(0.1)));
  CHECK(std::abs(rate(m::kUavVy)) < 1e-12);
  const auto Q = model.Q(x, u, 0.1);
  CHECK(Q.isApprox(Q.transpose()));
  CHECK(Q.ldlt().vectorD().minCoeff() > 0.0);
  UavModel bad;
  bad.drag = -0.1;
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("drag"));
}
