// Runs the Point-cloud Fast Filter (paper 000, Sec. III) over one recorded or
// simulated cloud and shows what it did: the statistics of every stage, the
// time process() takes, the scan as CSV and a top view of the points by
// vertical band with the scan and its virtual walls drawn over them.
//
//   pff_scan --input FILE [--format pcd|kitti] [--h-r M] [--sensor-height M]
//            [--min-obstacle-height M] [--fov-deg D] [--res-deg D] [--no-stairs]
//            [--csv scan.csv] [--png out.png]      (pff_scan --help lists the rest)
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cli.hpp"
#include "input_checks.hpp"
#include "png_writer.hpp"
#include "travkit/io/pcd.hpp"
#include "travkit/io/ply.hpp"
#include "travkit/io/png_depth.hpp"
#include "travkit/io/pnm.hpp"
#include "travkit/io/raw_points.hpp"
#include "travkit/pff/floor_calibration.hpp"
#include "travkit/pff/pff.hpp"
#include "travkit/sensors/depth_camera.hpp"
#include "travkit/viz/viz.hpp"

namespace {

using travkit::pff::Band;
using travkit::pff::Filter;
using travkit::viz::Rgb;
using travkit::viz::RgbImage;
using travkit::viz::TopView;

constexpr const char* kHelp = R"(usage: pff_scan --input FILE [options]

Runs the Point-cloud Fast Filter (paper 000, Sec. III) over one cloud and
prints what each stage kept, the resulting laser scan and how long
process() took (median over --runs runs).

input
  --input FILE               the cloud: a PCD file (ascii, binary or binary_compressed),
                             a PLY file (ascii or binary), a KITTI .bin (float32 x y z
                             intensity) or raw records (--format bin --fields ...)
  --format pcd|ply|kitti|bin file format (default: from the extension, .pcd, .ply or .bin)
  --fields SPEC              raw records' layout for --format bin: names in record order,
                             each float32 unless typed (name:f4|f8|u1|i1|u2|i2|u4|i4), _:N
                             for N padding bytes; x, y and z required (e.g. x,y,z,i,ring)
  --record-bytes N           raw record size when larger than the fields (a stride)
  --depth FILE               a depth image instead of a cloud: 16-bit PNG or PGM (P5),
                             filtered by DepthImageFilter in the camera's optical frame
  --fx, --fy, --cx, --cy PX  the depth camera's intrinsics (required with --depth) [px]
  --depth-scale S            metres per depth unit (default 0.001: millimetres; 0.0002 for
                             TUM's value/5000)
  --depth-min M, --depth-max M  valid depths (default 0.1 and 10) [m]
  --pgm-little-endian        a 16-bit PGM written low byte first (not the standard order)
sensor mounting (the cloud's frame -> the base frame, z = 0 on the floor)
  --sensor-height M          h_f > 0, the sensor's height above the floor [m] (default 0.40)
  --pitch-deg D              the sensor is tilted nose-down by D degrees (default 0)
  --rotate-optical           the cloud is in a camera optical frame (z forward, x right,
                             y down), as depth cameras write it
  --gravity GX,GY,GZ         accelerometer reading at rest in the cloud's frame (any
                             unit, pointing up): levels the cloud; replaces --pitch-deg;
                             with --auto-floor it guides the floor search instead
  --auto-floor               find the floor in the data (RANSAC plane fit) and take the
                             sensor's height, roll and pitch from it; prints what it found
filter
  --h-r M                    robot height h_r > 0: higher points are dropped [m] (default 0.40)
  --min-obstacle-height M    ground clearance, from the floor tolerance (0.03) to h_r: lower
                             points are no obstacle [m] (default 0.05)
  --fov-deg D                horizontal field of view theta in (0, 360], centred on +x [deg]
                             (default 360)
  --res-deg D                angle-bin width R in (0, theta] [deg] (default 0.4)
  --no-stairs                no hole detection, no virtual walls (detect_holes = false)
  --range-min M, --range-max M  horizontal distances kept (default 0.05 and 30) [m]
stair rule (see docs/pff.md)
  --hole-depth M             points deeper than this below the floor may be holes (0.08) [m]
  --ground-slope-deg D       ground falling away this steeply from the last floor return is
                             ground, not a hole (5) [deg]
  --blind-hole-depth M       with no floor return before a hole, only holes deeper than this
                             get a wall (0.20) [m]
  --paper-stair-rule         paper 000's rule: every point below the band votes and a wall
                             needs no floor before it (ground slope 0, blind depth = hole
                             depth, rays in the blind zone vote)
  --wall-policy fixed|crossing  wall of a hole with no floor before it: at
                             --fixed-wall-distance (default 0.5 m) or where its rays cross the floor
  --no-return inf|nan|max+1  range of a beam that saw nothing (default inf)
outputs
  --csv FILE                 the scan: header angle_rad,range_m, one row per beam
  --png FILE                 top view: points by band, the scan, virtual walls, the sensor
  --area XMIN,XMAX,YMIN,YMAX picture area in the scan frame [m] (default: the points
                             within 8 m of the sensor)
  --pixel-m M                picture resolution [m per pixel] (default: from the area)
  --runs N                   time process() over N runs (default 20)
  --summary                  print one line instead of the full report
  -h, --help                 this text

Exit status: 0 on success; 1 when the cloud holds no point or the filter
dropped every point (stderr names the likely cause: millimetres, a camera
frame without --rotate-optical, ...), or an output file cannot be written;
2 for bad arguments, invalid parameters or an unreadable or malformed input
file (a .bin whose size or contents do not fit float32 x y z intensity, or
the --fields record).
)";

// ---------------------------------------------------------------- arguments

using travkit_examples::ends_with;
using travkit_examples::parse_float;
using travkit_examples::parse_list;
using travkit_examples::parse_non_negative;
using travkit_examples::parse_positive;
using travkit_examples::UnusableInput;
using travkit_examples::UsageError;

enum class Format { kAuto, kPcd, kKitti, kBin, kPly };

struct Options {
  std::string input;
  Format format = Format::kAuto;
  float robot_height_m = 0.40f;
  float sensor_height_m = 0.40f;
  float min_obstacle_height_m = 0.05f;
  float fov_deg = 360.0f;
  float resolution_deg = 0.4f;
  float pitch_deg = 0.0f;
  bool stairs = true;
  bool rotate_optical = false;
  std::optional<Eigen::Vector3f> gravity;
  travkit::pff::NoReturn no_return = travkit::pff::NoReturn::kInfinity;
  std::string csv_path;
  std::string png_path;
  std::optional<std::array<float, 4>> area;  // x_min, x_max, y_min, y_max [m]
  std::optional<float> pixel_m;
  int runs = 20;
  bool summary = false;
  bool help = false;
  // Raw .bin records (--format bin).
  std::string fields;
  std::uint32_t record_bytes = 0;
  // Depth images (--depth).
  std::string depth_path;
  std::optional<float> fx, fy, cx, cy;
  float depth_scale = 0.001f;
  float depth_min_m = 0.1f;
  float depth_max_m = 10.0f;
  bool pgm_little_endian = false;
  // The floor from the data.
  bool auto_floor = false;
  bool paper_stair_rule = false;
  // Stair rule and ranges; unset keeps PffParams' defaults.
  std::optional<float> hole_depth_m, ground_slope_deg, blind_hole_depth_m;
  std::optional<float> fixed_wall_distance_m, range_min_m, range_max_m;
  std::optional<travkit::pff::StairWallPolicy> wall_policy;
};

travkit::pff::NoReturn parse_no_return(const std::string& text) {
  if (text == "inf") return travkit::pff::NoReturn::kInfinity;
  if (text == "nan") return travkit::pff::NoReturn::kNaN;
  if (text == "max+1") return travkit::pff::NoReturn::kRangeMaxPlusOne;
  throw UsageError("--no-return: '" + text + "' must be inf, nan or max+1");
}

/// Flags without a value; false when `flag` is not one.
bool apply_switch(Options& o, const std::string& flag) {
  if (flag == "--no-stairs") {
    o.stairs = false;
  } else if (flag == "--rotate-optical") {
    o.rotate_optical = true;
  } else if (flag == "--summary") {
    o.summary = true;
  } else if (flag == "--auto-floor") {
    o.auto_floor = true;
  } else if (flag == "--paper-stair-rule") {
    o.paper_stair_rule = true;
  } else if (flag == "--pgm-little-endian") {
    o.pgm_little_endian = true;
  } else if (flag == "--help" || flag == "-h") {
    o.help = true;
  } else {
    return false;
  }
  return true;
}

constexpr std::array<const char*, 32> kValueFlags = {
    "--input",       "--format",       "--h-r",        "--sensor-height", "--min-obstacle-height",
    "--fov-deg",     "--res-deg",      "--pitch-deg",  "--gravity",       "--no-return",
    "--csv",         "--png",          "--area",       "--pixel-m",       "--runs",
    "--fields",      "--record-bytes", "--depth",      "--fx",            "--fy",
    "--cx",          "--cy",           "--depth-scale", "--depth-min",    "--depth-max",
    "--hole-depth",  "--ground-slope-deg", "--blind-hole-depth", "--wall-policy",
    "--fixed-wall-distance", "--range-min", "--range-max"};

bool takes_value(const std::string& flag) {
  return std::find(kValueFlags.begin(), kValueFlags.end(), flag) != kValueFlags.end();
}

void apply_value(Options& o, const std::string& flag, const std::string& v) {
  if (flag == "--input") {
    o.input = v;
  } else if (flag == "--format") {
    if (v == "pcd") {
      o.format = Format::kPcd;
    } else if (v == "kitti") {
      o.format = Format::kKitti;
    } else if (v == "bin") {
      o.format = Format::kBin;
    } else if (v == "ply") {
      o.format = Format::kPly;
    } else {
      throw UsageError("--format: '" + v + "' must be pcd, ply, kitti or bin");
    }
  } else if (flag == "--fields") {
    o.fields = v;
  } else if (flag == "--record-bytes") {
    o.record_bytes = static_cast<std::uint32_t>(travkit_examples::parse_count(flag, v, 1, 65536));
  } else if (flag == "--depth") {
    o.depth_path = v;
  } else if (flag == "--fx") {
    o.fx = parse_positive(flag, v);
  } else if (flag == "--fy") {
    o.fy = parse_positive(flag, v);
  } else if (flag == "--cx") {
    o.cx = parse_float(flag, v);
  } else if (flag == "--cy") {
    o.cy = parse_float(flag, v);
  } else if (flag == "--depth-scale") {
    o.depth_scale = parse_positive(flag, v);
  } else if (flag == "--depth-min") {
    o.depth_min_m = parse_non_negative(flag, v);
  } else if (flag == "--depth-max") {
    o.depth_max_m = parse_positive(flag, v);
  } else if (flag == "--hole-depth") {
    o.hole_depth_m = parse_non_negative(flag, v);
  } else if (flag == "--ground-slope-deg") {
    o.ground_slope_deg = parse_non_negative(flag, v);
  } else if (flag == "--blind-hole-depth") {
    o.blind_hole_depth_m = parse_non_negative(flag, v);
  } else if (flag == "--wall-policy") {
    if (v != "fixed" && v != "crossing") throw UsageError("--wall-policy: '" + v + "' must be fixed or crossing");
    o.wall_policy = v == "fixed" ? travkit::pff::StairWallPolicy::kFixedDistance
                                 : travkit::pff::StairWallPolicy::kAtFloorCrossing;
  } else if (flag == "--fixed-wall-distance") {
    o.fixed_wall_distance_m = parse_positive(flag, v);
  } else if (flag == "--range-min") {
    o.range_min_m = parse_positive(flag, v);
  } else if (flag == "--range-max") {
    o.range_max_m = parse_positive(flag, v);
  } else if (flag == "--h-r") {
    o.robot_height_m = parse_positive(flag, v);
  } else if (flag == "--sensor-height") {
    o.sensor_height_m = parse_positive(flag, v);
  } else if (flag == "--min-obstacle-height") {
    o.min_obstacle_height_m = parse_non_negative(flag, v);
  } else if (flag == "--fov-deg") {
    o.fov_deg = travkit_examples::parse_in_range(flag, v, 0.0f, 360.0f, /*open_below=*/true);
  } else if (flag == "--res-deg") {
    o.resolution_deg = parse_positive(flag, v);
  } else if (flag == "--pitch-deg") {
    o.pitch_deg = parse_float(flag, v);
  } else if (flag == "--gravity") {
    const std::vector<float> g = parse_list(flag, v, 3);
    o.gravity = Eigen::Vector3f(g[0], g[1], g[2]);
    if (o.gravity->squaredNorm() == 0.0f) throw UsageError("--gravity: the vector must not be zero");
  } else if (flag == "--no-return") {
    o.no_return = parse_no_return(v);
  } else if (flag == "--csv") {
    o.csv_path = v;
  } else if (flag == "--png") {
    o.png_path = v;
  } else if (flag == "--area") {
    const std::vector<float> a = parse_list(flag, v, 4);
    if (!(a[1] > a[0] && a[3] > a[2])) throw UsageError("--area: need XMIN < XMAX and YMIN < YMAX, got '" + v + "'");
    o.area = std::array<float, 4>{a[0], a[1], a[2], a[3]};
  } else if (flag == "--pixel-m") {
    o.pixel_m = travkit_examples::parse_in_range(flag, v, 0.0005f, 1.0f);
  } else if (flag == "--runs") {
    o.runs = static_cast<int>(travkit_examples::parse_count(flag, v, 1, 10000));
  } else {
    throw UsageError("unknown option '" + flag + "' (see --help)");
  }
}

/// \throw UsageError for an unknown flag, a missing or malformed value, or no --input.
Options parse_args(int argc, char** argv) {
  Options o;
  travkit_examples::parse_flags(
      argc, argv, [&](const std::string& flag) { return apply_switch(o, flag); }, takes_value,
      [&](const std::string& flag, const std::string& value) { apply_value(o, flag, value); });
  if (o.help) return o;
  if (o.input.empty() == o.depth_path.empty())
    throw UsageError("exactly one of --input FILE (a cloud) and --depth FILE (a depth image) is required (see --help)");
  if (!o.depth_path.empty() && !(o.fx && o.fy && o.cx && o.cy))
    throw UsageError("--depth needs the intrinsics --fx, --fy, --cx and --cy [px]");
  if (o.depth_path.empty() && (o.fx || o.fy || o.cx || o.cy))
    throw UsageError("--fx, --fy, --cx and --cy go with --depth");
  if (o.format == Format::kBin && o.fields.empty())
    throw UsageError("--format bin needs --fields (e.g. x,y,z,i,ring or x:f4,y:f4,z:f4,_:4,ring:u2): a raw file "
                     "does not say its layout, and its size cannot tell layouts apart");
  if (!o.fields.empty() && o.format != Format::kBin) throw UsageError("--fields goes with --format bin");
  // The flags that bound each other, named here rather than by PffParams' fields.
  if (o.resolution_deg > o.fov_deg) {
    throw UsageError("--res-deg: " + travkit_examples::number_text(double(o.resolution_deg)) +
                     " must not exceed --fov-deg (" + travkit_examples::number_text(double(o.fov_deg)) + ")");
  }
  const auto floor_tolerance_m = travkit::pff::PffParams{}.floor_tolerance_m;
  if (!(o.min_obstacle_height_m >= floor_tolerance_m && o.min_obstacle_height_m <= o.robot_height_m)) {
    throw UsageError("--min-obstacle-height: " + travkit_examples::number_text(double(o.min_obstacle_height_m)) +
                     " must be in [" + travkit_examples::number_text(double(floor_tolerance_m)) +
                     " (the floor tolerance), --h-r = " + travkit_examples::number_text(double(o.robot_height_m)) +
                     "]");
  }
  return o;
}

// ---------------------------------------------------------------- input

/// One point of a KITTI velodyne .bin file; point_traits reads x, y, z.
struct KittiPoint {
  float x, y, z, intensity;
};

struct LoadedCloud {
  Format format = Format::kPcd;
  travkit::io::PcdCloud pcd;  // kept alive: the view points into it
  std::vector<KittiPoint> kitti;
  travkit::io::RawPointCloud raw;
  travkit::io::PlyCloud ply;
};

std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

Format resolve_format(const Options& o) {
  if (o.format != Format::kAuto) return o.format;
  if (ends_with(o.input, ".pcd")) return Format::kPcd;
  if (ends_with(o.input, ".ply")) return Format::kPly;
  if (ends_with(o.input, ".bin")) return Format::kKitti;
  throw UsageError("cannot tell the format of '" + o.input + "' from its extension: use --format pcd|ply|kitti|bin");
}

float load_le_float(const unsigned char* bytes) {
  const std::uint32_t bits = std::uint32_t(bytes[0]) | std::uint32_t(bytes[1]) << 8 | std::uint32_t(bytes[2]) << 16 |
                             std::uint32_t(bytes[3]) << 24;
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

/// \throw travkit::Error when the file cannot be opened or read.
std::vector<unsigned char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) travkit::detail::throw_error("cannot open KITTI file '", path, "'");
  try {
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.bad()) return bytes;
  } catch (const std::exception&) {
    // libstdc++ throws from the stream buffer for a directory; same message.
  }
  travkit::detail::throw_error("cannot read KITTI file '", path, "'");
}

