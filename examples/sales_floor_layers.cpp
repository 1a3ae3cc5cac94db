// Paper 003's multi-layer map in the simulated 17 m x 12 m sales floor: a
// 2D LiDAR layer and a depth-camera layer (PFF on the depth image) built at
// one pose, merged into the navigation layer, with each obstacle's position
// error as in the paper's Table 3.
//
//   sales_floor_layers [--out DIR] [--seed N] [--no-noise] [--fast]
#include <cstdio>
#include <string>

#include "cli.hpp"
#include "map_pictures.hpp"
#include "output_dir.hpp"
#include "png_writer.hpp"
#include "experiments/sales_floor_layers.hpp"
#include "travkit/sim/sales_floor_scene.hpp"

namespace {

constexpr const char* kHelp = R"(usage: sales_floor_layers [options]

Drives a simulated robot with a 2D LiDAR (0.25 m) and a Kinect (0.8 m,
pitched 15 deg down) around paper 003's mock sales floor, builds the LiDAR
layer, the depth layer (PFF on each depth image, h_r 1.2 m) and the merged
navigation layer, writes a picture of each and prints, per obstacle, how
much of its outline each layer holds and its position error.

  --out DIR     pictures: DIR/lidar_layer.png, depth_layer.png, navigation_layer.png (default demo-output/sales_floor)
  --seed N      noise seed (default 1)
  --no-noise    exact ranges
  --fast        320 x 240 depth images every 0.4 m (as the tests), instead of 640 x 480 every 0.2 m
)";

}  // namespace

int main(int argc, char** argv) {
  return travkit_examples::run_main("sales_floor_layers", travkit_examples::kPlainErrors, [&] {
    std::string out_dir = "demo-output/sales_floor";
    travkit::experiments::SalesFloorOptions options;
    bool help = false;
    travkit_examples::parse_flags(
        argc, argv,
        [&](const std::string& flag) {
          if (flag == "--help" || flag == "-h") return help = true;
          if (flag == "--no-noise") return !(options.noise = false);
          if (flag == "--fast") {
            options.camera_decimation = 2;
            options.scan_spacing_m = 0.4;
            return true;
          }
          return false;
        },
        [](const std::string& flag) { return flag == "--out" || flag == "--seed"; },
        [&](const std::string& flag, const std::string& value) {
          if (flag == "--out") out_dir = value;
          if (flag == "--seed") options.seed = travkit_examples::parse_seed(flag, value);
        });
    if (help) return travkit_examples::print_help(kHelp);
    travkit_examples::make_dirs(out_dir);
    const travkit::experiments::SalesFloorResult r =
        travkit::experiments::run_sales_floor_layers(travkit::sim::sales_floor_scene(), options);
    const travkit::viz::Rgb route_color{40, 90, 220};
    const auto save = [&](const travkit::mapping::OccupancyGrid& layer, const std::string& name) {
      travkit_examples::MapPicture picture(layer, 3);
      picture.draw_route(r.route, route_color);
      travkit_examples::write_png(out_dir + "/" + name, picture.image());
    };
    save(r.layers.lidar_layer(), "lidar_layer.png");
    save(r.layers.depth_layer(), "depth_layer.png");
    save(r.navigation, "navigation_layer.png");

    std::printf("%zu stops; per obstacle: outline share held, position error [m], size error, LiDAR | navigation\n",
                r.route.size());
    std::printf("%-22s %8s %8s %8s | %8s %8s %8s\n", "obstacle", "outline", "error_m", "size", "outline", "error_m",
                "size");
    for (const travkit::experiments::ObstacleRow& o : r.obstacles) {
      std::printf("%-22s %8.2f %8.3f %7.0f%% | %8.2f %8.3f %7.0f%%\n", o.name.c_str(), o.lidar.outline_fraction,
                  o.lidar.position_error_m, o.lidar.size_error_pct, o.navigation.outline_fraction,
                  o.navigation.position_error_m, o.navigation.size_error_pct);
    }
    std::printf("pictures in %s\n", out_dir.c_str());
    return 0;
  });
}
