// Paper 004's pipeline on a simulated room scan: 800 x 400 readings of the
// 1D LiDAR on two stepper motors -> Cartesian points -> the x1000 integer
// grid with duplicates merged -> the slice at 0.9 m -> a 2D navigation map,
// compared cell by cell with the scene's own slice.
//
//   stepper_slice [--out DIR] [--x M --y M --z M] [--height M] [--no-quantise]
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "cli.hpp"
#include "map_pictures.hpp"
#include "output_dir.hpp"
#include "png_writer.hpp"
#include "travkit/mapping/stepper_slice_map.hpp"
#include "travkit/sim/ground_truth_grid.hpp"
#include "travkit/sim/paper000_scenes.hpp"
#include "travkit/sim/stepper_lidar_sim.hpp"

namespace {

constexpr const char* kHelp = R"(usage: stepper_slice [options]

Simulates paper 004's scan of a furnished room (the office scene) with the
two-stepper 1D LiDAR, 800 azimuth x 400 elevation steps, and builds the 2D
map of the slice at the robot's height. Prints the scan plan, the time of
each stage and the agreement with the scene's slice, and writes
DIR/slice_map.png and DIR/slice_truth.png.

  --out DIR        default demo-output/stepper
  --x M --y M      scanner position inside the room [m] (default 1.0 4.0, west side, facing east)
  --z M            scanner height above the floor, > 0 [m] (default 0.95)
  --height M       slice centre above the floor, > 0 [m] (default 0.90, the paper's robot height)
  --no-quantise    skip the integer grid
)";

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  return travkit_examples::run_main("stepper_slice", travkit_examples::kPlainErrors, [&] {
    std::string out_dir = "demo-output/stepper";
    double x = 1.0, y = 4.0, z = 0.95;
    travkit::mapping::SliceParams slice;
    bool help = false;
    travkit_examples::parse_flags(
        argc, argv,
        [&](const std::string& flag) {
          if (flag == "--help" || flag == "-h") return help = true;
          if (flag == "--no-quantise") return !(slice.quantise = false);
          return false;
        },
        [](const std::string& flag) {
          return flag == "--out" || flag == "--x" || flag == "--y" || flag == "--z" || flag == "--height";
        },
        [&](const std::string& flag, const std::string& value) {
          if (flag == "--out") out_dir = value;
          if (flag == "--x") x = double(travkit_examples::parse_float(flag, value));
          if (flag == "--y") y = double(travkit_examples::parse_float(flag, value));
          if (flag == "--z") z = double(travkit_examples::parse_positive(flag, value));
          if (flag == "--height") slice.height_m = travkit_examples::parse_positive(flag, value);
        });
    if (help) return travkit_examples::print_help(kHelp);
    const travkit::sim::SceneWithInfo room = travkit::sim::office_scene();
    const travkit::sim::Rect& area = room.area;
    if (!(x >= area.x_min && x <= area.x_max && y >= area.y_min && y <= area.y_max)) {
      throw travkit_examples::UsageError(
          "--x, --y: (" + travkit_examples::number_text(x) + ", " + travkit_examples::number_text(y) +
          ") is outside the office, [" + travkit_examples::number_text(area.x_min) + ", " +
          travkit_examples::number_text(area.x_max) + "] x [" + travkit_examples::number_text(area.y_min) + ", " +
          travkit_examples::number_text(area.y_max) + "] m");
    }
    travkit_examples::make_dirs(out_dir);
    const travkit::sensors::StepperLidarParams scanner;
    const travkit::sensors::ScanPlan plan = travkit::sensors::plan_scan(scanner);
    std::printf("scan plan: %llu readings, %.0f s (%.1f min) on the robot, %.4f x %.4f deg\n",
                static_cast<unsigned long long>(plan.readings), plan.scan_time_s, plan.scan_time_s / 60.0,
                plan.azimuth_resolution_deg, plan.elevation_resolution_deg);
    const travkit::sensors::StepperLidar lidar(scanner);
    const travkit::Pose3d T_map_sensor = travkit::make_pose<double>(x, y, z);
    std::vector<travkit::sensors::StepperReading> readings;
    auto t0 = std::chrono::steady_clock::now();
    travkit::sim::simulate_stepper_scan(room.scene, T_map_sensor, lidar, nullptr, readings);
    std::printf("simulated the scan in %.2f s\n", seconds_since(t0));

    // One scan makes the map: a single miss must make a cell free.
    travkit::mapping::LogOddsParams one_shot;
    one_shot.miss = 0.15f;
    travkit::mapping::OccupancyGrid map = travkit::sim::grid_covering(room.area, 0.05, 0.5, one_shot);
    travkit::mapping::StepperSliceMapper mapper(lidar, slice);
    t0 = std::chrono::steady_clock::now();
    const travkit::mapping::SliceMapStats stats = mapper.build(readings, T_map_sensor, map);
    const double pipeline_s = seconds_since(t0);
    std::printf("pipeline: %zu readings, %zu valid, %zu points after the integer grid (%zu merged), "
                "%zu slice cells, %zu free cells in %.1f ms\n",
                stats.readings, stats.valid_readings, stats.points, stats.duplicates, stats.insertion.obstacle_cells,
                stats.insertion.free_cells, pipeline_s * 1e3);

    travkit::mapping::OccupancyGrid truth = travkit::sim::grid_covering(room.area, 0.05, 0.5);
    travkit::sim::GroundTruthBand band;
    band.z_low_m = double(slice.height_m - 0.5f * slice.thickness_m);
    band.z_high_m = double(slice.height_m + 0.5f * slice.thickness_m);
    band.require_level_floor = false;
    band.samples_per_side = 1;
    travkit::sim::fill_ground_truth(room.scene, room.area, band, truth);
    std::size_t known = 0, agree = 0;
    for (int j = 0; j < map.height(); ++j) {
      for (int i = 0; i < map.width(); ++i) {
        if (map.state(i, j) == travkit::mapping::CellState::kUnknown ||
            truth.state(i, j) == travkit::mapping::CellState::kUnknown) {
          continue;
        }
        ++known;
        agree += map.state(i, j) == truth.state(i, j);
      }
    }
    std::printf("slice map vs the scene's slice: %zu cells mapped inside the room, %.1f%% agree\n", known,
                known ? 100.0 * double(agree) / double(known) : 0.0);
    travkit_examples::MapPicture map_picture(map, 4), truth_picture(truth, 4);
    map_picture.draw_dot(map_picture.pixel(x, y), 5, travkit::viz::Rgb{40, 90, 220});
    travkit_examples::write_png(out_dir + "/slice_map.png", map_picture.image());
    travkit_examples::write_png(out_dir + "/slice_truth.png", truth_picture.image());
    std::printf("pictures in %s\n", out_dir.c_str());
    return 0;
  });
}