/// KITTI stores little-endian float32 x y z intensity, 16 bytes a point.
/// \throw travkit::Error when the file cannot be read, its size is not a
/// multiple of 16, or its size also fits 12-byte x y z points and the
/// fourth floats are no intensities (negative or not finite).
std::vector<KittiPoint> read_kitti(const std::string& path, bool explicit_format) {
  const std::vector<unsigned char> bytes = read_bytes(path);
  // A .bin says nothing of its layout: sizes that also fit the common
  // 20-byte x y z intensity ring records are not guessed at.
  if (!explicit_format && !bytes.empty() && bytes.size() % 16 == 0 && bytes.size() % 20 == 0) {
    travkit::detail::throw_error("'", path, "' is ambiguous: its ", bytes.size(),
                                 " bytes fit 16-byte KITTI records (x y z intensity) and 20-byte ones (x y z "
                                 "intensity ring) alike: say --format kitti, or --format bin --fields x,y,z,i,ring");
  }
  // Without intensity a cloud is 12 bytes a point (24 in float64).
  const bool fits_xyz = bytes.size() % 12 == 0;
  if (bytes.size() % 16 != 0) {
    travkit::detail::throw_error("KITTI file '", path, "' has ", bytes.size(),
                                 " bytes, not a multiple of 16 (float32 x y z intensity per point)",
                                 fits_xyz ? "; it is a multiple of 12: x y z without intensity? pff_scan reads "
                                            "only 16-byte points"
                                          : "");
  }
  std::vector<KittiPoint> points(bytes.size() / 16);
  std::size_t bad_intensities = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const unsigned char* p = &bytes[16 * i];
    points[i] = {load_le_float(p), load_le_float(p + 4), load_le_float(p + 8), load_le_float(p + 12)};
    bad_intensities += !(points[i].intensity >= 0.0f && std::isfinite(points[i].intensity)) ? 1 : 0;
  }
  if (fits_xyz && bad_intensities > 0) {
    travkit::detail::throw_error("KITTI file '", path, "' is ambiguous: its ", bytes.size(),
                                 " bytes fit 16-byte x y z intensity and 12-byte x y z points alike, and ",
                                 bad_intensities, " of the ", points.size(),
                                 " intensities the former would hold are negative or not finite: x y z without "
                                 "intensity? pff_scan reads only 16-byte points");
  }
  return points;
}

