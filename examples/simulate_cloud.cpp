// Writes what a simulated sensor sees in one of travkit's ready scenes, for
// pff_scan and other tools to read: a VLP-16 revolution at the scene's robot
// start as a cloud file, and, for comparison, a picture of the scan a 2D
// LiDAR at a given height takes from the same place (paper 000 Fig. 6
// top-right: at 25 cm it sees the chair's pole but not its base or the box).
//
//   simulate_cloud --scene NAME [--sensor-height M] [--seed N] [--out FILE.pcd|FILE.bin]
//                  [--lidar2d-png FILE.png] [--lidar2d-height M]
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli.hpp"
#include "png_writer.hpp"
#include "travkit/io/pcd_write.hpp"
#include "travkit/sim/sim.hpp"
#include "travkit/viz/viz.hpp"

namespace {

using travkit::viz::Rgb;
using travkit::viz::RgbImage;
using travkit::viz::TopView;

constexpr const char* kHelp = R"(usage: simulate_cloud --scene NAME [options]

Simulates sensors at the robot start of a ready scene (docs/simulator_scenes.md).

  --scene NAME          fig6_static, office, stairs or sales_floor (required)
  --sensor-height M     VLP-16 height above the floor [m] (default 0.40)
  --pose X,Y,YAW_DEG    put the robot here instead of the scene's robot start
                        (world frame [m], yaw [deg] counter-clockwise from +x)
  --seed N              noise seed (default 7)
  --out FILE            the VLP-16 revolution in the sensor frame (x forward, y left,
                        z up): FILE.pcd as binary PCD x y z, FILE.bin as KITTI
                        float32 x y z intensity
  --lidar2d-png FILE    top view of the scene (plan in pale colours by height) with
                        the hits of a Hokuyo UTM-30LX (270 deg, 0.25 deg) in black
  --lidar2d-height M    that 2D LiDAR's height above the floor [m] (default 0.25)
  -h, --help            this text

At least one of --out and --lidar2d-png is needed. Pictures are drawn in the
robot's frame at its start (x forward, 1 cm a pixel), like pff_scan's.
Exit status: 0 on success, 1 when a file cannot be written, 2 for bad arguments.
)";

using travkit_examples::ends_with;
using travkit_examples::UsageError;

struct Options {
  std::string scene;
  float sensor_height_m = 0.40f;
  std::optional<travkit::Pose2> pose;
  std::uint64_t seed = 7;
  std::string out;
  std::string lidar2d_png;
  float lidar2d_height_m = 0.25f;
  bool help = false;
};

float parse_height(const std::string& flag, const std::string& text) {
  const float value = travkit_examples::parse_float(flag, text);
  if (!(value > 0.0f && value < 10.0f)) throw UsageError(flag + ": '" + text + "' must be a number in (0, 10)");
  return value;
}

/// "x,y,yaw_deg" -> a planar pose.
travkit::Pose2 parse_pose(const std::string& text) {
  double v[3];
  const char* p = text.c_str();
  for (int k = 0; k < 3; ++k) {
    char* end = nullptr;
    v[k] = std::strtod(p, &end);
    const char expected = k < 2 ? ',' : '\0';
    if (end == p || *end != expected || !std::isfinite(v[k])) {
      throw UsageError("--pose: '" + text + "' must be X,Y,YAW_DEG (three numbers)");
    }
    p = end + 1;
  }
  return {v[0], v[1], travkit::wrap_to_pi(travkit::deg_to_rad(v[2]))};
}

std::uint64_t parse_seed(const std::string& text) {
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) || end != text.c_str() + text.size()) {
    throw UsageError("--seed: '" + text + "' is not a whole number");
  }
  return value;
}

void apply_value(Options& o, const std::string& flag, const std::string& v) {
  if (flag == "--scene") {
    o.scene = v;
  } else if (flag == "--sensor-height") {
    o.sensor_height_m = parse_height(flag, v);
  } else if (flag == "--pose") {
    o.pose = parse_pose(v);
  } else if (flag == "--seed") {
    o.seed = parse_seed(v);
  } else if (flag == "--out") {
    o.out = v;
  } else if (flag == "--lidar2d-png") {
    o.lidar2d_png = v;
  } else if (flag == "--lidar2d-height") {
    o.lidar2d_height_m = parse_height(flag, v);
  } else {
    throw UsageError("unknown option '" + flag + "' (see --help)");
  }
}

