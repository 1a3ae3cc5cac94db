// Paper 000 Table IV reproduced in the simulator: maps of the office
// (Fig. 7) and the stairs room (Fig. 8) from a 2D LiDAR and from a VLP-16
// through PFF at three robot heights, their traversable areas against the
// 2D map and against the ground truth, one picture per map and a CSV.
//
//   table4 [--out DIR] [--csv FILE] [--scene office|stairs|all] [--seed N]
//          [--no-noise] [--robot-radius M] [--resolution M] [--vlp16-height M]
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "map_pictures.hpp"
#include "output_dir.hpp"
#include "png_writer.hpp"
#include "experiments/table4.hpp"
#include "travkit/sim/paper000_scenes.hpp"

namespace {

using travkit_examples::MapPicture;
using travkit_examples::UsageError;

constexpr const char* kHelp = R"(usage: table4 [options]

Drives a simulated robot along a fixed route through paper 000's office
(Fig. 7) and stairs room (Fig. 8), builds occupancy grids from a 2D LiDAR at
25 cm and from a VLP-16 through PFF for robot heights 25, 40 and 100 cm, and
prints each map's traversable area, its difference to the 2D map (Table IV)
and the ground-truth traversable area for that robot.

  --out DIR            pictures: DIR/<scene>_2d.png, DIR/<scene>_pff_h<cm>.png (default demo-output/table4)
  --csv FILE           the table as CSV (default DIR/../table4.csv)
  --scene NAME         office, stairs or all (default all)
  --seed N             noise seed (default 1)
  --no-noise           exact ranges
  --robot-radius M     inflate obstacles by M >= 0 metres before measuring (default 0, as the paper)
  --resolution M       map cell side, in [0.01, 1] [m] (default 0.05)
  --vlp16-height M     VLP-16 above the floor, PFF's h_f, > 0 [m] (default 0.25, as the paper)

Pictures: free white, occupied black, unknown grey; the region a robot of
radius 0.2 m reaches green, the part of it the truth says is blocked red
(where the robot would collide or fall), the route blue.
)";

constexpr travkit::viz::Rgb kRegion{150, 225, 150};
constexpr travkit::viz::Rgb kWrong{230, 40, 40};
constexpr travkit::viz::Rgb kRoute{40, 90, 220};

void draw(const travkit::experiments::Table4Result& result, const travkit::experiments::Table4Map& m,
          const std::string& path) {
  MapPicture picture(m.map, 4);
  std::vector<std::size_t> wrong;
  const auto w = static_cast<std::size_t>(m.map.width());
  picture.fill_cells(m.reached_cells, kRegion);
  for (const std::size_t c : m.reached_cells) {
    const int i = static_cast<int>(c % w), j = static_cast<int>(c / w);
    if (m.truth.state(i, j) != travkit::mapping::CellState::kFree) wrong.push_back(c);
  }
  picture.fill_cells(wrong, kWrong);
  picture.draw_route(result.route, kRoute);
  travkit_examples::write_png(path, picture.image());
}

}  // namespace

int main(int argc, char** argv) {
  return travkit_examples::run_main("table4", travkit_examples::kPlainErrors, [&] {
    std::string out_dir = "demo-output/table4", csv_path, scene_name = "all";
    travkit::experiments::Table4Options options;
    bool help = false;
    travkit_examples::parse_flags(
        argc, argv,
        [&](const std::string& flag) {
          if (flag == "--help" || flag == "-h") return help = true;
          if (flag == "--no-noise") return !(options.noise = false);
          return false;
        },
        [](const std::string& flag) {
          return flag == "--out" || flag == "--csv" || flag == "--scene" || flag == "--seed" ||
                 flag == "--robot-radius" || flag == "--resolution" || flag == "--vlp16-height";
        },
        [&](const std::string& flag, const std::string& value) {
          if (flag == "--out") out_dir = value;
          if (flag == "--csv") csv_path = value;
          if (flag == "--scene") scene_name = value;
          if (flag == "--seed") options.seed = travkit_examples::parse_seed(flag, value);
          using travkit_examples::parse_in_range;
          using travkit_examples::parse_non_negative;
          using travkit_examples::parse_positive;
          if (flag == "--robot-radius") options.robot_radius_m = double(parse_non_negative(flag, value));
          if (flag == "--resolution") options.resolution_m = double(parse_in_range(flag, value, 0.01f, 1.0f));
          if (flag == "--vlp16-height") options.vlp16_height_m = parse_positive(flag, value);
        });
    if (help) return travkit_examples::print_help(kHelp);
    if (scene_name != "all" && scene_name != "office" && scene_name != "stairs") {
      throw UsageError("--scene: '" + scene_name + "' is not office, stairs or all");
    }
    if (csv_path.empty()) {
      const std::size_t slash = out_dir.find_last_of('/');
      csv_path = (slash == std::string::npos ? std::string(".") : out_dir.substr(0, slash)) + "/table4.csv";
    }
    travkit_examples::make_dirs(out_dir);
    std::vector<travkit::sim::SceneWithInfo> scenes;
    if (scene_name != "stairs") scenes.push_back(travkit::sim::office_scene());
    if (scene_name != "office") scenes.push_back(travkit::sim::stairs_scene());

    std::ofstream csv(csv_path);
    if (!csv) throw UsageError("--csv: cannot write '" + csv_path + "'");
    csv << "scene,sensor,h_r_cm,traversable_m2,diff_vs_2d_pct,ground_truth_m2\n";
    std::printf("%-7s %-9s %6s %14s %12s %14s %9s %14s\n", "scene", "sensor", "h_r_cm", "traversable_m2",
                "diff_vs_2d", "ground_truth", "vs_truth", "wrong_m2(r)");
    for (const travkit::sim::SceneWithInfo& scene : scenes) {
      const travkit::experiments::Table4Result result = travkit::experiments::run_table4(scene, options);
      for (const travkit::experiments::Table4Map& m : result.maps) {
        const std::string h = m.h_r_cm ? std::to_string(*m.h_r_cm) : "";
        const std::string name = m.h_r_cm ? "pff_h" + h : "2d";
        draw(result, m, out_dir + "/" + scene.name + "_" + name + ".png");
        char row[256];
        std::snprintf(row, sizeof row, "%s,%s,%s,%.2f,%.2f,%.2f\n", scene.name.c_str(), m.sensor.c_str(), h.c_str(),
                      m.traversable_m2, m.diff_vs_2d_pct, m.ground_truth_m2);
        csv << row;
        const double vs_truth = 100.0 * (m.traversable_m2 - m.ground_truth_m2) / m.ground_truth_m2;
        std::printf("%-7s %-9s %6s %14.2f %11.2f%% %14.2f %+8.1f%% %14.2f\n", scene.name.c_str(),
                    m.h_r_cm ? "VLP16+PFF" : "2D LiDAR", h.c_str(), m.traversable_m2, m.diff_vs_2d_pct,
                    m.ground_truth_m2, vs_truth, m.wrongly_traversable_m2);
      }
    }
    std::printf("wrong_m2(r): area a robot of radius %.2f m reaches on the map that the truth calls blocked\n",
                options.region_radius_m);
    std::printf("pictures in %s, table in %s\n", out_dir.c_str(), csv_path.c_str());
    return 0;
  });
}
