#include "travkit/mapping/map_file.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "travkit/mapping/scan_insertion.hpp"

using travkit::mapping::CellState;
using travkit::mapping::MapFile;
using travkit::mapping::read_map;
using travkit::mapping::read_map_yaml;

namespace {

const std::string kData = TRAVKIT_TEST_DATA_DIR;

std::filesystem::path temp_dir() {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "travkit_test_map_file";
  std::filesystem::create_directories(dir);
  return dir;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

const std::string kGoodKeys = "resolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

}  // namespace

TEST_CASE("the Willow Garage map reads with its YAML metadata", "[mapping][map_file]") {
  const MapFile map = read_map(kData + "/willow-2010-02-18-0.10.yaml");
  REQUIRE(map.grid.width() == 566);
  REQUIRE(map.grid.height() == 608);
  REQUIRE(map.grid.resolution() == Approx(0.1));
  REQUIRE(map.metadata.origin.x == 0.0);
  REQUIRE(map.metadata.origin.y == 0.0);
  REQUIRE(map.metadata.origin.yaw == 0.0);
  REQUIRE_FALSE(map.metadata.negate);
  REQUIRE(map.metadata.mode == travkit::mapping::MapMode::kTrinary);
  // Classify the pixels independently with map_server's rule and compare with
  // the grid's states. The file is mostly 254 (free) and 205 (unknown), but
  // it was edited by hand: 150 distinct values, few of them exactly 0.
  const travkit::io::GrayImage image = travkit::io::read_pnm_file(kData + "/willow-2010-02-18-0.10.pgm");
  std::size_t free_px = 0, occupied_px = 0, unknown_px = 0, mismatches = 0, v254 = 0, v205 = 0;
  for (std::uint32_t row = 0; row < image.height; ++row) {
    for (std::uint32_t col = 0; col < image.width; ++col) {
      const std::uint16_t v = image.at(row, col);
      const double p = (255.0 - v) / 255.0;
      const CellState expected = p > 0.65 ? CellState::kOccupied : p < 0.196 ? CellState::kFree : CellState::kUnknown;
      free_px += expected == CellState::kFree;
      occupied_px += expected == CellState::kOccupied;
      unknown_px += expected == CellState::kUnknown;
      v254 += v == 254;
      v205 += v == 205;
      mismatches += map.grid.state(int(col), int(image.height - 1 - row)) != expected;
    }
  }
  REQUIRE(free_px + occupied_px + unknown_px == 566u * 608u);
  REQUIRE(mismatches == 0);
  REQUIRE(v254 == 88758);
  REQUIRE(v205 == 224526);
  REQUIRE(free_px == 109207);     // an office floor, 254 and the light greys
  REQUIRE(occupied_px == 544);    // the darkest wall pixels
  REQUIRE(unknown_px == 566u * 608u - 109207u - 544u);
  const std::vector<std::int8_t> ros = map.grid.to_ros_values();
  REQUIRE(std::size_t(std::count(ros.begin(), ros.end(), 0)) == free_px);
  REQUIRE(std::size_t(std::count(ros.begin(), ros.end(), 100)) == occupied_px);
}

TEST_CASE("write_map then read_map preserves every state", "[mapping][map_file]") {
  const MapFile map = read_map(kData + "/willow-2010-02-18-0.10.yaml");
  travkit::mapping::OccupancyGrid grid(map.grid.width(), map.grid.height(), 0.1, travkit::Pose2{-12.5, 3.25, 0.5});
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      if (map.grid.state(i, j) == CellState::kFree) grid.set_probability(i, j, 0.0f);
      if (map.grid.state(i, j) == CellState::kOccupied) grid.set_probability(i, j, 1.0f);
    }
  }
  const std::filesystem::path yaml = temp_dir() / "round_trip.yaml";
  travkit::mapping::write_map(grid, yaml.string());
  const MapFile back = read_map(yaml.string());
  REQUIRE(back.metadata.image == "round_trip.pgm");
  REQUIRE(back.grid.resolution() == 0.1);
  REQUIRE(back.grid.origin().x == -12.5);
  REQUIRE(back.grid.origin().y == 3.25);
  REQUIRE(back.grid.origin().yaw == 0.5);
  REQUIRE(back.grid.to_ros_values() == map.grid.to_ros_values());
}

