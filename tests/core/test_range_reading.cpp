// The one hit rule, pinned at every boundary, and the same answer from every
// block that reads ranges: LaserScan, PFF's scan and ScanVector, scan
// insertion, mark_hits, the likelihood field and AMCL's beam count.
#include "travkit/core/range_reading.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "travkit/core/laser_scan.hpp"
#include "travkit/localization/likelihood_field.hpp"
#include "travkit/mapping/cloud_insertion.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/scan_insertion.hpp"
#include "travkit/pff/filter.hpp"
#include "travkit/pff/scan_conversion.hpp"

namespace {

using travkit::RangeReading;

constexpr float kMin = 0.5f;
constexpr float kMax = 4.0f;
constexpr float kInf = std::numeric_limits<float>::infinity();
const float kNaN = std::numeric_limits<float>::quiet_NaN();

struct Case {
  float r;
  RangeReading expected;
};

// Every boundary of the rule, and the values just either side of it.
std::vector<Case> boundary_cases() {
  return {{kMin, RangeReading::kHit},
          {std::nextafter(kMin, 0.0f), RangeReading::kTooClose},
          {std::nextafter(kMin, kInf), RangeReading::kHit},
          {std::nextafter(kMax, 0.0f), RangeReading::kHit},
          {kMax, RangeReading::kNoReturn},
          {std::nextafter(kMax, kInf), RangeReading::kNoReturn},
          {1e30f, RangeReading::kNoReturn},
          {kInf, RangeReading::kNoReturn},
          {-kInf, RangeReading::kTooClose},
          {kNaN, RangeReading::kInvalid},
          {-1.0f, RangeReading::kInvalid},
          {0.0f, RangeReading::kTooClose},
          {2.0f, RangeReading::kHit}};
}

travkit::LaserScan one_beam_scan(float r) {
  travkit::LaserScan scan;
  scan.angle_min = 0.0f;
  scan.angle_increment = 0.01f;
  scan.angle_max = 0.0f;
  scan.range_min = kMin;
  scan.range_max = kMax;
  scan.ranges = {r};
  return scan;
}

}  // namespace

TEST_CASE("range rule: every boundary reads as documented", "[core][range_reading]") {
  for (const Case& c : boundary_cases()) {
    INFO("r = " << c.r);
    CHECK(travkit::read_range(c.r, kMin, kMax) == c.expected);
    CHECK(travkit::is_hit(c.r, kMin, kMax) == (c.expected == RangeReading::kHit));
    CHECK(travkit::read_range(double(c.r), double(kMin), double(kMax)) == c.expected);
  }
  // range_max = +inf: every finite r >= range_min is a hit, +inf still no return.
  CHECK(travkit::read_range(1e30f, kMin, kInf) == RangeReading::kHit);
  CHECK(travkit::read_range(kInf, kMin, kInf) == RangeReading::kNoReturn);
  // NaN limits never make a hit.
  CHECK_FALSE(travkit::is_hit(2.0f, kNaN, kMax));
  CHECK_FALSE(travkit::is_hit(2.0f, kMin, kNaN));
}

TEST_CASE("range rule: limits are checked with a message", "[core][range_reading]") {
  CHECK_NOTHROW(travkit::check_range_limits(0.0f, kInf, "t"));
  CHECK_THROWS_WITH(travkit::check_range_limits(-0.1f, kMax, "t"), Catch::Contains("range_min"));
  CHECK_THROWS_WITH(travkit::check_range_limits(kNaN, kMax, "t"), Catch::Contains("range_min"));
  CHECK_THROWS_WITH(travkit::check_range_limits(kMin, kMin, "t"), Catch::Contains("range_max"));
  CHECK_THROWS_WITH(travkit::check_range_limits(kMin, kNaN, "t"), Catch::Contains("range_max"));
  travkit::LaserScan scan = one_beam_scan(1.0f);
  CHECK(scan.header_problem() == nullptr);
  scan.angle_increment = kNaN;
  CHECK_THROWS_WITH(scan.check_header("insert_scan"), Catch::Contains("insert_scan") && Catch::Contains("angle"));
  scan = one_beam_scan(1.0f);
  scan.intensities = {1.0f, 2.0f};
  CHECK_THROWS_WITH(scan.check_header("x"), Catch::Contains("intensities"));
}

