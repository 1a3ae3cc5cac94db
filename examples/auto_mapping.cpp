// Auto-mapping (paper 003 Sec. 4.2) in the simulator: a robot with a 2D
// LiDAR maps the scene from its true pose, goes to the nearest frontier by
// path, and stops when no reachable frontier is left inside the valid area.
//
//   auto_mapping --scene sales_floor|office [--seed N] [--png-dir DIR]
//
// With --png-dir it writes step_NNN.png after every goal choice (map,
// frontier regions, goal, path so far) and final.png. The last line printed
// is always `coverage=<0..1> path_m=<m> goals=<n> time_s=<s>`, where time_s
// is the simulated mission time (path / speed + a dwell per goal reached).
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <sys/stat.h>

#include "cli.hpp"
#include "png_writer.hpp"
#include "travkit/exploration/exploration.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/sim/sim.hpp"

namespace {

namespace ex = travkit::exploration;
using travkit::viz::Rgb;
using travkit::viz::RgbImage;

constexpr int kScale = 2;  // pixels per cell side in the pictures

struct Options {
  std::string scene = "sales_floor";
  std::uint64_t seed = 1;
  std::string png_dir;
};

void print_usage() {
  std::puts("usage: auto_mapping --scene sales_floor|office [--seed N] [--png-dir DIR]");
}

Options parse(int argc, char** argv) {
  Options o;
  travkit_examples::parse_flags(
      argc, argv,
      [](const std::string& flag) {
        if (flag == "--help" || flag == "-h") {
          print_usage();
          std::exit(0);
        }
        return false;
      },
      [](const std::string& flag) { return flag == "--scene" || flag == "--seed" || flag == "--png-dir"; },
      [&](const std::string& flag, const std::string& value) {
        if (flag == "--scene") {
          if (value != "sales_floor" && value != "office") {
            throw travkit_examples::UsageError("--scene: '" + value + "' is not sales_floor or office");
          }
          o.scene = value;
        } else if (flag == "--seed") {
          o.seed = travkit_examples::parse_seed(flag, value);
        } else {
          o.png_dir = value;
        }
      });
  return o;
}

// Map pixel (col, row) of cell (i, j): +y up, kScale pixels per cell.
void paint_cell(RgbImage& image, int height_cells, int i, int j, Rgb color) {
  for (int dr = 0; dr < kScale; ++dr)
    for (int dc = 0; dc < kScale; ++dc) image.set(i * kScale + dc, (height_cells - 1 - j) * kScale + dr, color);
}

Eigen::Vector2i pixel_of(const ex::ClassifiedGrid& grid, const Eigen::Vector2d& world) {
  const Eigen::Vector2d g = grid.origin().inverse().transform(world) / grid.resolution();
  return {static_cast<int>(g.x() * kScale), static_cast<int>((grid.height() - g.y()) * kScale)};
}

void draw_polyline(RgbImage& image, const ex::ClassifiedGrid& grid, const std::vector<Eigen::Vector2d>& points,
                   bool closed, Rgb color) {
  for (std::size_t k = 0; k + 1 < points.size() + (closed ? 1 : 0); ++k) {
    const Eigen::Vector2i a = pixel_of(grid, points[k]), b = pixel_of(grid, points[(k + 1) % points.size()]);
    image.line(a.x(), a.y(), b.x(), b.y(), color);
  }
}

// The map (free white, occupied black, unknown grey), frontier regions
// (alternating blue / orange, centroid as a small dot), the valid area in
// green, the driven path in red and the chosen goal as a red dot.
RgbImage picture(const ex::ClassifiedGrid& map, const ex::FrontierSet& frontiers, const ex::ValidArea& area,
                 const std::vector<Eigen::Vector2d>& trajectory, const ex::GoalChoice* choice) {
  RgbImage image(map.width() * kScale, map.height() * kScale, travkit::viz::colors::kUnknownGrey);
  for (int j = 0; j < map.height(); ++j) {
    for (int i = 0; i < map.width(); ++i) {
      const ex::CellClass c = map.at(i, j);
      if (c == ex::CellClass::kOpen) paint_cell(image, map.height(), i, j, travkit::viz::colors::kWhite);
      if (c == ex::CellClass::kOccupied) paint_cell(image, map.height(), i, j, travkit::viz::colors::kBlack);
    }
  }
  for (std::size_t r = 0; r < frontiers.regions.size(); ++r) {
    const ex::FrontierRegion& region = frontiers.regions[r];
    const Rgb color = r % 2 == 0 ? travkit::viz::colors::kBlue : travkit::viz::colors::kOrange;
    for (std::size_t k = 0; k < region.cell_count; ++k) {
      const Eigen::Vector2i cell = map.cell_of(frontiers.cells_of(region)[k]);
      paint_cell(image, map.height(), cell.x(), cell.y(), color);
    }
    const Eigen::Vector2i c = pixel_of(map, region.centroid_m);
    image.dot(c.x(), c.y(), 1, color);
  }
  draw_polyline(image, map, area.vertices(), true, travkit::viz::colors::kGreen);
  draw_polyline(image, map, trajectory, false, travkit::viz::colors::kRed);
  if (choice && choice->goal) {
    const Eigen::Vector2i g = pixel_of(map, choice->goal->position_m);
    image.dot(g.x(), g.y(), 4, travkit::viz::colors::kRed);
  }
  if (!trajectory.empty()) {
    const Eigen::Vector2i p = pixel_of(map, trajectory.back());
    image.dot(p.x(), p.y(), 3, travkit::viz::colors::kBlack);
  }
  return image;
}

std::string step_name(const std::string& dir, std::size_t step) {
  char name[32];
  std::snprintf(name, sizeof name, "/step_%03zu.png", step);
  return dir + name;
}

}  // namespace