/// \throw UsageError for an unknown flag, a missing or malformed value, or nothing to do.
Options parse_args(int argc, char** argv) {
  Options o;
  const auto is_help = [&](const std::string& flag) {
    if (flag != "--help" && flag != "-h") return false;
    o.help = true;
    return true;
  };
  travkit_examples::parse_flags(
      argc, argv, is_help, [](const std::string& flag) { return flag.rfind("--", 0) == 0; },
      [&](const std::string& flag, const std::string& value) { apply_value(o, flag, value); });
  if (o.help) return o;
  if (o.scene.empty()) throw UsageError("--scene NAME is required (see --help)");
  if (o.out.empty() && o.lidar2d_png.empty()) throw UsageError("nothing to do: give --out and/or --lidar2d-png");
  return o;
}

travkit::sim::SceneWithInfo make_scene(const std::string& name) {
  if (name == "fig6_static") return travkit::sim::fig6_static_scene();
  if (name == "office") return travkit::sim::office_scene();
  if (name == "stairs") return travkit::sim::stairs_scene();
  if (name == "sales_floor") return travkit::sim::sales_floor_scene();
  throw UsageError("--scene: '" + name + "' must be fig6_static, office, stairs or sales_floor");
}


// ---------------------------------------------------------------- the cloud

void store_le(float value, std::ofstream& out) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  const char bytes[4] = {char(bits & 0xFF), char(bits >> 8 & 0xFF), char(bits >> 16 & 0xFF), char(bits >> 24 & 0xFF)};
  out.write(bytes, 4);
}

/// \throw std::runtime_error when the file cannot be written.
void write_cloud(const std::string& path, const std::vector<travkit::sim::LidarPoint>& cloud) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  if (ends_with(path, ".bin")) {
    for (const auto& p : cloud) {
      for (const float v : {p.x, p.y, p.z, p.intensity}) store_le(v, out);
    }
  } else {
    travkit::io::write_pcd_binary_xyz(out, cloud);
  }
  if (!out.flush()) throw std::runtime_error("cannot write '" + path + "'");
}

void simulate_vlp16(const Options& o, const travkit::sim::SceneWithInfo& info) {
  if (!ends_with(o.out, ".pcd") && !ends_with(o.out, ".bin")) throw UsageError("--out: the file must end in .pcd or .bin");
  travkit::sim::Vlp16Simulator lidar(travkit::sensors::Vlp16Geometry::default_geometry(), travkit::sensors::Vlp16Params{},
                                     travkit::sim::RangeNoise::lidar_default(), o.seed);
  std::vector<travkit::sim::LidarPoint> cloud;
  lidar.simulate(info.scene, info.robot_start.to_pose3(double(o.sensor_height_m)), cloud);
  write_cloud(o.out, cloud);
  std::printf("%s: simulated VLP-16 at %.2f m, robot start (%.2f, %.2f) yaw %.0f deg: %zu points -> %s\n",
              info.name.c_str(), double(o.sensor_height_m), info.robot_start.x, info.robot_start.y,
              travkit::rad_to_deg(info.robot_start.yaw), cloud.size(), o.out.c_str());
}

// ---------------------------------------------------------------- the 2D LiDAR

/// The scene's area seen from the robot at its start (robot frame), with a margin.
TopView robot_view(const travkit::sim::SceneWithInfo& info) {
  const travkit::Pose2 robot_world = info.robot_start.inverse();
  const travkit::sim::Rect& a = info.area;
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(a.x_min, a.y_min), Eigen::Vector2d(a.x_max, a.y_min),
                                       Eigen::Vector2d(a.x_min, a.y_max), Eigen::Vector2d(a.x_max, a.y_max)}) {
    const Eigen::Vector2d p = robot_world.transform(corner);
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  return TopView(x0 - 0.1, x1 + 0.1, y0 - 0.1, y1 + 0.1, 0.01);
}

Rgb pale(Rgb c) {
  const auto mix = [](std::uint8_t v) { return static_cast<std::uint8_t>(255 - (255 - v) * 2 / 5); };
  return {mix(c.r), mix(c.g), mix(c.b)};
}

/// The plan: the first surface seen from above, pale so the scan stands out;
/// bare floor white, below the floor (a stairwell) pale blue.
void draw_plan(RgbImage& image, const TopView& view, const travkit::sim::SceneWithInfo& info) {
  for (int row = 0; row < view.height(); ++row) {
    for (int col = 0; col < view.width(); ++col) {
      const Eigen::Vector2d w = info.robot_start.transform(view.world(col, row));
      const travkit::sim::Ray down{{w.x(), w.y(), 5.0}, {0.0, 0.0, -1.0}};
      const auto hit = info.scene.cast(down, 10.0);
      if (!hit || std::abs(hit->point.z()) < 0.005) continue;
      image.set(col, row, pale(travkit::viz::height_color(float(hit->point.z()), -0.5f, 1.0f)));
    }
  }
}

