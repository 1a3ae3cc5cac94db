// Paper 001 Sec. V-E and VI in the simulator: a walk of 18 changes of floor
// in 31 minutes through a three-floor building (stairs and a lift), mapped
// with a barometer and a 2D LiDAR into one map per floor. Prints each
// floor's scores against its level's truth, every change of floor with its
// link, and writes one picture per floor and the floor-map files.
//
//   building_floors [--out DIR] [--seed N] [--steps N] [--scan-period S]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "cli.hpp"
#include "map_pictures.hpp"
#include "output_dir.hpp"
#include "png_writer.hpp"
#include "experiments/building_floors.hpp"
#include "experiments/building_floors_scoring.hpp"
#include "travkit/mapping/floor_map_files.hpp"
#include "travkit/sim/building.hpp"
#include "travkit/sim/building_route.hpp"

namespace {

using travkit_examples::MapPicture;

constexpr const char* kHelp = R"(usage: building_floors [options]

Walks a simulated three-floor building (a stairwell with two flights per
storey and a lift) on paper 001's pattern: 18 changes of floor in about 31
minutes, a tour of a room on each stay. A simulated barometer (10 Hz, 3 Pa
noise, 1 Pa steps, 1 hPa/h drift, two runs of missing samples) feeds the
barometric floor estimator, its estimates and the true planar pose feed
FloorMapSet, and a 2D LiDAR (360 deg, 8 m, 0.25 m up) cast into the scene
of the floor it is on feeds FloorMapSet::insert_scan. Prints each floor's
map against its level's truth (Table IV's measures), the same maps against
the other levels and one grid holding every scan (the failure the floors
prevent), every change of floor with its report and link, and writes:

  DIR/floor_<id>.png   each floor's map: free white, occupied black, unknown
                       grey, the walk on it blue, link ends as squares
                       (stairs orange, lift magenta), the true places green
  DIR/one_grid.png     every scan in one grid
  DIR/building.yaml    write_floor_maps: the index, floor_<id>.yaml/.pgm

  --out DIR            output folder (default demo-output/building)
  --seed N             barometer seed (default 1); the LiDAR noise seed is the same
  --steps N            only the first N changes of floor, in [1, 18] (default 18)
  --scan-period S      seconds between inserted scans, in [0.05, 10] (default 0.5)
)";

constexpr travkit::viz::Rgb kWalk{120, 160, 235};
constexpr travkit::viz::Rgb kStairs{240, 140, 20};
constexpr travkit::viz::Rgb kLift{200, 40, 200};
constexpr travkit::viz::Rgb kTruth{30, 170, 60};

void draw_square(MapPicture& picture, double x, double y, int half, travkit::viz::Rgb color) {
  const Eigen::Vector2i c = picture.pixel(x, y);
  for (int r = -half; r <= half; ++r) picture.draw_line({c.x() - half, c.y() + r}, {c.x() + half, c.y() + r}, color);
}

// The walk on `level`, one pose a second, split where it leaves the level.
void draw_walk(MapPicture& picture, const travkit::sim::BuildingRoute& route, int level) {
  std::vector<travkit::Pose2> piece;
  const auto flush = [&] {
    for (std::size_t k = 1; k < piece.size(); ++k) {
      picture.draw_line(picture.pixel(piece[k - 1].x, piece[k - 1].y), picture.pixel(piece[k].x, piece[k].y), kWalk);
    }
    piece.clear();
  };
  for (double t = 0.0; t < route.duration_s(); t += 1.0) {
    if (route.trace.level_at(t) == level) {
      piece.push_back(route.pose_at(t));
    } else {
      flush();
    }
  }
  flush();
}

const char* way(travkit::sim::MoveKind kind) { return kind == travkit::sim::MoveKind::kElevator ? "lift" : "stairs"; }

}  // namespace

