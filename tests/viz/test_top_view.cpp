#include "travkit/viz/colormap.hpp"
#include "travkit/viz/top_view.hpp"

#include <limits>

#include <catch2/catch.hpp>

using Catch::Contains;

TEST_CASE("TopView puts +x right and +y up", "[viz]") {
  const travkit::viz::TopView view(-1.0, 3.0, -2.0, 2.0, 0.1);
  REQUIRE(view.width() == 40);
  REQUIRE(view.height() == 40);
  CHECK(view.pixel(-1.0, 2.0) == Eigen::Vector2i(0, 0));
  CHECK(view.pixel(2.95, -1.95) == Eigen::Vector2i(39, 39));
  CHECK(view.pixel(0.0, 0.0) == Eigen::Vector2i(10, 20));
  const Eigen::Vector2d centre = view.world(10, 20);
  CHECK(centre.x() == Approx(0.05));
  CHECK(centre.y() == Approx(-0.05));
}

TEST_CASE("TopView rejects empty areas and bad scales", "[viz]") {
  using travkit::viz::TopView;
  CHECK_THROWS_WITH(TopView(1, 1, 0, 1, 0.1), Contains("x_max > x_min"));
  CHECK_THROWS_WITH(TopView(0, 1, 0, 1, 0.0), Contains("metres_per_pixel = 0 must be > 0"));
  CHECK_THROWS_WITH(TopView(0, 1000, 0, 1, 0.01), Contains("exceeds 16384"));
}

TEST_CASE("height_color ramps from blue to red and greys NaN", "[viz]") {
  using travkit::viz::height_color;
  const auto low = height_color(0.0f, 0.0f, 1.0f);
  const auto high = height_color(1.0f, 0.0f, 1.0f);
  CHECK(low.b > low.r);
  CHECK(high.r > high.b);
  CHECK(height_color(-5.0f, 0.0f, 1.0f) == low);
  CHECK(height_color(std::numeric_limits<float>::quiet_NaN(), 0.0f, 1.0f) == travkit::viz::colors::kUnknownGrey);
}