TEST_CASE("range rule: every block agrees at every boundary", "[core][range_reading]") {
  for (const Case& c : boundary_cases()) {
    INFO("r = " << c.r);
    const bool hit = c.expected == RangeReading::kHit;
    const travkit::LaserScan scan = one_beam_scan(c.r);
    CHECK(scan.is_hit(c.r) == hit);
    CHECK(scan.reading(c.r) == c.expected);

    // PFF's ScanVector keeps exactly the hits.
    const std::vector<float> vector = travkit::pff::to_scan_vector(scan, 1.0f);
    CHECK((vector[0] != 0.0f) == hit);

    // Scan insertion: a hit marks its end cell, a no-return beam only clears,
    // the rest is ignored.
    travkit::mapping::OccupancyGrid grid(200, 200, 0.05, {-5.0, -5.0, 0.0});
    const travkit::mapping::InsertionStats stats = travkit::mapping::insert_scan(grid, scan, {0.0, 0.0, 0.0});
    CHECK(stats.beams_hit == (hit ? 1u : 0u));
    CHECK(stats.beams_cleared == (c.expected == RangeReading::kNoReturn ? 1u : 0u));
    CHECK(stats.beams_ignored == (c.expected == RangeReading::kTooClose || c.expected == RangeReading::kInvalid ? 1u : 0u));
    bool any_occupied = false;
    for (int j = 0; j < grid.height(); ++j) {
      for (int i = 0; i < grid.width(); ++i) any_occupied |= grid.state(i, j) == travkit::CellState::kOccupied;
    }
    CHECK(any_occupied == hit);

    // mark_hits marks only hits.
    travkit::mapping::OccupancyGrid marked(200, 200, 0.05, {-5.0, -5.0, 0.0});
    const std::size_t updates = travkit::mapping::mark_hits(marked, scan, {0.0, 0.0, 0.0}, [](std::size_t) { return true; });
    CHECK((updates > 0) == hit);

    // The likelihood field scores only hits.
    travkit::localization::LikelihoodFieldParams lf_params;
    lf_params.max_range_m = 30.0;  // above the scan's range_max: the scan's limit rules
    const travkit::localization::LikelihoodField field(grid, lf_params);
    std::vector<travkit::localization::BeamEndpoint> endpoints;
    field.endpoints(scan, {0.0, 0.0, 0.0}, endpoints);
    CHECK(endpoints.size() == (hit ? 1u : 0u));
  }
}

TEST_CASE("range rule: PFF never writes a range at or beyond range_max", "[core][range_reading][pff]") {
  travkit::pff::PffParams params = travkit::pff::PffParams::with_sensor_height(0.3f);
  params.range_max_m = 4.0f;
  params.robot_height_m = 0.5f;
  params.fov_deg = 360.0f;
  params.resolution_deg = 1.0f;
  travkit::pff::Filter filter(params);
  // Points at exactly range_max, just inside and just outside it, each in its own bin.
  const float inside = std::nextafter(4.0f, 0.0f);
  const std::vector<Eigen::Vector3f> cloud = {{4.0f, 0.0f, 0.0f}, {0.0f, inside, 0.0f}, {-4.5f, 0.0f, 0.0f}};
  const travkit::LaserScan& scan = filter.process(cloud, 0.0);
  std::size_t hits = 0;
  for (const float r : scan.ranges) {
    CHECK(travkit::read_range(r, scan.range_min, scan.range_max) != RangeReading::kTooClose);
    if (scan.is_hit(r)) ++hits;
    CHECK_FALSE((std::isfinite(r) && r >= scan.range_max && r < scan.range_max + 0.5f));
  }
  CHECK(hits <= 1u);  // only the point inside may be a hit (its root may round up to range_max)
  CHECK(filter.stats().dropped_range >= 2u);
}

TEST_CASE("range rule: PFF's fixed wall must lie inside the range", "[core][range_reading][pff]") {
  travkit::pff::PffParams params;
  params.fixed_wall_distance_m = params.range_max_m;
  CHECK_THROWS_WITH(params.validate(), Catch::Contains("fixed_wall_distance_m"));
}

TEST_CASE("range rule: cloud insertion keeps points below range_max only", "[core][range_reading][mapping]") {
  travkit::mapping::CloudBandParams params;
  params.range_max_m = 4.0f;
  travkit::mapping::CloudBandInserter inserter(params);
  travkit::mapping::OccupancyGrid grid(200, 200, 0.05, {-5.0, -5.0, 0.0});
  const float inside = std::nextafter(4.0f, 0.0f) - 1e-3f;
  const std::vector<Eigen::Vector3f> cloud = {{4.0f, 0.0f, 0.2f}, {0.0f, inside, 0.2f}, {-4.5f, 0.0f, 0.2f}};
  const travkit::mapping::CloudInsertionStats stats = inserter.insert(grid, cloud, travkit::Pose3::Identity());
  CHECK(stats.points_in_band == 1u);
  CHECK(stats.points_ignored == 2u);
  // A pose that is not finite is an error with a message.
  travkit::Pose3 bad = travkit::Pose3::Identity();
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(inserter.insert(grid, cloud, bad), Catch::Contains("T_map_sensor"));
}
