#include "travkit/mapping/point_quantiser.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <tuple>
#include <vector>

using travkit::mapping::PointQuantiser;

TEST_CASE("points in one millimetre cell merge, first seen kept", "[mapping][quantiser]") {
  PointQuantiser q;
  const std::vector<Eigen::Vector3f> cloud = {
      {1.0004f, 2.0f, 0.5f}, {1.0009f, 2.0002f, 0.5004f}, {1.0011f, 2.0f, 0.5f}, {-0.0004f, 0.f, 0.f}, {0.0004f, 0.f, 0.f}};
  q.quantise(cloud);
  REQUIRE(q.cells().size() == 4);
  CHECK(q.duplicates() == 1);
  CHECK(q.cells()[0] == Eigen::Vector3i(1000, 2000, 500));
  CHECK(q.cells()[1] == Eigen::Vector3i(1001, 2000, 500));
  CHECK(q.cells()[2] == Eigen::Vector3i(-1, 0, 0));  // floor: -0.4 mm is cell -1
  CHECK(q.cells()[3] == Eigen::Vector3i(0, 0, 0));
  CHECK(q.position(1).x() == Approx(1.001f));

  // The paper's int(): truncation toward zero merges -0.4 mm and +0.4 mm.
  PointQuantiser paper(1000.0, PointQuantiser::Rounding::kTruncate);
  paper.quantise(cloud);
  CHECK(paper.cells().size() == 3);
  CHECK(paper.duplicates() == 2);
}

TEST_CASE("quantiser equals sort-and-unique on random clouds", "[mapping][quantiser]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-5.0f, 5.0f);
  PointQuantiser q(100.0);  // 1 cm: many duplicates
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Eigen::Vector3f> cloud;
    for (int k = 0; k < 20000; ++k) {
      // Half the points on a coarse lattice so duplicates are frequent.
      const float x = u(rng), y = u(rng), z = u(rng);
      cloud.emplace_back(k % 2 ? std::round(x * 10.f) / 10.f : x, y, k % 2 ? 0.25f : z);
    }
    q.quantise(cloud);
    std::set<std::tuple<int, int, int>> expected;
    for (const auto& p : cloud) {
      expected.emplace(int(std::floor(double(p.x()) * 100.0)), int(std::floor(double(p.y()) * 100.0)),
                       int(std::floor(double(p.z()) * 100.0)));
    }
    std::set<std::tuple<int, int, int>> got;
    for (const auto& c : q.cells()) got.emplace(c.x(), c.y(), c.z());
    CHECK(got.size() == q.cells().size());  // no cell twice
    CHECK(got == expected);
    CHECK(q.duplicates() + q.cells().size() == cloud.size());
  }
}

TEST_CASE("non-finite and out-of-range points are rejected, scale is validated", "[mapping][quantiser]") {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  PointQuantiser q;
  q.quantise(std::vector<Eigen::Vector3f>{{nan, 0.f, 0.f}, {0.f, inf, 0.f}, {0.f, 0.f, -inf}, {2000.f, 0.f, 0.f},
                                          {1.f, 1.f, 1.f}});
  CHECK(q.rejected() == 4);
  CHECK(q.cells().size() == 1);
  q.quantise(std::vector<Eigen::Vector3f>{});
  CHECK(q.cells().empty());
  CHECK(q.rejected() == 0);
  CHECK_THROWS_WITH(PointQuantiser(0.0), Catch::Contains("scale"));
  CHECK_THROWS_WITH(PointQuantiser(std::nan("")), Catch::Contains("scale"));
  CHECK_THROWS_WITH(PointQuantiser(1e7), Catch::Contains("scale"));
}