TEST_CASE("write_map in raw mode keeps each cell's probability to half a percent", "[mapping][map_file]") {
  travkit::mapping::OccupancyGrid grid(60, 40, 0.05, travkit::Pose2{-1.5, -1.0, 0.0});
  travkit::LaserScan scan;
  scan.range_min = 0.1f;
  scan.range_max = 5.0f;
  scan.angle_min = -1.0f;
  scan.angle_increment = 0.01f;
  scan.ranges.assign(200, 1.2f);
  // Evidence of every strength: one scan, then repeats over part of the arc.
  travkit::mapping::insert_scan(grid, scan, travkit::Pose2{});
  scan.ranges.resize(80);
  for (int k = 0; k < 3; ++k) travkit::mapping::insert_scan(grid, scan, travkit::Pose2{0.05, 0.0, 0.0});
  const std::filesystem::path yaml = temp_dir() / "raw_round_trip.yaml";
  travkit::mapping::write_map(grid, yaml.string(), travkit::mapping::MapMode::kRaw);
  const MapFile back = read_map(yaml.string());
  REQUIRE(back.metadata.mode == travkit::mapping::MapMode::kRaw);
  std::size_t known = 0, between = 0;
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      REQUIRE(back.grid.observed(i, j) == grid.observed(i, j));
      if (!grid.observed(i, j)) continue;
      ++known;
      REQUIRE(std::abs(back.grid.probability(i, j) - grid.probability(i, j)) <= 0.005f + 1e-6f);
      between += grid.state(i, j) == CellState::kUnknown ? 1 : 0;  // what trinary mode would lose
    }
  }
  CHECK(known > 500);
  CHECK(between > 20);
  CHECK_THROWS_WITH(travkit::mapping::write_map(grid, yaml.string(), travkit::mapping::MapMode::kScale),
                    Catch::Contains("kRaw"));
}

TEST_CASE("negate, scale and raw modes follow map_server", "[mapping][map_file]") {
  const std::filesystem::path dir = temp_dir();
  // One row, left to right: 0 (black), 205, 254, 100 (grey).
  write_text(dir / "row.pgm", std::string("P5\n4 1\n255\n") + char(0) + char(205) + char(254) + char(100));
  const auto read = [&](const std::string& extra) {
    return read_map_yaml("image: row.pgm\n" + kGoodKeys + extra, dir.string());
  };
  const MapFile trinary = read("");
  REQUIRE(trinary.grid.to_ros_values() == std::vector<std::int8_t>{100, -1, 0, -1});
  const MapFile negated = read_map_yaml(
      "image: row.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
      dir.string());
  REQUIRE(negated.grid.to_ros_values() == std::vector<std::int8_t>{0, 100, 100, -1});
  const MapFile scale = read("mode: scale\n");
  REQUIRE(scale.grid.state(3, 0) == CellState::kOccupied);  // 89.8 % is above the grid's 0.65
  REQUIRE(scale.grid.probability(3, 0) == Approx(0.99 * ((155.0 / 255.0) - 0.196) / (0.65 - 0.196)).epsilon(1e-4));
  const MapFile raw = read("mode: raw\n");
  REQUIRE(raw.grid.to_ros_values() == std::vector<std::int8_t>{0, -1, -1, 100});
}

