#include "travkit/localization/models/range_bearing_measurement.hpp"

#include <catch2/catch.hpp>

#include "../ekf_test_helpers.hpp"

using travkit::localization::models::RangeBearingMeasurement;

TEST_CASE("range-bearing measurement: values and a Jacobian matching finite differences", "[localization][models]") {
  RangeBearingMeasurement<4> model;
  model.landmark = {3.0, 4.0};
  Eigen::Vector4d x(0.0, 0.0, 0.0, 7.0);
  CHECK(model.h(x)(0) == Approx(5.0));
  CHECK(model.h(x)(1) == Approx(std::atan2(4.0, 3.0)));
  x(2) = 0.5 * travkit::kPi<double>;
  CHECK(model.h(x)(1) == Approx(std::atan2(4.0, 3.0) - 0.5 * travkit::kPi<double>));
  for (const Eigen::Vector4d& s : {Eigen::Vector4d(1.0, -1.0, 0.3, 0.0), Eigen::Vector4d(5.0, 6.0, -2.9, 1.0),
                                   Eigen::Vector4d(-4.0, 4.1, 3.0, 0.0)}) {
    const auto numeric = travkit_test::numeric_jacobian([&](const Eigen::Vector4d& v) { return model.h(v); }, s, 0b10);
    CHECK(model.J_h_x(s).isApprox(numeric, 1e-7));
  }
  const Eigen::Vector2d y = model.residual(Eigen::Vector2d(5.0, 3.1), Eigen::Vector2d(4.5, -3.1));
  CHECK(y(0) == Approx(0.5));
  CHECK(y(1) == Approx(6.2 - 2.0 * travkit::kPi<double>));
}