/// \throw travkit::Error for an unreadable or malformed file, UnusableInput for an empty one.
LoadedCloud load(const Options& o) {
  LoadedCloud cloud;
  cloud.format = resolve_format(o);
  // An empty file has no header either: say it is empty, not that its header is wrong.
  if (std::ifstream in(o.input, std::ios::binary | std::ios::ate); in && in.tellg() == 0) {
    throw UnusableInput("'" + o.input + "' holds no points (an empty file)");
  }
  if (cloud.format == Format::kPcd) {
    cloud.pcd = travkit::io::read_pcd_file(o.input);
    (void)cloud.pcd.view();  // checks now that x, y, z are there, before any timing
  } else if (cloud.format == Format::kBin) {
    cloud.raw = travkit::io::read_raw_points_file(o.input, travkit::io::parse_raw_layout(o.fields, o.record_bytes));
  } else if (cloud.format == Format::kPly) {
    cloud.ply = travkit::io::read_ply_file(o.input);
    (void)cloud.ply.view();
  } else {
    cloud.kitti = read_kitti(o.input, o.format == Format::kKitti);
  }
  return cloud;
}

/// Calls f with the cloud as the type the filter reads.
template <class F>
void with_cloud(const LoadedCloud& cloud, F&& f) {
  if (cloud.format == Format::kPcd) {
    f(cloud.pcd.view());
  } else if (cloud.format == Format::kBin) {
    f(cloud.raw.view());
  } else if (cloud.format == Format::kPly) {
    f(cloud.ply.view());
  } else {
    f(cloud.kitti);
  }
}

