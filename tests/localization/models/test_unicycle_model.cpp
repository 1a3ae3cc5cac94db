#include "travkit/localization/models/unicycle_model.hpp"

#include <catch2/catch.hpp>

#include "../ekf_test_helpers.hpp"

using travkit::localization::models::UnicycleModel;

TEST_CASE("unicycle model: Jacobians match finite differences", "[localization][models]") {
  const UnicycleModel model;
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.0, -2.0, 2.5),
                                   Eigen::Vector3d(-3.0, 4.0, -1.2)}) {
    for (const Eigen::Vector2d& u : {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.5, -0.8), Eigen::Vector2d(-0.3, 2.0)}) {
      const double dt = 0.1;
      const auto f_of_x = [&](const Eigen::Vector3d& s) { return model.f(s, u, dt); };
      const auto f_of_u = [&](const Eigen::Vector2d& v) { return model.f(x, v, dt); };
      CHECK(model.J_f_x(x, u, dt).isApprox(travkit_test::numeric_jacobian(f_of_x, x), 1e-7));
      CHECK(model.J_f_u(x, u, dt).isApprox(travkit_test::numeric_jacobian(f_of_u, u), 1e-7));
    }
  }
}

TEST_CASE("unicycle model: straight and turning steps, noise from the input", "[localization][models]") {
  UnicycleModel model;
  const Eigen::Vector3d x(1.0, 1.0, 0.5 * travkit::kPi<double>);
  CHECK(model.f(x, Eigen::Vector2d(2.0, 0.0), 0.5).isApprox(Eigen::Vector3d(1.0, 2.0, 0.5 * travkit::kPi<double>)));
  // A quarter turn on a unit circle in many small steps lands on the circle.
  Eigen::Vector3d s(0.0, 0.0, 0.0);
  for (int k = 0; k < 1000; ++k) s = model.f(s, Eigen::Vector2d(1.0, 1.0), 0.5 * travkit::kPi<double> / 1000.0);
  CHECK(s.isApprox(Eigen::Vector3d(1.0, 1.0, 0.5 * travkit::kPi<double>), 1e-6));
  const Eigen::Matrix3d Q = model.Q(x, Eigen::Vector2d(1.0, 0.0), 0.1);
  CHECK(Q(2, 2) == Approx(model.yaw_rate_sigma * model.yaw_rate_sigma * 0.01));
  CHECK(Q(1, 1) == Approx(model.speed_sigma * model.speed_sigma * 0.01));
  Eigen::Vector3d wrapped(0.0, 0.0, 4.0);
  model.normalize(wrapped);
  CHECK(wrapped(2) == Approx(4.0 - 2.0 * travkit::kPi<double>));
  model.speed_sigma = std::nan("");
  CHECK_THROWS_WITH(model.validate(), Catch::Contains("speed_sigma"));
}