int main(int argc, char** argv) {
  return travkit_examples::run_main("building_floors", travkit_examples::kPlainErrors, [&] {
    std::string out_dir = "demo-output/building";
    travkit::sim::BuildingRouteSpec route_spec;
    travkit::experiments::BuildingFloorsOptions options;
    bool help = false;
    travkit_examples::parse_flags(
        argc, argv, [&](const std::string& flag) { return help = flag == "--help" || flag == "-h"; },
        [](const std::string& flag) {
          return flag == "--out" || flag == "--seed" || flag == "--steps" || flag == "--scan-period";
        },
        [&](const std::string& flag, const std::string& value) {
          if (flag == "--out") out_dir = value;
          if (flag == "--seed") options.seed = route_spec.barometer.seed = travkit_examples::parse_seed(flag, value);
          if (flag == "--steps") route_spec.steps.resize(travkit_examples::parse_count(flag, value, 1, 18));
          if (flag == "--scan-period") {
            options.scan_period_s = double(travkit_examples::parse_in_range(flag, value, 0.05f, 10.0f));
          }
        });
    if (help) return travkit_examples::print_help(kHelp);
    travkit_examples::make_dirs(out_dir);

    const travkit::sim::Building building = travkit::sim::make_building();
    const travkit::sim::BuildingRoute route = travkit::sim::make_building_route(building, route_spec);
    const travkit::experiments::BuildingFloorsRun run =
        travkit::experiments::run_building_floors(building, route, options);
    const auto& st = run.maps.stats();
    std::printf("walk: %.1f min, %zu changes of floor, %zu pressure samples, %zu scans (%zu inserted, %zu refused "
                "between floors, %zu before the first floor)\n",
                route.duration_s() / 60.0, route.transitions.size(), run.pressure_samples, run.scans,
                st.scans_inserted, st.refused_on_stairs, st.refused_unknown);

    // Floors and their maps.
    const std::map<int, int> levels = travkit::experiments::levels_of_floors(run.maps, building, route_spec.start_level);
    const std::vector<travkit::experiments::FloorScore> scores =
        travkit::experiments::score_floors(run.maps, building, route_spec.start_level);
    const std::vector<travkit::mapping::OccupancyGrid> truths = travkit::experiments::building_truths(
        building, run.maps.floors().begin()->second.grid, travkit::experiments::BuildingScoreOptions{}.truth_band);
    travkit::mapping::TraversableAreaSolver solver;
    std::printf("\n%-8s %-5s %9s %9s %15s %9s %9s %10s %13s\n", "floor_id", "level", "height_m", "truth_m",
                "traversable_m2", "truth_m2", "vs_truth", "wrong_m2", "other_walls_m2");
    const auto row = [&](const std::string& id, int level, double h, double h_true,
                         const travkit::experiments::FloorScore& s) {
      const auto& m = s.table4;
      std::printf("%-8s %-5d %9s %9s %15.2f %9.2f %+8.1f%% %10.2f %13.2f\n", id.c_str(), level,
                  std::isnan(h) ? "-" : travkit_examples::number_text(std::round(h * 100.0) / 100.0).c_str(),
                  std::isnan(h_true) ? "-" : travkit_examples::number_text(h_true).c_str(), m.traversable_m2,
                  m.ground_truth_m2, 100.0 * (m.traversable_m2 - m.ground_truth_m2) / m.ground_truth_m2,
                  m.wrongly_traversable_m2, s.other_floor_walls_m2);
    };
    for (const auto& s : scores) row(std::to_string(s.floor_id), s.level, s.height_m, s.true_height_m, s);
    std::printf("-- the same maps scored as another level's, and every scan in one grid:\n");
    const double none = std::nan("");
    for (const auto& s : scores) {
      for (int level = 0; level < static_cast<int>(building.floors.size()); ++level) {
        if (level == s.level) continue;
        row(std::to_string(s.floor_id) + "?", level, none, none,
            travkit::experiments::score_floor_map(run.maps.find_floor(s.floor_id)->grid, truths, level, {}, solver));
      }
    }
    for (int level = 0; level < static_cast<int>(building.floors.size()); ++level) {
      row("one_grid", level, none, none, travkit::experiments::score_floor_map(run.single_grid, truths, level, {}, solver));
    }
    std::printf("wrong_m2: area a robot of radius 0.2 m reaches on the map that the truth calls blocked; other_walls_m2: "
                "occupied cells no wall of the level explains where another level has one\n");

    // Changes of floor.
    const std::vector<travkit::experiments::TransitionCheck> checks =
        travkit::experiments::check_transitions(run.maps, run.reported, route, levels);
    std::printf("\n%-7s %-5s %3s %9s %9s %8s %13s %11s %5s %12s\n", "way", "from", "to", "t_start_s", "d_start_s",
                "d_end_s", "trip_err_m", "reported", "link", "link_err_m");
    std::size_t found = 0;
    for (const auto& c : checks) {
      const auto& t = c.truth;
      if (c.report) {
        ++found;
        const auto& e = run.reported[*c.report];
        std::printf("%-7s %-5d %3d %9.1f %+9.1f %+8.1f %6.2f %6.2f %11s %5zu %5.2f %6.2f\n", way(t.kind), t.from_level,
                    t.to_level, t.t_start_s, e.t_start_s - t.t_start_s, e.t_end_s - t.t_end_s, c.trip_from_error_m,
                    c.trip_to_error_m,
                    e.kind == travkit::floors::TransitionKind::kElevator ? "elevator" : "stairs",
                    c.link.value_or(999), c.link_from_error_m, c.link_to_error_m);
      } else {
        std::printf("%-7s %-5d %3d %9.1f   missed\n", way(t.kind), t.from_level, t.to_level, t.t_start_s);
      }
    }
    std::printf("%zu of %zu changes reported; links: %zu (%zu created, %zu merged); d_*: the report's time minus the "
                "truth's; errors: planar distance of the trip's ends and of the nearest link of its way to the true places\n",
                found, checks.size(), run.maps.links().size(), st.links_created, st.links_merged);
    for (std::size_t k = 0; k < run.maps.links().size(); ++k) {
      const auto& l = run.maps.links()[k];
      std::printf("link %zu: %s floor %d (%.2f, %.2f) - floor %d (%.2f, %.2f), %zu trips, %+.2f m\n", k,
                  l.kind == travkit::floors::TransitionKind::kElevator ? "elevator" : "stairs", l.floor_a, l.pose_a.x,
                  l.pose_a.y, l.floor_b, l.pose_b.x, l.pose_b.y, l.traversals, l.height_change_m);
    }

    // Pictures and files.
    for (const auto& [id, floor] : run.maps.floors()) {
      MapPicture picture(floor.grid, 2);
      const int level = levels.at(id);
      if (level >= 0) draw_walk(picture, route, level);
      for (const Eigen::Vector2d& p : {travkit::sim::BuildingPlan::stairs_up(), travkit::sim::BuildingPlan::stairs_down(),
                                       travkit::sim::BuildingPlan::lift_car()}) {
        picture.draw_dot(picture.pixel(p.x(), p.y()), 3, kTruth);
      }
      for (const auto& end : run.maps.link_ends(id)) {
        draw_square(picture, end.pose.x, end.pose.y, 4,
                    end.kind == travkit::floors::TransitionKind::kElevator ? kLift : kStairs);
      }
      travkit_examples::write_png(out_dir + "/floor_" + std::to_string(id) + ".png", picture.image());
    }
    travkit_examples::write_png(out_dir + "/one_grid.png", MapPicture(run.single_grid, 2).image());
    travkit::mapping::write_floor_maps(run.maps, out_dir + "/building.yaml");
    std::printf("pictures and floor maps in %s\n", out_dir.c_str());
    return 0;
  });
}