// ---------------------------------------------------------------- filtering

travkit::pff::PffParams make_params(const Options& o) {
  travkit::pff::PffParams p = travkit::pff::PffParams::with_sensor_height(o.sensor_height_m);
  // Pitch first tilts the sensor's body; an optical-frame cloud is turned
  // into that body frame before it.
  p.T_base_sensor = travkit::make_pose<double>(0.0, 0.0, double(o.sensor_height_m), 0.0,
                                               travkit::deg_to_rad(double(o.pitch_deg)), 0.0);
  if (o.rotate_optical) p.T_base_sensor = p.T_base_sensor * travkit::sensors::T_body_optical();
  p.robot_height_m = o.robot_height_m;
  p.min_obstacle_height_m = o.min_obstacle_height_m;
  p.fov_deg = o.fov_deg;
  p.resolution_deg = o.resolution_deg;
  p.detect_holes = o.stairs;
  p.no_return = o.no_return;
  if (o.hole_depth_m) p.hole_depth_m = *o.hole_depth_m;
  if (o.ground_slope_deg) p.ground_slope_deg = *o.ground_slope_deg;
  if (o.blind_hole_depth_m) p.blind_hole_depth_m = *o.blind_hole_depth_m;
  if (o.wall_policy) p.wall_policy = *o.wall_policy;
  if (o.fixed_wall_distance_m) p.fixed_wall_distance_m = *o.fixed_wall_distance_m;
  if (o.range_min_m) p.range_min_m = *o.range_min_m;
  if (o.range_max_m) p.range_max_m = *o.range_max_m;
  if (o.paper_stair_rule) {
    p.ground_slope_deg = 0.0f;
    p.blind_hole_depth_m = p.hole_depth_m;
    p.skip_blind_zone_rays = false;
  }
  return p;
}

struct Timing {
  double median_ms = 0.0;
  double min_ms = 0.0;
};

/// The gravity vector process() levels with: none once --auto-floor has
/// levelled the mounting from the floor itself (the IMU only guided the fit).
std::optional<Eigen::Vector3f> levelling_gravity(const Options& o) {
  return o.auto_floor ? std::nullopt : o.gravity;
}

template <class Process>
Timing time_runs(const Options& o, Process&& process) {
  std::vector<double> ms;
  for (int run = 0; run < o.runs; ++run) {
    const auto start = std::chrono::steady_clock::now();
    process();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  const std::size_t n = ms.size();
  return {n % 2 == 1 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]), ms.front()};
}

template <class Cloud>
Timing time_process(Filter& filter, const Cloud& cloud, const Options& o) {
  const std::optional<Eigen::Vector3f> gravity = levelling_gravity(o);
  return time_runs(o, [&] {
    if (gravity) {
      filter.process(cloud, 0.0, *gravity);
    } else {
      filter.process(cloud, 0.0);
    }
  });
}

// ---------------------------------------------------------------- nothing kept

/// The filter kept no point: floor, obstacle and hole points are all 0.
bool nothing_kept(const travkit::pff::FrameStats& s) {
  return s.floor_points + s.obstacle_points + s.hole_points == 0;
}

/// Why no point of a non-empty cloud reached the angle bins: the frame's
/// drop counts, and the likely cause from the points themselves (their
/// distance from the sensor and the band each lands in).
template <class Cloud>
std::string explain_nothing_kept(const Options& o, const Filter& filter, const Cloud& cloud) {
  const travkit::pff::FrameStats& s = filter.stats();
  const travkit::pff::PffParams& p = filter.params();
  const auto count = [](std::uint64_t n) { return std::to_string(n); };
  const std::string what = "all " + count(s.input_points) + " points dropped (" + count(s.dropped_invalid) +
                           " not finite, " + count(s.dropped_range) + " out of range, " + count(s.dropped_height) +
                           " by height, " + count(s.dropped_fov) + " outside the field of view): ";
  if (s.dropped_invalid == s.input_points) return what + "the cloud holds no finite point";
  std::vector<double> distances;
  std::uint64_t above = 0, clearance = 0;
  travkit::for_each_point(cloud, [&](std::size_t, float x, float y, float z) {
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) return;
    distances.push_back(std::sqrt(double(x) * double(x) + double(y) * double(y) + double(z) * double(z)));
    const Band band = filter.classify(x, y, z).band;
    above += band == Band::kAboveRobot ? 1 : 0;
    clearance += band == Band::kClearance ? 1 : 0;
  });
  const double median_m = travkit_examples::median(std::move(distances));
  const std::string distance = travkit_examples::number_text(median_m);
  // Units first: a cloud in millimetres fails the range and height tests alike.
  if (median_m > double(p.range_max_m)) {
    return what + "the median point is " + distance + " m from the sensor, beyond range_max " +
           travkit_examples::number_text(double(p.range_max_m)) +
           " m: is the file in millimetres? pff_scan reads metres";
  }
  const std::uint64_t largest = std::max({s.dropped_range, s.dropped_height, s.dropped_fov});
  if (largest == s.dropped_height && above >= clearance) {
    return what + "most are above h_r = " + travkit_examples::number_text(double(p.robot_height_m)) + " m: " +
           (o.rotate_optical ? "check --sensor-height, --pitch-deg and --gravity"
                             : "a depth camera's cloud (z forward, y down) needs --rotate-optical; otherwise check "
                               "--sensor-height and --pitch-deg");
  }
  if (largest == s.dropped_height) {
    return what + "most lie between the floor and --min-obstacle-height (" +
           travkit_examples::number_text(double(p.min_obstacle_height_m)) + " m): check --sensor-height";
  }
  if (largest == s.dropped_range) {
    return what + "the median point is " + distance + " m from the sensor, outside [" +
           travkit_examples::number_text(double(p.range_min_m)) + ", " +
           travkit_examples::number_text(double(p.range_max_m)) + "] m" +
           (median_m < double(p.range_min_m) ? ": no-return pixels written as zeros?" : "");
  }
  return what + "the points within range and height lie outside --fov-deg " +
         travkit_examples::number_text(double(p.fov_deg)) + " (centred on +x)";
}

// ---------------------------------------------------------------- report