TEST_CASE("malformed map files fail with clear messages", "[mapping][map_file]") {
  const std::filesystem::path dir = temp_dir();
  write_text(dir / "ok.pgm", "P5\n2 2\n255\n\xfe\xfe\xfe\xfe");
  write_text(dir / "truncated.pgm", "P5\n4 4\n255\n\xfe\xfe");
  write_text(dir / "magic.pgm", "P6\n2 2\n255\n............");
  write_text(dir / "huge.pgm", "P5\n100000 100000\n255\n\xfe");
  const auto read = [&](const std::string& text) { return read_map_yaml(text, dir.string()); };
  using Catch::Contains;
  REQUIRE_NOTHROW(read("image: ok.pgm # comment\n" + kGoodKeys));
  REQUIRE_THROWS_WITH(read(kGoodKeys), Contains("missing key 'image'"));
  REQUIRE_THROWS_WITH(read("image: ok.pgm\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.1\n"),
                      Contains("missing key 'resolution'"));
  REQUIRE_THROWS_WITH(read("image: ok.pgm\nresolution: 0.1\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.1\n"),
                      Contains("missing key 'origin'"));
  const auto with = [&](const std::string& key, const std::string& value) {
    std::string text = "image: ok.pgm\n" + kGoodKeys;
    const std::size_t at = text.find(key + ":");
    text.replace(at, text.find('\n', at) - at, key + ": " + value);
    return text;
  };
  REQUIRE_THROWS_WITH(read(with("resolution", "0")), Contains("resolution") && Contains("> 0"));
  REQUIRE_THROWS_WITH(read(with("resolution", "-0.05")), Contains("resolution"));
  REQUIRE_THROWS_WITH(read(with("resolution", "inf")), Contains("finite"));
  REQUIRE_THROWS_WITH(read(with("resolution", "abc")), Contains("resolution: 'abc' is not a number"));
  REQUIRE_THROWS_WITH(read(with("origin", "0, 0, 0")), Contains("origin must be a list"));
  REQUIRE_THROWS_WITH(read(with("origin", "[0, 0]")), Contains("exactly 3 numbers"));
  REQUIRE_THROWS_WITH(read(with("origin", "[0, nan, 0]")), Contains("origin values must be finite"));
  REQUIRE_THROWS_WITH(read(with("negate", "maybe")), Contains("negate must be 0 or 1"));
  REQUIRE_THROWS_WITH(read(with("occupied_thresh", "1.5")), Contains("thresholds must be in [0, 1]"));
  REQUIRE_THROWS_WITH(read(with("free_thresh", "-0.1")), Contains("thresholds must be in [0, 1]"));
  REQUIRE_THROWS_WITH(read(with("free_thresh", "0.7")), Contains("free_thresh 0.7 must be < occupied_thresh"));
  REQUIRE_THROWS_WITH(read("image: ok.pgm\n" + kGoodKeys + "mode: fancy\n"), Contains("unknown mode 'fancy'"));
  REQUIRE_THROWS_WITH(read("image: ok.pgm\n" + kGoodKeys + "resolution: 0.2\n"), Contains("duplicate key"));
  REQUIRE_THROWS_WITH(read("image: ok.pgm\n" + kGoodKeys + "just text\n"), Contains("expected 'key: value'"));
  REQUIRE_THROWS_WITH(read("image: missing.pgm\n" + kGoodKeys),
                      Contains("missing.pgm") && Contains("cannot open"));
  REQUIRE_THROWS_WITH(read("image: truncated.pgm\n" + kGoodKeys),
                      Contains("truncated.pgm") && Contains("truncated"));
  REQUIRE_THROWS_WITH(read("image: magic.pgm\n" + kGoodKeys), Contains("magic.pgm") && Contains("magic P6"));
  REQUIRE_THROWS_WITH(read("image: huge.pgm\n" + kGoodKeys), Contains("huge.pgm") && Contains("exceed"));
  REQUIRE_THROWS_WITH(read_map((dir / "no_such.yaml").string()), Contains("cannot open") && Contains("no_such.yaml"));
}
