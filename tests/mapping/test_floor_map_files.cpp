#include "travkit/mapping/floor_map_files.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "count_grid.hpp"
#include "floor_events.hpp"

using travkit::LaserScan;
using travkit::Pose2;
using travkit::floors::TransitionKind;
using travkit::mapping::FloorMapSet;
using travkit::mapping::FloorMapSetParams;
using travkit::mapping::read_floor_maps;
using travkit::mapping::write_floor_maps;
using test_floors::arrival;
using test_floors::on_floor;

namespace {

std::filesystem::path fresh_dir(const char* name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "travkit_test_floor_map_files" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

LaserScan ring(float range) {
  LaserScan scan;
  scan.range_min = 0.1f;
  scan.range_max = 10.0f;
  scan.angle_min = -3.14159f;
  scan.angle_increment = 0.01f;
  scan.ranges.assign(628, range);
  return scan;
}

// Three floors: 0 and 2 joined by stairs (walked twice), 0 and 1 by an elevator.
FloorMapSet three_floors() {
  FloorMapSetParams p;
  p.width_cells = 120;
  p.height_cells = 80;
  p.resolution_m = 0.1;
  p.origin = {-6.0, -4.0, 0.25};
  FloorMapSet set(p);
  set.update(0.0, on_floor(0), Pose2{1.0, 2.0, 0.5});
  REQUIRE(set.insert_scan(ring(2.0f), Pose2{0.0, 0.0, 0.0}));
  set.update(10.0, arrival(0, 2, 0.0, 10.0, 6.4, TransitionKind::kStairs), Pose2{1.5, 2.0, 0.5});
  REQUIRE(set.insert_scan(ring(3.0f), Pose2{0.5, 0.0, 0.0}));
  set.update(20.0, arrival(2, 0, 10.0, 20.0, -6.2, TransitionKind::kStairs), Pose2{1.0, 2.5, 0.5});
  set.update(30.0, arrival(0, 1, 20.0, 30.0, 3.1, TransitionKind::kElevator), Pose2{-3.0, 0.0, 0.0});
  REQUIRE(set.insert_scan(ring(1.0f), Pose2{-3.0, 0.0, 0.0}));
  REQUIRE(set.floors().size() == 3);
  REQUIRE(set.links().size() == 2);
  REQUIRE(set.links()[0].traversals == 2);
  return set;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

}  // namespace

TEST_CASE("floor maps: write then read gives the same floors, cells and links", "[mapping][floor_map_files]") {
  const FloorMapSet saved = three_floors();
  const std::filesystem::path index = fresh_dir("round_trip") / "building.yaml";
  write_floor_maps(saved, index.string());
  CHECK(std::filesystem::exists(index.parent_path() / "floor_1.pgm"));
  const FloorMapSet loaded = read_floor_maps(index.string());

  REQUIRE(loaded.floors().size() == saved.floors().size());
  for (const auto& [id, floor] : saved.floors()) {
    const auto* other = loaded.find_floor(id);
    REQUIRE(other);
    CHECK(other->height_m == floor.height_m);
    REQUIRE(other->grid.width() == floor.grid.width());
    REQUIRE(other->grid.height() == floor.grid.height());
    CHECK(other->grid.resolution() == floor.grid.resolution());
    CHECK(other->grid.origin().yaw == floor.grid.origin().yaw);
    std::size_t differ = 0, occupied = 0;
    for (int j = 0; j < floor.grid.height(); ++j) {
      for (int i = 0; i < floor.grid.width(); ++i) {
        differ += other->grid.state(i, j) != floor.grid.state(i, j) ? 1 : 0;
        occupied += floor.grid.state(i, j) == travkit::CellState::kOccupied ? 1 : 0;
      }
    }
    CHECK(differ == 0);
    CHECK(occupied > 0);  // every floor holds a ring of wall: the comparison means something
  }
  REQUIRE(loaded.links().size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto &a = saved.links()[k], &b = loaded.links()[k];
    CHECK(b.floor_a == a.floor_a);
    CHECK(b.floor_b == a.floor_b);
    CHECK(b.kind == a.kind);
    CHECK(b.traversals == a.traversals);
    CHECK(b.pose_a.x == a.pose_a.x);
    CHECK(b.pose_a.y == a.pose_a.y);
    CHECK(b.pose_b.yaw == a.pose_b.yaw);
    CHECK(b.height_change_m == a.height_change_m);
    CHECK(b.last_t_end_s == a.last_t_end_s);
  }
  CHECK(loaded.links()[1].kind == TransitionKind::kElevator);
  CHECK(loaded.link_ends(2).size() == 1);
  CHECK_FALSE(loaded.current_floor());
  // The loaded set goes on mapping where it stopped once the estimator says where it is.
  FloorMapSet again = read_floor_maps(index.string());
  again.update(100.0, on_floor(2), Pose2{});
  CHECK(again.insert_scan(ring(2.5f), Pose2{}));
}

TEST_CASE("floor maps in raw mode keep the cells' probabilities", "[mapping][floor_map_files]") {
  const FloorMapSet saved = three_floors();
  const std::filesystem::path index = fresh_dir("raw") / "index.yaml";
  write_floor_maps(saved, index.string(), travkit::mapping::MapMode::kRaw);
  const FloorMapSet loaded = read_floor_maps(index.string());
  REQUIRE(loaded.floors().size() == saved.floors().size());
  std::size_t known = 0;
  float worst = 0.0f;
  for (const auto& [id, floor] : saved.floors()) {
    const auto& back = loaded.find_floor(id)->grid;
    for (int j = 0; j < floor.grid.height(); ++j) {
      for (int i = 0; i < floor.grid.width(); ++i) {
        REQUIRE(back.observed(i, j) == floor.grid.observed(i, j));
        if (!floor.grid.observed(i, j)) continue;
        ++known;
        worst = std::max(worst, std::abs(back.probability(i, j) - floor.grid.probability(i, j)));
      }
    }
  }
  CHECK(known > 100);
  CHECK(worst <= 0.005f + 1e-6f);
}

TEST_CASE("floor maps: a set of a user's grid type is written by the Grid concept", "[mapping][floor_map_files]") {
  FloorMapSetParams p;
  p.width_cells = 64;
  p.height_cells = 48;
  p.resolution_m = 0.125;
  p.origin = {-4.0, -3.0, 0.0};
  travkit::mapping::BasicFloorMapSet<test_grids::CountGrid> set(p, [](const FloorMapSetParams& q, int) {
    return test_grids::CountGrid(q.width_cells, q.height_cells, float(q.resolution_m), q.origin);
  });
  set.update(0.0, on_floor(0), Pose2{});
  REQUIRE(set.insert_scan(ring(2.0f), Pose2{}));
  set.update(10.0, arrival(0, 1, 0.0, 10.0, 3.0), Pose2{0.5, 0.5, 0.0});
  REQUIRE(set.insert_scan(ring(1.0f), Pose2{0.5, 0.5, 0.0}));
  const std::filesystem::path index = fresh_dir("count_grid") / "index.yaml";
  write_floor_maps(set, index.string());

  const FloorMapSet loaded = read_floor_maps(index.string());
  REQUIRE(loaded.floors().size() == 2);
  REQUIRE(loaded.links().size() == 1);
  for (const auto& [id, floor] : set.floors()) {
    const auto* other = loaded.find_floor(id);
    REQUIRE(other);
    CHECK(other->height_m == floor.height_m);
    const travkit::GridThresholds own = travkit::grid_thresholds(floor.grid);
    std::size_t differ = 0, occupied = 0;
    for (int j = 0; j < p.height_cells; ++j) {
      for (int i = 0; i < p.width_cells; ++i) {
        const travkit::CellState s = travkit::cell_state(floor.grid, i, j, own);
        differ += other->grid.state(i, j) != s ? 1 : 0;
        occupied += s == travkit::CellState::kOccupied ? 1 : 0;
      }
    }
    CHECK(differ == 0);
    CHECK(occupied > 0);
  }
}

TEST_CASE("floor maps: an empty set round-trips", "[mapping][floor_map_files]") {
  const std::filesystem::path index = fresh_dir("empty") / "index.yaml";
  write_floor_maps(FloorMapSet(), index.string());
  const FloorMapSet loaded = read_floor_maps(index.string());
  CHECK(loaded.floors().empty());
  CHECK(loaded.links().empty());
}

TEST_CASE("floor maps: a missing map, floors of another resolution or a bad index are errors naming the file",
          "[mapping][floor_map_files]") {
  const std::filesystem::path dir = fresh_dir("broken");
  const std::filesystem::path index = dir / "index.yaml";
  write_floor_maps(three_floors(), index.string());
  const std::string good = read_text(index);

  SECTION("a floor's PGM is missing") {
    std::filesystem::remove(dir / "floor_2.pgm");
    CHECK_THROWS_WITH(read_floor_maps(index.string()),
                      Catch::Contains("index.yaml") && Catch::Contains("floor_2.pgm"));
  }
  SECTION("a floor's map has another resolution") {
    std::string yaml = read_text(dir / "floor_1.yaml");
    const std::size_t at = yaml.find("resolution: ");
    REQUIRE(at != std::string::npos);
    yaml.replace(at, yaml.find('\n', at) - at, "resolution: 0.05");
    write_text(dir / "floor_1.yaml", yaml);
    CHECK_THROWS_WITH(read_floor_maps(index.string()),
                      Catch::Contains("floor_1.yaml") && Catch::Contains("resolution"));
  }
  SECTION("two floors with one id are never merged") {
    std::string text = good;
    text.replace(text.find("- id: 2"), 7, "- id: 0");
    write_text(index, text);
    CHECK_THROWS_WITH(read_floor_maps(index.string()), Catch::Contains("floor 0 exists already"));
  }
  SECTION("a link to an unknown floor or of an unknown kind") {
    std::string text = good;
    text.replace(text.find("to_floor: 1"), 11, "to_floor: 9");
    write_text(index, text);
    CHECK_THROWS_WITH(read_floor_maps(index.string()), Catch::Contains("unknown floor"));
    text = good;
    text.replace(text.find("kind: elevator"), 14, "kind: ladder");
    write_text(index, text);
    CHECK_THROWS_WITH(read_floor_maps(index.string()), Catch::Contains("kind"));
  }
  SECTION("not an index") {
    write_text(index, "image: floor_0.pgm\n");
    CHECK_THROWS_WITH(read_floor_maps(index.string()), Catch::Contains("travkit_floor_maps"));
    CHECK_THROWS_WITH(read_floor_maps((dir / "none.yaml").string()), Catch::Contains("none.yaml"));
  }
}