int main(int argc, char** argv) {
  return travkit_examples::run_main("auto_mapping", travkit_examples::kPlainErrors, [&] {
    const Options options = parse(argc, argv);
    const travkit::sim::SceneWithInfo info =
        options.scene == "office" ? travkit::sim::office_scene() : travkit::sim::sales_floor_scene();
    // The paper's green polygon: the floor inside the walls.
    const ex::ValidArea area = ex::ValidArea::rectangle(info.area.x_min, info.area.x_max, info.area.y_min,
                                                        info.area.y_max);
    const ex::SimExplorationParams params;
    // Fail before the run, not at the first picture, when the directory cannot be made.
    if (!options.png_dir.empty() && ::mkdir(options.png_dir.c_str(), 0755) != 0 && errno != EEXIST) {
      throw travkit_examples::UsageError("--png-dir: cannot create '" + options.png_dir + "': " + std::strerror(errno));
    }
    std::size_t step = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const ex::SimExplorationResult result = ex::explore_scene(
        info.scene, info.area, info.robot_start, area, params, options.seed, [&](const ex::ExplorationSnapshot& s) {
          std::printf("goal %zu: %s\n", step, s.choice.explanation.c_str());
          if (!options.png_dir.empty()) {
            ex::ClassifiedGrid map;
            ex::classify(s.map, map);
            travkit_examples::write_png(step_name(options.png_dir, step),
                                        picture(map, s.detector.frontiers(), area, s.trajectory_m, &s.choice));
          }
          ++step;
        });
    const double compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const ex::ClassifiedGrid truth =
        ex::ground_truth_map(info.scene, result.classified, area, double(params.lidar.mount_height_m),
                             double(params.lidar.mount_height_m));
    const ex::Coverage cov =
        ex::coverage(result.classified, truth, {info.robot_start.x, info.robot_start.y}, params.robot_radius_m);
    std::printf("end: %s after %zu scans, %zu replans, %zu blacklisted, computed in %.2f s\n",
                ex::to_string(result.end), result.scans, result.replans, result.blacklisted, compute_s);
    std::printf("reachable free area %.2f m^2, covered %zu of %zu cells\n", cov.reachable_m2, cov.covered_cells,
                cov.reachable_cells);
    if (options.scene == "sales_floor") {
      for (const char* name : {"lingerie_table", "rack_1", "rack_2", "island_rack"}) {
        if (const auto e = ex::obstacle_error(info.scene, result.classified, name)) {
          std::printf("obstacle %s: error %.3f m (%zu cells, mapped at %.2f, %.2f)\n", name, e->error_m, e->cells,
                      e->mapped_center_m.x(), e->mapped_center_m.y());
        } else {
          std::printf("obstacle %s: not in the map\n", name);
        }
      }
    }
    if (!options.png_dir.empty()) {
      travkit_examples::write_png(options.png_dir + "/final.png",
                                  picture(result.classified, {}, area, result.trajectory_m, nullptr));
    }
    std::printf("coverage=%.4f path_m=%.2f goals=%zu time_s=%.1f\n", cov.fraction(), result.path_m,
                result.goals_m.size(), result.time_s);
    return result.ended_by_itself() ? 0 : 1;
  });
}
