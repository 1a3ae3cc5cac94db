#include "travkit/localization/models/constant_velocity.hpp"

#include <catch2/catch.hpp>

#include "../ekf_test_helpers.hpp"

using travkit::localization::NoInput;
using travkit::localization::models::ConstantVelocityModel;

TEST_CASE("constant-velocity model: f, its Jacobian and the exact discrete Q", "[localization][models]") {
  ConstantVelocityModel<3> model;
  model.acceleration_density = 0.3;
  Eigen::Matrix<double, 6, 1> x;
  x << 1.0, 2.0, 3.0, -0.5, 0.25, 2.0;
  const auto next = model.f(x, NoInput{}, 0.2);
  CHECK(next(0) == Approx(0.9));
  CHECK(next(2) == Approx(3.4));
  CHECK(next.tail<3>() == x.tail<3>());
  const auto numeric = travkit_test::numeric_jacobian([&](const auto& s) { return model.f(s, NoInput{}, 0.2); }, x);
  CHECK(model.J_f_x(x, NoInput{}, 0.2).isApprox(numeric, 1e-8));
  // Q per axis: q [[dt^3/3, dt^2/2], [dt^2/2, dt]].
  const auto Q = model.Q(x, NoInput{}, 0.2);
  CHECK(Q(1, 1) == Approx(0.3 * 0.008 / 3.0));
  CHECK(Q(1, 4) == Approx(0.3 * 0.04 / 2.0));
  CHECK(Q(4, 4) == Approx(0.3 * 0.2));
  CHECK(Q(0, 1) == 0.0);
  CHECK(Q.isApprox(Q.transpose()));
  model.acceleration_density = -1.0;
  CHECK_THROWS_WITH(model.validate(), Catch::Contains("acceleration_density"));
}