std::string format_name(const Options& o) {
  if (!o.depth_path.empty()) return "depth image";
  switch (resolve_format(o)) {
    case Format::kPcd: return "pcd";
    case Format::kPly: return "ply";
    case Format::kBin: return "raw records " + o.fields;
    default: return "kitti: float32 x y z intensity, 16-byte records";
  }
}

/// Why the stair rule put each wall (or none) where it did, by count.
template <class AnyFilter>
void print_walls(const AnyFilter& filter) {
  const travkit::pff::FrameStats& s = filter.stats();
  std::printf("walls     %u at a floor border, %u with no floor seen before a hole deeper than %.2f m; %u shallow "
              "hole bins left open; points below the floor band: %llu on the ground slope allowance, %llu with "
              "rays crossing the floor nearer than any floor return\n",
              s.walls_at_floor_border, s.walls_without_floor, double(filter.params().blind_hole_depth_m),
              s.shallow_holes_ignored, static_cast<unsigned long long>(s.hole_points_on_slope),
              static_cast<unsigned long long>(s.hole_points_in_blind_zone));
}

void print_floor(const travkit::pff::FloorPlane& f) {
  std::printf("floor     from the data: sensor %.3f m above it, roll %.2f deg, pitch %.2f deg (tilt %.2f deg); "
              "%u of %u candidate points within the band (%.0f %%), RMS %.1f mm\n",
              double(f.height_m), double(f.roll_deg), double(f.pitch_deg), double(f.tilt_deg), f.inliers,
              f.candidates, 100.0 * double(f.inlier_share), 1000.0 * double(f.rms_m));
}

template <class AnyFilter>
void print_report(const Options& o, const AnyFilter& filter, const Timing& t) {
  const travkit::pff::FrameStats& s = filter.stats();
  const travkit::pff::PffParams& p = filter.params();
  const travkit::LaserScan& scan = filter.scan();
  std::printf("input     %s (%s): %llu points\n", o.depth_path.empty() ? o.input.c_str() : o.depth_path.c_str(),
              format_name(o).c_str(), static_cast<unsigned long long>(filter.stats().input_points));
  std::printf("params    h_r %.3f m, sensor height %.3f m, min obstacle %.3f m, floor tolerance %.3f m, "
              "hole depth %.3f m\n          fov %g deg, R %g deg, range [%g, %g] m, stairs %s%s%s%s\n",
              double(p.robot_height_m), double(p.sensor_height_m()), double(p.min_obstacle_height_m),
              double(p.floor_tolerance_m), double(p.hole_depth_m), double(p.fov_deg), double(p.resolution_deg),
              double(p.range_min_m), double(p.range_max_m), p.detect_holes ? "on" : "off",
              o.rotate_optical ? ", optical frame" : "", o.pitch_deg != 0.0f ? ", pitched" : "",
              o.auto_floor ? ", levelled by the floor found" : o.gravity ? ", levelled by gravity" : "");
  std::printf("stats     input_points    %llu\n", static_cast<unsigned long long>(s.input_points));
  const std::pair<const char*, std::uint64_t> rows[] = {
      {"dropped_invalid", s.dropped_invalid}, {"dropped_range", s.dropped_range},
      {"dropped_height", s.dropped_height},   {"dropped_fov", s.dropped_fov},
      {"floor_points", s.floor_points},       {"obstacle_points", s.obstacle_points},
      {"hole_points", s.hole_points},         {"hole_bins", s.hole_bins},
      {"wall_bins", s.wall_bins},             {"filled_bins", s.filled_bins}};
  for (const auto& [name, value] : rows) std::printf("          %-15s %llu\n", name, static_cast<unsigned long long>(value));
  std::printf("scan      %zu beams from %.2f deg by %.3f deg: %u filled (%u by obstacles, %u by virtual walls)\n",
              scan.ranges.size(), travkit::rad_to_deg(double(scan.angle_min)),
              travkit::rad_to_deg(double(scan.angle_increment)), s.filled_bins, s.filled_bins - s.wall_bins,
              s.wall_bins);
  if (p.detect_holes) print_walls(filter);
  std::printf("process() median %.3f ms, min %.3f ms over %d runs\n", t.median_ms, t.min_ms, o.runs);
}

template <class AnyFilter>
void print_summary(const Options& o, const AnyFilter& filter, const Timing& t) {
  const travkit::pff::FrameStats& s = filter.stats();
  const travkit::pff::PffParams& p = filter.params();
  std::printf("%s (h_r %.2f m, h_f %.2f m, fov %g deg): %llu points -> %u/%zu beams filled, %u virtual walls "
              "(%u hole bins); process() %.2f ms%s%s\n",
              base_name(o.depth_path.empty() ? o.input : o.depth_path).c_str(), double(p.robot_height_m), double(p.sensor_height_m()), double(p.fov_deg),
              static_cast<unsigned long long>(s.input_points), s.filled_bins, filter.scan().ranges.size(), s.wall_bins,
              s.hole_bins, t.median_ms, o.png_path.empty() ? "" : " -> ", o.png_path.c_str());
}

/// \throw std::runtime_error when the file cannot be written.
template <class AnyFilter>
void write_csv(const std::string& path, const AnyFilter& filter) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write '" + path + "'");
  std::fprintf(f, "angle_rad,range_m\n");
  const std::vector<float>& ranges = filter.scan().ranges;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const double angle = double(filter.scan().angle_min) + double(i) * double(filter.scan().angle_increment);
    const float r = ranges[i];
    // Spelled out: printf gives "-nan" on some C libraries.
    if (std::isnan(r)) {
      std::fprintf(f, "%.6f,nan\n", angle);
    } else if (std::isinf(r)) {
      std::fprintf(f, "%.6f,inf\n", angle);
    } else {
      std::fprintf(f, "%.6f,%.4f\n", angle, double(r));
    }
  }
  const bool failed = std::ferror(f) != 0;
  if (std::fclose(f) != 0 || failed) throw std::runtime_error("cannot write '" + path + "'");
}

// ---------------------------------------------------------------- text

/// A 5 x 7 pixel glyph: one byte a row, bit 4 the leftmost column.
struct Glyph {
  char c;
  std::array<std::uint8_t, 7> rows;
};

// Upper case, digits and the punctuation the legends use; lower case is
// drawn as upper case, anything else as a blank.
constexpr std::array<Glyph, 50> kFont = {{
    {'A', {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}}, {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
    {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}}, {'D', {0x1E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1E}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}}, {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
    {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}}, {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}}, {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
    {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}}, {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
    {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}}, {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
    {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
    {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}}, {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
    {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}}, {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
    {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}}, {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
    {'Y', {0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04}}, {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}}, {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}}, {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}}, {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}}, {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}}, {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}}, {',', {0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08}},
    {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}}, {'_', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F}},
    {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}}, {'=', {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},
    {'/', {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}}, {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}},
    {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}}, {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},
    {'<', {0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02}}, {'>', {0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08}},
    {'%', {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}}, {'#', {0x0A, 0x0A, 0x1F, 0x0A, 0x1F, 0x0A, 0x0A}},
}};

