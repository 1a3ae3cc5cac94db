#include "travkit/sensors/vlp16.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"

namespace {
using travkit::deg_to_rad;
using travkit::sensors::Vlp16Geometry;
using travkit::sensors::Vlp16Params;

std::string read_calibration() {
  std::ifstream file(TRAVKIT_TEST_DATA_DIR "/vlp16_calibration.yaml");
  REQUIRE(file.good());
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// The same content in one-line flow style, as velodyne_pointcloud writes it.
std::string flow_style_calibration(double rot_correction_of_laser_5) {
  std::ostringstream text;
  text << "# generated\nlasers:\n";
  for (int id = 0; id < 16; ++id) {
    const double deg = id % 2 == 0 ? id - 15.0 : double(id);
    text << "- {dist_correction: 0.0, laser_id: " << id << ", rot_correction: "
         << (id == 5 ? rot_correction_of_laser_5 : 0.0) << ", vert_correction: " << deg_to_rad(deg)
         << ", vert_offset_correction: 0.0}\n";
  }
  text << "num_lasers: 16\ndistance_resolution: 0.002\n";
  return text.str();
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}
}  // namespace

TEST_CASE("VLP-16 calibration file: 16 lasers, -15..15 deg, firing order by laser id", "[sensors][vlp16]") {
  const Vlp16Geometry geometry = Vlp16Geometry::from_calibration_yaml(read_calibration());
  const Vlp16Geometry nominal = Vlp16Geometry::default_geometry();
  CHECK(Vlp16Geometry::Corrections().size() == 16);
  CHECK(geometry.distance_resolution_m() == Approx(0.002));
  // Firing order: id 0 = -15, id 1 = +1, id 2 = -13, id 3 = +3, ..., id 15 = +15.
  const double expected_deg[16] = {-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15};
  for (std::size_t id = 0; id < 16; ++id) {
    CHECK(geometry.elevation_rad(id) == Approx(deg_to_rad(expected_deg[id])).margin(1e-6));
    CHECK(nominal.elevation_rad(id) == Approx(geometry.elevation_rad(id)).margin(1e-6));
    CHECK(geometry.laser(id).rot_correction_rad == 0.0);
    CHECK(geometry.laser(id).dist_correction_m == 0.0);
  }
  // Rings sort by elevation: ring r sits at -15 + 2 r deg.
  for (std::size_t ring = 0; ring < 16; ++ring) {
    CHECK(geometry.ring_elevation_rad(ring) == Approx(deg_to_rad(-15.0 + 2.0 * double(ring))).margin(1e-6));
    CHECK(geometry.ring_of_laser(geometry.laser_of_ring(ring)) == ring);
  }
  CHECK(geometry.laser_of_ring(0) == 0);
  CHECK(geometry.laser_of_ring(8) == 1);   // +1 deg
  CHECK(geometry.ring_of_laser(14) == 7);  // -1 deg
  CHECK(geometry.laser_of_ring(15) == 15);
}

TEST_CASE("VLP-16 beam directions are unit vectors at the laser's elevation", "[sensors][vlp16]") {
  const Vlp16Geometry geometry = Vlp16Geometry::default_geometry();
  const float c = std::cos(deg_to_rad(15.f)), s = std::sin(deg_to_rad(15.f));
  CHECK((geometry.direction(15, 0.f) - Eigen::Vector3f(c, 0.f, s)).norm() < 1e-6f);
  CHECK((geometry.direction(0, travkit::kPi<float> / 2) - Eigen::Vector3f(0.f, c, -s)).norm() < 1e-6f);
  for (std::size_t id = 0; id < 16; ++id) CHECK(geometry.direction(id, 1.3f).norm() == Approx(1.f));

  // rot_correction turns the beam about z by the same angle.
  const Vlp16Geometry rotated = Vlp16Geometry::from_calibration_yaml(flow_style_calibration(0.1));
  CHECK((rotated.direction(5, 0.2f) - geometry.direction(5, 0.3f)).norm() < 1e-6f);
  CHECK((rotated.direction(4, 0.2f) - geometry.direction(4, 0.2f)).norm() < 1e-6f);
}

TEST_CASE("VLP-16 flow-style calibration parses like the block style", "[sensors][vlp16]") {
  const Vlp16Geometry block = Vlp16Geometry::from_calibration_yaml(read_calibration());
  const Vlp16Geometry flow = Vlp16Geometry::from_calibration_yaml(flow_style_calibration(0.0));
  for (std::size_t id = 0; id < 16; ++id) CHECK(flow.elevation_rad(id) == Approx(block.elevation_rad(id)));
}

TEST_CASE("VLP-16 malformed calibration files throw with the reason", "[sensors][vlp16]") {
  using Catch::Contains;
  const std::string good = read_calibration();
  const auto parse = [](const std::string& text) { return Vlp16Geometry::from_calibration_yaml(text); };
  REQUIRE_THROWS_WITH(parse(""), Contains("no 'lasers:' list"));
  REQUIRE_THROWS_WITH(parse(replace_once(good, "lasers:", "beams:")), Contains("no 'lasers:' list"));
  REQUIRE_THROWS_WITH(parse(replace_once(good, "laser_id: 3,", "laser_id: 2,")), Contains("duplicate laser_id 2"));
  REQUIRE_THROWS_WITH(parse(replace_once(good, "vert_correction: -0.2617993877991494", "vert_correction: abc")),
                      Contains("vert_correction = 'abc' is not a finite number"));
  REQUIRE_THROWS_WITH(parse(replace_once(good, "rot_correction: 0.0", "rot_correction: 0.0x")),
                      Contains("line 10: rot_correction = '0.0x'"));
  REQUIRE_THROWS_WITH(parse(replace_once(good, "laser_id: 7,", "")), Contains("laser_id missing"));
  REQUIRE_THROWS_WITH(parse(replace_once(good, "laser_id: 7,", "laser_id: 16,")),
                      Contains("not an integer in [0, 15]"));
  REQUIRE_THROWS_WITH(parse(replace_once(good, "laser_id: 7,", "laser_id: 6.5,")),
                      Contains("not an integer in [0, 15]"));
  REQUIRE_THROWS_WITH(parse(replace_once(good, "num_lasers: 16", "num_lasers: 15")),
                      Contains("num_lasers = 15 but the list has 16"));
  REQUIRE_THROWS_WITH(parse(replace_once(good, "distance_resolution: 0.002", "distance_resolution: fine")),
                      Contains("distance_resolution = 'fine'"));
  REQUIRE_THROWS_WITH(parse(replace_once(good, "focal_slope: 0.0,", "focal_slope 0.0,")),
                      Contains("expected 'key: value', got 'focal_slope 0.0'"));
  const std::string fifteen = good.substr(good.find("    - {", 10));
  REQUIRE_THROWS_WITH(parse("lasers:\n" + replace_once(fifteen, "num_lasers: 16", "")),
                      Contains("has 15 entries, a VLP-16 needs 16"));
  REQUIRE_THROWS_WITH(parse(good.substr(0, good.rfind('}'))), Contains("has no closing '}'"));
  REQUIRE_THROWS_WITH(parse(replace_once(good, "    }\n", "    }}\n")), Contains("unbalanced '}'"));
  REQUIRE_THROWS_WITH(parse(replace_once(good, "    }\n", "\n")), Contains("unbalanced '{'"));
}

TEST_CASE("VLP-16 points per revolution follow the azimuth resolution", "[sensors][vlp16]") {
  Vlp16Params params;
  REQUIRE_NOTHROW(params.validate());
  CHECK(travkit::sensors::azimuth_columns(params) == 1800);
  CHECK(travkit::sensors::points_per_revolution(params) == 28800);
  params.azimuth_resolution_deg = 0.1f;
  CHECK(travkit::sensors::points_per_revolution(params) == 57600);
  params.azimuth_resolution_deg = 0.4f;
  CHECK(travkit::sensors::points_per_revolution(params) == 14400);
}

TEST_CASE("Vlp16Params::validate names the field and its range", "[sensors][vlp16]") {
  using Catch::Contains;
  const auto with = [](auto change) {
    Vlp16Params p;
    change(p);
    return p;
  };
  REQUIRE_THROWS_WITH(with([](Vlp16Params& p) { p.azimuth_resolution_deg = 0.05f; }).validate(),
                      Contains("azimuth_resolution_deg = 0.05 must be in [0.1, 0.4]"));
  REQUIRE_THROWS_WITH(with([](Vlp16Params& p) { p.range_min_m = -1.f; }).validate(),
                      Contains("range_min_m = -1 must be in [0, range_max_m = 100)"));
  REQUIRE_THROWS_WITH(with([](Vlp16Params& p) { p.range_max_m = 200.f; }).validate(),
                      Contains("range_max_m = 200 must be in (range_min_m, 131.07]"));
  REQUIRE_THROWS_WITH(with([](Vlp16Params& p) { p.rotation_hz = 25.f; }).validate(),
                      Contains("rotation_hz = 25 must be in [5, 20]"));
}
