// Renders travkit's ready scenes for people to look at: a top view of each
// scene (heights of the first surface seen from above) and the cloud of a
// simulated VLP-16 at the scene's robot start, coloured by height.
//
//   render_scenes --out DIR
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <sys/stat.h>

#include "cli.hpp"
#include "png_writer.hpp"
#include "travkit/sim/sim.hpp"
#include "travkit/viz/viz.hpp"

namespace {

using travkit::viz::RgbImage;
using travkit::viz::TopView;

constexpr float kLowest = -1.0f;  // [m] colour ramp: stairwells blue ...
constexpr float kHighest = 2.0f;  // ... tall furniture red

TopView view_of(const travkit::sim::SceneWithInfo& info, double metres_per_pixel) {
  const travkit::sim::Rect area = info.scene.bounds().value_or(info.area);
  return TopView(area.x_min - 0.5, area.x_max + 0.5, area.y_min - 0.5, area.y_max + 0.5, metres_per_pixel);
}

void draw_robot(RgbImage& image, const TopView& view, const travkit::Pose2& pose) {
  const Eigen::Vector2i c = view.pixel(pose.x, pose.y);
  image.dot(c.x(), c.y(), 3, travkit::viz::colors::kBlack);
  const Eigen::Vector2i tip = view.pixel(pose.x + 0.5 * std::cos(pose.yaw), pose.y + 0.5 * std::sin(pose.yaw));
  image.line(c.x(), c.y(), tip.x(), tip.y(), travkit::viz::colors::kBlack);
}

// Heights seen from 5 m above, straight down: what a plan of the scene shows.
RgbImage top_view(const travkit::sim::SceneWithInfo& info) {
  const TopView view = view_of(info, 0.02);
  RgbImage image(view.width(), view.height(), travkit::viz::colors::kWhite);
  for (int row = 0; row < view.height(); ++row) {
    for (int col = 0; col < view.width(); ++col) {
      const Eigen::Vector2d w = view.world(col, row);
      const travkit::sim::Ray down{{w.x(), w.y(), 5.0}, {0.0, 0.0, -1.0}};
      if (const auto hit = info.scene.cast(down, 10.0)) {
        image.set(col, row, travkit::viz::height_color(float(hit->point.z()), kLowest, kHighest));
      }
    }
  }
  draw_robot(image, view, info.robot_start);
  return image;
}

// A VLP-16 0.45 m above the floor at the robot start.
RgbImage lidar_view(const travkit::sim::SceneWithInfo& info, std::size_t& points) {
  travkit::sim::Vlp16Simulator lidar(travkit::sensors::Vlp16Geometry::default_geometry(), travkit::sensors::Vlp16Params{},
                                     travkit::sim::RangeNoise::lidar_default(), 7);
  const travkit::Pose3d T_world_sensor = info.robot_start.to_pose3(0.45);
  std::vector<travkit::sim::LidarPoint> cloud;
  lidar.simulate(info.scene, T_world_sensor, cloud);
  points = cloud.size();
  const TopView view = view_of(info, 0.02);
  RgbImage image(view.width(), view.height(), travkit::viz::Rgb{250, 250, 250});
  for (const auto& p : cloud) {
    const Eigen::Vector3d w = T_world_sensor * Eigen::Vector3d(double(p.x), double(p.y), double(p.z));
    const Eigen::Vector2i px = view.pixel(w.x(), w.y());
    image.dot(px.x(), px.y(), 1, travkit::viz::height_color(float(w.z()), kLowest, kHighest));
  }
  draw_robot(image, view, info.robot_start);
  return image;
}

}  // namespace

int main(int argc, char** argv) {
  return travkit_examples::run_main("render_scenes", travkit_examples::kPlainErrors, [&] {
    std::string out = "demo-output/scenes";
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
        out = argv[++i];
      } else {
        std::fprintf(stderr, "usage: render_scenes [--out DIR]\n");
        return 2;
      }
    }
    ::mkdir(out.c_str(), 0755);
    for (const auto& info : {travkit::sim::fig6_static_scene(), travkit::sim::office_scene(),
                             travkit::sim::stairs_scene(), travkit::sim::sales_floor_scene()}) {
      std::size_t points = 0;
      travkit_examples::write_png(out + "/" + info.name + "_top.png", top_view(info));
      travkit_examples::write_png(out + "/" + info.name + "_vlp16.png", lidar_view(info, points));
      std::printf("%-12s %5zu objects, VLP-16 cloud of %zu points -> %s/%s_{top,vlp16}.png\n", info.name.c_str(),
                  info.scene.size(), points, out.c_str(), info.name.c_str());
    }
    return 0;
  });
}
