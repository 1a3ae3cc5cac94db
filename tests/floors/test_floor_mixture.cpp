#include "travkit/floors/floor_mixture.hpp"

#include <catch2/catch.hpp>

using travkit::floors::FloorMixture;

TEST_CASE("BestFloor picks the nearest floor in Mahalanobis distance", "[floors][mixture]") {
  FloorMixture mixture(8);
  CHECK(mixture.best_floor(100000.0, 6.0, 0.0).id == -1);
  const int a = mixture.add_floor(100000.0, 0.0);
  const int b = mixture.add_floor(99959.0, 10.0);
  CHECK(a == 0);
  CHECK(b == 1);
  auto m = mixture.best_floor(99965.0, 6.0, 0.0);
  CHECK(m.id == 1);
  CHECK(m.mahalanobis == Approx(1.0));
  m = mixture.best_floor(100030.0, 6.0, 64.0);  // sigma^2 = 36 + 64
  CHECK(m.id == 0);
  CHECK(m.mahalanobis == Approx(3.0));
}

TEST_CASE("UpdateGM learns the mean for learning_s, then only the spread", "[floors][mixture]") {
  FloorMixture mixture(2);
  const int id = mixture.add_floor(100010.0, 0.0);  // the NewGM guess is replaced by the first samples
  for (int k = 1; k <= 300; ++k) mixture.update(id, k % 2 == 0 ? 100002.0 : 99998.0, 0.1, k * 0.1, 30.0);
  CHECK(mixture[id].mean_pa == Approx(100000.0).margin(0.02));
  CHECK(mixture[id].variance_pa2() == Approx(4.0).epsilon(0.01));
  CHECK(mixture[id].learned_s == Approx(30.0));
  for (int k = 0; k < 300; ++k) mixture.update(id, 100050.0, 0.1, 30.0 + k * 0.1, 30.0);
  CHECK(mixture[id].mean_pa == Approx(100000.0).margin(0.02));  // learned: the mean stays
  CHECK(mixture[id].variance_pa2() > 1000.0);
  CHECK(mixture[id].last_seen_s == Approx(59.9));
  mixture.add_floor(0.0, 0.0);
  CHECK(mixture.full());
  CHECK(mixture.floors().capacity() == 2);
}