constexpr int kTextScale = 2;
constexpr int kCharWidth = 6 * kTextScale;   // 5 columns and a gap
constexpr int kLineHeight = 10 * kTextScale;  // 7 rows and a gap

int text_width(const std::string& text) { return int(text.size()) * kCharWidth; }

void draw_text(RgbImage& image, int col, int row, const std::string& text, Rgb color) {
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = (text[k] >= 'a' && text[k] <= 'z') ? char(text[k] - 'a' + 'A') : text[k];
    const auto glyph = std::find_if(kFont.begin(), kFont.end(), [c](const Glyph& g) { return g.c == c; });
    if (glyph == kFont.end()) continue;
    for (int r = 0; r < 7; ++r)
      for (int b = 0; b < 5; ++b)
        if (glyph->rows[std::size_t(r)] & (0x10 >> b))
          for (int s = 0; s < kTextScale * kTextScale; ++s)
            image.set(col + int(k) * kCharWidth + b * kTextScale + s % kTextScale, row + r * kTextScale + s / kTextScale,
                      color);
  }
}

// ---------------------------------------------------------------- picture

namespace palette {
constexpr Rgb kFaint{232, 232, 232};      // outside the field of view or the range limits
constexpr Rgb kAbove{185, 185, 185};      // above h_r: dropped
constexpr Rgb kClearance{222, 200, 140};  // between the floor and min_obstacle_height: dropped
constexpr Rgb kFloor{150, 215, 150};
constexpr Rgb kHole{40, 90, 220};
constexpr Rgb kObstacle{235, 90, 20};
constexpr Rgb kScan{0, 0, 0};
constexpr Rgb kWall{225, 0, 200};
constexpr Rgb kGrid{238, 238, 238};
constexpr Rgb kFovEdge{140, 140, 140};
}  // namespace palette

/// The drawing order: later layers are drawn over earlier ones, so the
/// points that decide the scan stay visible.
enum class Layer : std::uint8_t { kFaint, kAbove, kClearance, kFloor, kHole, kObstacle, kCount };

constexpr std::array<Rgb, std::size_t(Layer::kCount)> kLayerColors = {
    palette::kFaint, palette::kAbove, palette::kClearance, palette::kFloor, palette::kHole, palette::kObstacle};

struct PicturePoint {
  float x, y;  // scan frame [m]
  Layer layer;
};

/// The layer of a point, tested in the order FrameStats counts drops:
/// invalid, range, height, field of view.
std::optional<Layer> layer_of(const Filter::Classified& c) {
  if (c.band == Band::kInvalid) return std::nullopt;
  if (!c.in_range) return Layer::kFaint;
  if (c.band == Band::kAboveRobot) return Layer::kAbove;
  if (c.band == Band::kClearance) return Layer::kClearance;
  if (c.bin == travkit::pff::AngleBins::kOutside) return Layer::kFaint;
  return c.band == Band::kObstacle ? Layer::kObstacle : c.band == Band::kFloor ? Layer::kFloor : Layer::kHole;
}

template <class Cloud>
std::vector<PicturePoint> classify_points(const Filter& filter, const Cloud& cloud) {
  std::vector<PicturePoint> points;
  points.reserve(travkit::cloud_size(cloud));
  travkit::for_each_point(cloud, [&](std::size_t, float x, float y, float z) {
    const Filter::Classified c = filter.classify(x, y, z);
    if (const std::optional<Layer> layer = layer_of(c)) points.push_back({c.base.x(), c.base.y(), *layer});
  });
  return points;
}

/// Where each beam with a range ends, in the scan frame.
struct BeamEnd {
  double x, y, range;
  bool wall;
};

std::vector<std::optional<BeamEnd>> beam_ends(const Filter& filter) {
  const travkit::LaserScan& scan = filter.scan();
  std::vector<std::optional<BeamEnd>> ends(scan.ranges.size());
  for (std::size_t i = 0; i < ends.size(); ++i) {
    if (!scan.is_hit(scan.ranges[i])) continue;
    const double r = double(scan.ranges[i]);
    const double a = filter.bins().beam_angle(static_cast<std::uint32_t>(i));
    ends[i] = BeamEnd{r * std::cos(a), r * std::sin(a), r,
                      filter.winners()[i] == travkit::pff::BinAccumulator::kVirtualWall};
  }
  return ends;
}

constexpr double kViewRadius = 8.0;  // [m] default picture: the points this near

TopView choose_view(const Options& o, const std::vector<PicturePoint>& points) {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;  // the sensor is always in the picture
  if (o.area) {
    x0 = double((*o.area)[0]), x1 = double((*o.area)[1]), y0 = double((*o.area)[2]), y1 = double((*o.area)[3]);
  } else {
    for (const PicturePoint& p : points) {
      const double x = double(p.x), y = double(p.y);
      if (x * x + y * y > kViewRadius * kViewRadius) continue;
      x0 = std::min(x0, double(p.x)), x1 = std::max(x1, double(p.x));
      y0 = std::min(y0, double(p.y)), y1 = std::max(y1, double(p.y));
    }
    x0 -= 0.3, x1 += 0.3, y0 -= 0.3, y1 += 0.3;
  }
  // About 1000 pixels across the longer side, between 4 mm and 2 cm a pixel.
  const double pixel = o.pixel_m ? double(*o.pixel_m) : std::clamp(std::max(x1 - x0, y1 - y0) / 1000.0, 0.004, 0.02);
  return TopView(x0, x1, y0, y1, pixel);
}

void draw_grid(RgbImage& image, const TopView& view) {
  const Eigen::Vector2d lo = view.world(0, view.height() - 1), hi = view.world(view.width() - 1, 0);
  for (double x = std::ceil(lo.x()); x <= hi.x(); x += 1.0) {
    const int c = view.pixel(x, 0.0).x();
    image.line(c, 0, c, view.height() - 1, palette::kGrid);
  }
  for (double y = std::ceil(lo.y()); y <= hi.y(); y += 1.0) {
    const int r = view.pixel(0.0, y).y();
    image.line(0, r, view.width() - 1, r, palette::kGrid);
  }
}

void draw_points(RgbImage& image, const TopView& view, const std::vector<PicturePoint>& points) {
  // Dense clouds (depth cameras) at one pixel a point; sparse LiDAR clouds a bit bigger.
  const int radius = points.size() > 100000 ? 0 : 1;
  for (std::size_t layer = 0; layer < std::size_t(Layer::kCount); ++layer) {
    for (const PicturePoint& p : points) {
      if (std::size_t(p.layer) != layer) continue;
      const Eigen::Vector2i px = view.pixel(double(p.x), double(p.y));
      image.dot(px.x(), px.y(), radius, kLayerColors[layer]);
    }
  }
}

