#include "travkit/localization/particle_clusters.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "travkit/core/angles.hpp"

using travkit::Pose2;
using travkit::localization::ParticleClusters;

namespace {

struct Weighted {
  Pose2 pose;
  double weight;
};

}  // namespace

TEST_CASE("The heaviest cluster, not the mean between two modes", "[localization][amcl][clusters]") {
  // 70 % of the weight around (2, 1), 30 % around (12, 1): the weighted
  // mean of all would sit at x = 5, in neither.
  std::vector<Weighted> set;
  for (int k = 0; k < 70; ++k) set.push_back({{2.0 + 0.01 * (k % 7), 1.0 + 0.01 * (k / 7), 0.1}, 0.01});
  for (int k = 0; k < 30; ++k) set.push_back({{12.0 + 0.01 * (k % 5), 1.0, 0.1}, 0.01});
  ParticleClusters clusters(200, 0.5, travkit::deg_to_rad(10.0));
  const auto heaviest = clusters.heaviest(set, 1.0);
  CHECK(clusters.cluster_count() == 2u);
  CHECK(heaviest.particles == 70u);
  CHECK(heaviest.weight == Approx(0.7));
  CHECK(heaviest.mean.x == Approx(2.03).margin(0.01));
  CHECK(heaviest.mean.y == Approx(1.045).margin(0.01));
  CHECK(heaviest.covariance(0, 0) < 0.01);
  // Weights decide, not counts: the small group made heavier wins.
  for (int k = 70; k < 100; ++k) set[std::size_t(k)].weight = 0.03;
  const auto reweighed = clusters.heaviest(set, 0.7 + 0.9);
  CHECK(reweighed.particles == 30u);
  CHECK(reweighed.mean.x == Approx(12.02).margin(0.01));
}

TEST_CASE("Clusters join across the yaw wrap and along a chain of touching bins", "[localization][amcl][clusters]") {
  const double pi = travkit::kPi<double>;
  std::vector<Weighted> set = {{{0.1, 0.1, pi - 0.01}, 0.25}, {{0.1, 0.1, -pi + 0.01}, 0.25},
                               // a line of poses 0.4 m apart: each bin touches the next
                               {{5.1, 0.1, 0.0}, 0.1}, {{5.5, 0.1, 0.0}, 0.1}, {{5.9, 0.1, 0.0}, 0.1},
                               {{6.3, 0.1, 0.0}, 0.1}, {{6.7, 0.1, 0.0}, 0.1}};
  ParticleClusters clusters(16, 0.5, travkit::deg_to_rad(10.0));
  const auto heaviest = clusters.heaviest(set, 1.0);
  CHECK(clusters.cluster_count() == 2u);
  CHECK(heaviest.particles == 2u);  // the two headings either side of pi are one cluster
  CHECK(std::abs(travkit::angle_difference(heaviest.mean.yaw, pi)) < 1e-9);
  CHECK(std::abs(heaviest.covariance(2, 2)) < 2e-4);  // yaw differences wrapped: 0.01 rad, not 2 pi
  set[0].weight = set[1].weight = 0.05;
  const auto chain = clusters.heaviest(set, 0.6);
  CHECK(chain.particles == 5u);
  CHECK(chain.mean.x == Approx(5.9));
}

TEST_CASE("Clusters of far, NaN and empty particle sets stay defined", "[localization][amcl][clusters]") {
  ParticleClusters clusters(8, 0.5, travkit::deg_to_rad(10.0));
  const std::vector<Weighted> none;
  const auto empty = clusters.heaviest(none, 1.0);
  CHECK(empty.weight == 0.0);
  CHECK(empty.particles == 0u);
  const std::vector<Weighted> odd = {{{1e300, -1e300, 0.0}, 0.5}, {{std::nan(""), 0.0, 0.0}, 0.5}};
  const auto heaviest = clusters.heaviest(odd, 1.0);
  CHECK(clusters.cluster_count() >= 1u);
  CHECK(heaviest.particles >= 1u);
}