/// "chair_pole" stays, "table_leg_2" becomes "table_leg", "wall_north" "wall".
std::string object_group(const std::string& name) {
  if (name.rfind("wall", 0) == 0) return "wall";
  const std::size_t underscore = name.find_last_of('_');
  if (underscore != std::string::npos && underscore + 1 < name.size() &&
      std::all_of(name.begin() + long(underscore) + 1, name.end(), [](char c) { return std::isdigit(c) != 0; })) {
    return name.substr(0, underscore);
  }
  return name;
}

/// Beams that hit each object group, found by casting each hit beam again
/// without noise; groups no beam hit are listed with 0.
std::map<std::string, int> hits_per_object(const travkit::sim::SceneWithInfo& info, const travkit::Pose3d& T_world_sensor,
                                           const travkit::LaserScan& scan) {
  std::map<std::string, int> hits;
  for (std::uint32_t id = 0; id < info.scene.size(); ++id) {
    if (info.scene.name(id) != "floor") hits[object_group(info.scene.name(id))] += 0;
  }
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.is_hit(scan.ranges[i])) continue;
    const double a = double(scan.angle_min) + double(i) * double(scan.angle_increment);
    const travkit::sim::Ray ray{T_world_sensor.translation(),
                                T_world_sensor.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0)};
    if (const auto hit = info.scene.cast(ray, double(scan.range_max))) ++hits[object_group(info.scene.name(hit->object_id))];
  }
  return hits;
}

std::string describe_hits(const std::map<std::string, int>& hits) {
  std::string seen, missed;
  for (const auto& [group, count] : hits) {
    if (count > 0 && group != "wall") seen += (seen.empty() ? "" : ", ") + group + " " + std::to_string(count);
    if (count == 0) missed += (missed.empty() ? "" : ", ") + group;
  }
  return "beams on " + (seen.empty() ? std::string("no furniture") : seen) + "; never on " +
         (missed.empty() ? std::string("-") : missed);
}

void simulate_lidar2d(const Options& o, const travkit::sim::SceneWithInfo& info) {
  travkit::sensors::Lidar2dParams params = travkit::sensors::hokuyo_utm30lx();
  params.mount_height_m = o.lidar2d_height_m;
  travkit::sim::NoiseSource noise(travkit::sim::RangeNoise::lidar_default(), o.seed);
  travkit::LaserScan scan;
  travkit::sim::simulate_scan(info.scene, info.robot_start, params, &noise, scan);

  const TopView view = robot_view(info);
  RgbImage image(view.width(), view.height(), travkit::viz::colors::kWhite);
  draw_plan(image, view, info);
  std::size_t hit_count = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.is_hit(scan.ranges[i])) continue;
    ++hit_count;
    const double a = double(scan.angle(i)), r = double(scan.ranges[i]);
    const Eigen::Vector2i px = view.pixel(r * std::cos(a), r * std::sin(a));
    image.dot(px.x(), px.y(), 1, travkit::viz::colors::kBlack);
  }
  const Eigen::Vector2i c = view.pixel(0.0, 0.0), tip = view.pixel(0.4, 0.0);
  image.line(c.x(), c.y(), tip.x(), tip.y(), travkit::viz::colors::kBlack);
  image.dot(c.x(), c.y(), 5, travkit::viz::colors::kBlack);
  image.dot(c.x(), c.y(), 3, travkit::viz::colors::kWhite);
  travkit_examples::write_png(o.lidar2d_png, image);

  const travkit::Pose3d T_world_sensor = info.robot_start.to_pose3(double(o.lidar2d_height_m));
  std::printf("%s: 2D LiDAR at %.2f m, %zu of %zu beams hit; %s -> %s\n", info.name.c_str(),
              double(o.lidar2d_height_m), hit_count, scan.ranges.size(),
              describe_hits(hits_per_object(info, T_world_sensor, scan)).c_str(), o.lidar2d_png.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  return travkit_examples::run_main("simulate_cloud", travkit_examples::kPlainErrors, [&] {
    const Options o = parse_args(argc, argv);
    if (o.help) return travkit_examples::print_help(kHelp);
    travkit::sim::SceneWithInfo info = make_scene(o.scene);
    if (o.pose) info.robot_start = *o.pose;
    if (!o.out.empty()) simulate_vlp16(o, info);
    if (!o.lidar2d_png.empty()) simulate_lidar2d(o, info);
    return 0;
  });
}