/// The two edges of a field of view below 360 deg, dashed, out to 30 m.
void draw_fov_edges(RgbImage& image, const TopView& view, const Filter& filter) {
  if (filter.bins().full_circle()) return;
  for (const double a : {filter.bins().half_fov(), -filter.bins().half_fov()}) {
    for (double r = 0.0; r < 30.0; r += 0.2) {  // dashes of 10 cm; line() clips what leaves the picture
      const Eigen::Vector2i p0 = view.pixel(r * std::cos(a), r * std::sin(a));
      const Eigen::Vector2i p1 = view.pixel((r + 0.1) * std::cos(a), (r + 0.1) * std::sin(a));
      image.line(p0.x(), p0.y(), p1.x(), p1.y(), palette::kFovEdge);
    }
  }
}

/// The scan as a polyline through the beams' ends (broken at jumps, so
/// separate objects stay separate), each end a dot; virtual walls in magenta
/// across their whole bin.
void draw_scan(RgbImage& image, const TopView& view, const Filter& filter) {
  const std::vector<std::optional<BeamEnd>> ends = beam_ends(filter);
  const std::size_t n = ends.size();
  const bool closed = filter.bins().full_circle();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = i + 1 < n ? i + 1 : 0;
    if (!ends[i] || !ends[j] || (j == 0 && !closed)) continue;
    if (std::abs(ends[i]->range - ends[j]->range) > 0.1 + 0.05 * ends[i]->range) continue;
    const Eigen::Vector2i a = view.pixel(ends[i]->x, ends[i]->y), b = view.pixel(ends[j]->x, ends[j]->y);
    image.line(a.x(), a.y(), b.x(), b.y(), palette::kScan);
  }
  const double half = 0.5 * filter.bins().increment();
  for (std::size_t i = 0; i < n; ++i) {
    if (!ends[i]) continue;
    const Eigen::Vector2i c = view.pixel(ends[i]->x, ends[i]->y);
    if (!ends[i]->wall) {
      image.dot(c.x(), c.y(), 1, palette::kScan);
      continue;
    }
    const double a = filter.bins().beam_angle(static_cast<std::uint32_t>(i)), r = ends[i]->range;
    const Eigen::Vector2i p0 = view.pixel(r * std::cos(a - half), r * std::sin(a - half));
    const Eigen::Vector2i p1 = view.pixel(r * std::cos(a + half), r * std::sin(a + half));
    for (int d = -1; d <= 1; ++d) image.line(p0.x() + d, p0.y(), p1.x() + d, p1.y(), palette::kWall);
    image.dot(c.x(), c.y(), 2, palette::kWall);
  }
}

/// The scan origin (the sensor's footprint) with a tick along +x.
void draw_sensor(RgbImage& image, const TopView& view) {
  const Eigen::Vector2i c = view.pixel(0.0, 0.0), tip = view.pixel(0.4, 0.0);
  for (int d = -1; d <= 1; ++d) image.line(c.x(), c.y() + d, tip.x(), tip.y() + d, palette::kScan);
  image.dot(c.x(), c.y(), 5, palette::kScan);
  image.dot(c.x(), c.y(), 3, travkit::viz::colors::kWhite);
  image.dot(c.x(), c.y(), 1, palette::kScan);
}

template <class Number>
std::string fixed(Number number, int decimals) {
  const double value = static_cast<double>(number);
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::vector<std::string> caption(const Options& o, const Filter& filter) {
  const travkit::pff::PffParams& p = filter.params();
  const travkit::pff::FrameStats& s = filter.stats();
  return {base_name(o.input) + (o.gravity ? "  (levelled)" : ""),
          "H_R " + fixed(p.robot_height_m, 2) + " M   H_F " + fixed(p.sensor_height_m(), 2) + " M   FOV " +
              fixed(p.fov_deg, 0) + "   R " + fixed(p.resolution_deg, 2) + " DEG   STAIRS " +
              (p.detect_holes ? "ON" : "OFF"),
          std::to_string(s.filled_bins) + "/" + std::to_string(filter.scan().ranges.size()) + " BEAMS FILLED   " +
              std::to_string(s.wall_bins) + " VIRTUAL WALLS   GRID 1 M"};
}

struct LegendItem {
  Rgb color;
  const char* label;
};

constexpr std::array<LegendItem, 8> kLegend = {{{palette::kObstacle, "obstacle"},
                                                {palette::kFloor, "floor"},
                                                {palette::kHole, "hole"},
                                                {palette::kAbove, "above h_r"},
                                                {palette::kClearance, "clearance"},
                                                {palette::kFaint, "outside fov/range"},
                                                {palette::kScan, "scan"},
                                                {palette::kWall, "virtual wall"}}};

/// The caption and the legend, flowed into rows no wider than `width`.
int legend_height(int width, int caption_lines) {
  int rows = 1, col = 8;
  for (const LegendItem& item : kLegend) {
    const int w = 2 * kLineHeight + text_width(item.label);
    if (col + w > width && col > 8) ++rows, col = 8;
    col += w;
  }
  return (caption_lines + rows) * kLineHeight + 16;
}

void draw_legend(RgbImage& image, int top, const std::vector<std::string>& lines) {
  int row = top + 8;
  for (const std::string& line : lines) {
    draw_text(image, 8, row, line, palette::kScan);
    row += kLineHeight;
  }
  int col = 8;
  for (const LegendItem& item : kLegend) {
    const int w = 2 * kLineHeight + text_width(item.label);
    if (col + w > image.width() && col > 8) row += kLineHeight, col = 8;
    const int swatch = kLineHeight / 2 - 2;
    image.dot(col + swatch, row + swatch - 2, swatch, item.color);
    draw_text(image, col + kLineHeight + 2, row, item.label, palette::kScan);
    col += w;
  }
}

template <class Cloud>
RgbImage render(const Options& o, const Filter& filter, const Cloud& cloud) {
  const std::vector<PicturePoint> points = classify_points(filter, cloud);
  const TopView view = choose_view(o, points);
  RgbImage map(view.width(), view.height(), travkit::viz::colors::kWhite);
  draw_grid(map, view);
  draw_points(map, view, points);
  draw_fov_edges(map, view, filter);
  draw_scan(map, view, filter);
  draw_sensor(map, view);

  const std::vector<std::string> lines = caption(o, filter);
  int width = map.width();
  for (const std::string& line : lines) width = std::max(width, text_width(line) + 16);
  RgbImage out(width, map.height() + legend_height(width, int(lines.size())), travkit::viz::colors::kWhite);
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c) out.set(c, r, map.at(c, r));
  out.line(0, map.height(), width - 1, map.height(), palette::kFovEdge);
  draw_legend(out, map.height(), lines);
  return out;
}

// ---------------------------------------------------------------- main

