#include "travkit/localization/models/component_measurement.hpp"

#include <catch2/catch.hpp>

#include "../ekf_test_helpers.hpp"

using travkit::localization::models::ComponentMeasurement;

TEST_CASE("component measurement selects, differentiates and wraps angle components", "[localization][models]") {
  ComponentMeasurement<5, 4, 1> model;
  model.is_angle = {true, false};
  Eigen::Matrix<double, 5, 1> x;
  x << 1.0, 2.0, 3.0, 4.0, 3.1;
  CHECK(model.h(x) == Eigen::Vector2d(3.1, 2.0));
  const auto numeric = travkit_test::numeric_jacobian([&](const auto& s) { return model.h(s); }, x);
  CHECK(model.J_h_x(x).isApprox(numeric, 1e-9));
  const Eigen::Vector2d y = model.residual(Eigen::Vector2d(-3.1, 2.5), model.h(x));
  CHECK(y(0) == Approx(2.0 * travkit::kPi<double> - 6.2));
  CHECK(y(1) == Approx(0.5));
  x(4) = 3.5;
  model.normalize(x);
  CHECK(x(4) == Approx(3.5 - 2.0 * travkit::kPi<double>));
  CHECK(x(1) == 2.0);
}
