#include "travkit/exploration/valid_area.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using travkit::exploration::ValidArea;
using V = Eigen::Vector2d;

TEST_CASE("contains is the same for either winding", "[exploration][valid_area]") {
  // An L: the notch (2..4, 2..4) is outside.
  std::vector<V> l = {{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
  const ValidArea ccw(l);
  std::reverse(l.begin(), l.end());
  const ValidArea cw(l);
  CHECK(ccw.counter_clockwise());
  CHECK_FALSE(cw.counter_clockwise());
  CHECK(ccw.area_m2() == Approx(12.0));
  CHECK(cw.area_m2() == Approx(12.0));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 5.0);
  int inside = 0;
  for (int k = 0; k < 2000; ++k) {
    const V p(u(rng), u(rng));
    const bool expected = p.x() > 0 && p.y() > 0 && p.x() < 4 && p.y() < 4 && !(p.x() > 2 && p.y() > 2);
    INFO("point " << p.transpose());
    CHECK(ccw.contains(p) == expected);
    CHECK(cw.contains(p) == expected);
    inside += expected ? 1 : 0;
  }
  CHECK(inside > 500);
}

TEST_CASE("rectangle and a triangle", "[exploration][valid_area]") {
  const ValidArea r = ValidArea::rectangle(0.0, 17.0, 0.0, 12.0);
  CHECK(r.area_m2() == Approx(204.0));
  CHECK(r.contains({8.5, 6.0}));
  CHECK_FALSE(r.contains({17.5, 6.0}));
  const ValidArea t({{0, 0}, {1, 0}, {0, 1}});
  CHECK(t.contains({0.2, 0.2}));
  CHECK_FALSE(t.contains({0.6, 0.6}));
  CHECK_THROWS_WITH(ValidArea::rectangle(1.0, 1.0, 0.0, 1.0), Catch::Contains("x_min < x_max"));
}

TEST_CASE("degenerate polygons are refused with a reason", "[exploration][valid_area]") {
  CHECK_THROWS_WITH(ValidArea({}), Catch::Contains("at least 3"));
  CHECK_THROWS_WITH(ValidArea({{0, 0}, {1, 0}}), Catch::Contains("at least 3"));
  CHECK_THROWS_WITH(ValidArea({{0, 0}, {1, 1}, {2, 2}}), Catch::Contains("zero area"));
  CHECK_THROWS_WITH(ValidArea({{0, 0}, {1, 0}, {1, 0}, {0, 1}}), Catch::Contains("equal"));
  CHECK_THROWS_WITH(ValidArea({{0, 0}, {1, 0}, {std::nan(""), 1}}), Catch::Contains("not finite"));
  // Bow tie: edges 0 and 2 cross.
  CHECK_THROWS_WITH(ValidArea({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), Catch::Contains("self-intersecting"));
  // A spike folding back along its own edge.
  CHECK_THROWS_WITH(ValidArea({{0, 0}, {4, 0}, {2, 0}, {2, 2}}), Catch::Contains("self-intersecting"));
  // A vertex touching a non-adjacent edge.
  CHECK_THROWS_WITH(ValidArea({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}), Catch::Contains("self-intersecting"));
  // Collinear consecutive edges going on are fine.
  CHECK_NOTHROW(ValidArea({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}));
}