/// Where to look for the floor in the cloud's frame: up +z and forward +x
/// for a LiDAR, up -y and forward +z in a camera's optical frame (where a
/// camera looks down steeply, so the cone is wider).
travkit::pff::FloorCalibrationParams calibration_params(bool optical, const std::optional<Eigen::Vector3f>& gravity) {
  travkit::pff::FloorCalibrationParams c;
  if (optical) {
    c.up_in_sensor = {0.0f, -1.0f, 0.0f};
    c.forward_in_sensor = {0.0f, 0.0f, 1.0f};
    c.max_tilt_deg = 60.0f;
  }
  if (gravity) {
    // The scan's 0 rad: the nominal forward axis, unless gravity says the
    // cloud is stored on its side; then the sensor axis most nearly level.
    // Roll and pitch are reported against the nominal mounting, so up stays
    // nominal too, except for a cloud stored on its side.
    const Eigen::Vector3f up = gravity->normalized();
    if (std::abs(up.dot(c.forward_in_sensor.normalized())) > 0.9f) {
      c.up_in_sensor = up;
      const Eigen::Vector3f axes[] = {Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitZ()};
      c.forward_in_sensor = *std::min_element(std::begin(axes), std::end(axes), [&](const auto& a, const auto& b) {
        return std::abs(a.dot(up)) < std::abs(b.dot(up));
      });
    }
  }
  return c;
}

/// \throw UnusableInput when no floor was found.
void use_floor(const travkit::pff::FloorPlane& floor, const travkit::pff::FloorCalibrationParams& c,
               travkit::pff::PffParams& params) {
  if (!floor.found) {
    throw UnusableInput("--auto-floor: no floor plane found (" + std::to_string(floor.candidates) +
                        " candidate points below the sensor within " + travkit_examples::number_text(double(c.max_tilt_deg)) +
                        " deg of up): give --sensor-height and --pitch-deg instead, or --gravity to guide the search");
  }
  params.T_base_sensor = floor.T_base_sensor(c.forward_in_sensor);
}

int run_depth(const Options& o) {
  const bool png = ends_with(o.depth_path, ".png");
  const travkit::io::GrayImage image =
      png ? travkit::io::read_png_depth_file(o.depth_path)
          : travkit::io::read_pnm_file(o.depth_path, o.pgm_little_endian ? travkit::io::ByteOrder::kLittleEndian
                                                                         : travkit::io::ByteOrder::kBigEndian);
  travkit::sensors::PinholeIntrinsics k;
  k.fx = *o.fx;
  k.fy = *o.fy;
  k.cx = *o.cx;
  k.cy = *o.cy;
  k.width = image.width;
  k.height = image.height;
  k.depth_scale = o.depth_scale;
  k.range_min_m = o.depth_min_m;
  k.range_max_m = o.depth_max_m;
  k.validate();  // travkit::Error names the bad value: exit 2
  travkit::pff::PffParams params = make_params(o);
  // A depth image is always in the optical frame.
  params.T_base_sensor = travkit::make_pose<double>(0.0, 0.0, double(o.sensor_height_m), 0.0,
                                                    travkit::deg_to_rad(double(o.pitch_deg)), 0.0) *
                         travkit::sensors::T_body_optical();
  std::optional<travkit::pff::FloorPlane> floor;
  if (o.auto_floor) {
    const travkit::pff::FloorCalibrationParams c = calibration_params(true, o.gravity);
    travkit::pff::FloorCalibrator calibrator(c);
    floor = calibrator.fit_depth(image.pixels.data(), image.width, image.height, k, o.gravity);
    use_floor(*floor, c, params);
  }
  travkit::pff::DepthImageFilter filter(params, k);
  const std::optional<Eigen::Vector3f> gravity = levelling_gravity(o);
  const Timing timing = time_runs(o, [&] {
    if (gravity) {
      filter.process(image.pixels.data(), image.width, image.height, 0.0, *gravity);
    } else {
      filter.process(image.pixels.data(), image.width, image.height, 0.0);
    }
  });
  if (floor) print_floor(*floor);
  if (o.summary) {
    print_summary(o, filter, timing);
  } else {
    print_report(o, filter, timing);
  }
  if (nothing_kept(filter.stats())) {
    throw UnusableInput("all " + std::to_string(filter.stats().input_points) +
                        " pixels dropped: check --depth-scale (0.001 for millimetres), --depth-min/--depth-max "
                        "and the mounting");
  }
  if (!o.csv_path.empty()) write_csv(o.csv_path, filter);
  if (!o.png_path.empty()) {
    // The picture needs points: the image back-projected, through the cloud
    // filter with the same parameters (the two give the same scan).
    std::vector<Eigen::Vector3f> cloud;
    travkit::sensors::back_project(travkit::sensors::DepthRays(k), image.pixels.data(), image.width, image.height,
                                   cloud);
    Filter cloud_filter(params);
    if (gravity) {
      cloud_filter.process(cloud, 0.0, *gravity);
    } else {
      cloud_filter.process(cloud, 0.0);
    }
    travkit_examples::write_png(o.png_path, render(o, cloud_filter, cloud));
  }
  return 0;
}

int run(const Options& o) {
  if (!o.depth_path.empty()) return run_depth(o);
  const LoadedCloud loaded = load(o);
  travkit::pff::PffParams params = make_params(o);
  std::optional<travkit::pff::FloorPlane> floor;
  if (o.auto_floor) {
    const travkit::pff::FloorCalibrationParams c = calibration_params(o.rotate_optical, o.gravity);
    travkit::pff::FloorCalibrator calibrator(c);
    with_cloud(loaded, [&](const auto& cloud) { floor = calibrator.fit(cloud, o.gravity); });
    use_floor(*floor, c, params);
  }
  Filter filter(params);  // validates: travkit::Error names the bad field
  with_cloud(loaded, [&](const auto& cloud) {
    if (travkit::cloud_size(cloud) == 0) throw UnusableInput("'" + o.input + "' holds no points (POINTS 0)");
    const Timing timing = time_process(filter, cloud, o);
    if (floor) print_floor(*floor);
    if (o.summary) {
      print_summary(o, filter, timing);
    } else {
      print_report(o, filter, timing);
    }
    // After the report, whose counts back the message; no scan file of nothing.
    if (nothing_kept(filter.stats())) throw UnusableInput(explain_nothing_kept(o, filter, cloud));
    if (!o.csv_path.empty()) write_csv(o.csv_path, filter);
    if (!o.png_path.empty()) travkit_examples::write_png(o.png_path, render(o, filter, cloud));
  });
  return 0;
}

/// As kInputErrors, but a message that quotes a malformed cloud file shows
/// its line breaks and other control bytes as '?'.
constexpr travkit_examples::ErrorReport kErrors{2, travkit_examples::printable_line};

}  // namespace

int main(int argc, char** argv) {
  return travkit_examples::run_main("pff_scan", kErrors, [&] {
    const Options options = parse_args(argc, argv);
    return options.help ? travkit_examples::print_help(kHelp) : run(options);
  });
}
