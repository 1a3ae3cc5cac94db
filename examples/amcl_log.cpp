// Runs AMCL over a CARMEN log on a map_server map: motion from the
// odometry fields of the FLASER lines, the sensor model from their ranges.
// Writes the estimated pose for every FLASER line as CSV next to that
// line's laser pose (ref_*), so a log with corrected poses can be scored,
// and a picture of the map with both paths.
//
//   amcl_log --log FILE --map map.yaml [--init-from-log | --global]
//            [--particles-max N] [--seed N] --out poses.csv [--png out.png]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli.hpp"
#include "input_checks.hpp"
#include "map_pictures.hpp"
#include "png_writer.hpp"
#include "travkit/localization/amcl.hpp"
#include "travkit/localization/carmen_log.hpp"
#include "travkit/mapping/map_file.hpp"

namespace {

using travkit::Pose2;
using travkit_examples::finite_pose;
using travkit_examples::line_list;
using travkit_examples::UnusableInput;
using travkit_examples::UsageError;

constexpr const char* kHelp = R"(usage: amcl_log --log FILE --map map.yaml [--init-from-log | --global] --out poses.csv [options]

Adaptive Monte-Carlo localisation over a CARMEN log: each FLASER line's
odometry fields drive the motion model, its ranges the likelihood field.
The map must be in the frame of the log's laser poses (map_from_log makes
one). One CSV row per FLASER line: t,x,y,yaw,ref_x,ref_y,ref_yaw, where
t is the line's ipc_timestamp [s], x,y,yaw the estimated laser pose (the
last AMCL estimate moved on by the odometry since) and ref_* the line's
laser-pose fields.

  --log FILE            the CARMEN log (required)
  --map FILE            map_server YAML (required)
  --init-from-log       start at the first line's laser pose (default)
  --global              start with particles over all free space
  --particles-max N     most particles (default 5000; a global start uses them all)
  --particles-min N     fewest particles (default 500)
  --seed N              random seed (default 1)
  --laser-offset X,Y,YAW  the laser's pose on the robot [m, m, rad] (default 0,0,0)
  --max-range M         readings at or beyond this are "no return" [m] (default 30)
  --out FILE            the CSV (required)
  --png FILE            the map with the estimated path (red) and the logged one (green)
  -h, --help            this text

FLASER lines whose odometry is NaN or infinite get no update (their CSV row
has nan estimates) and lines without a finite estimate or laser pose are
left out of the RMS; stderr says how many and which. Exit status: 0 on
success; 1 when nothing in the log was usable (no FLASER line, no finite
odometry, no beam in any update, no line to score: stderr says which, and
no CSV is left) or an output file cannot be written; 2 for bad arguments or
an unreadable or malformed log or map.
)";

struct Options {
  std::string log_path, map_path, out_path, png_path;
  bool global = false, init_from_log = false, help = false;
  std::size_t particles_max = 5000, particles_min = 500;
  std::uint64_t seed = 1;
  Pose2 laser_offset;
  double max_range_m = 30.0;
};

/// A CSV field: "nan" spelled out (some C libraries print "-nan").
std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", v);
  return text;
}

Options parse_args(int argc, char** argv) {
  Options o;
  const auto on_switch = [&](const std::string& flag) {
    if (flag == "--help" || flag == "-h") {
      o.help = true;
    } else if (flag == "--global") {
      o.global = true;
    } else if (flag == "--init-from-log") {
      o.init_from_log = true;
    } else {
      return false;
    }
    return true;
  };
  const auto takes_value = [](const std::string& flag) {
    for (const char* f : {"--log", "--map", "--out", "--png", "--particles-max", "--particles-min", "--seed",
                          "--laser-offset", "--max-range"}) {
      if (flag == f) return true;
    }
    return false;
  };
  const auto on_value = [&](const std::string& flag, const std::string& v) {
    if (flag == "--log") {
      o.log_path = v;
    } else if (flag == "--map") {
      o.map_path = v;
    } else if (flag == "--out") {
      o.out_path = v;
    } else if (flag == "--png") {
      o.png_path = v;
    } else if (flag == "--particles-max") {
      o.particles_max = travkit_examples::parse_count(flag, v, 1, 1 << 24);
    } else if (flag == "--particles-min") {
      o.particles_min = travkit_examples::parse_count(flag, v, 1, 1 << 24);
    } else if (flag == "--seed") {
      // Parsed as text: a float would round seeds above 2^24.
      if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos || v.size() > 19) {
        throw UsageError("--seed: '" + v + "' must be a whole number");
      }
      o.seed = std::stoull(v);
    } else if (flag == "--laser-offset") {
      const std::vector<float> p = travkit_examples::parse_list(flag, v, 3);
      o.laser_offset = {double(p[0]), double(p[1]), double(p[2])};
    } else {
      o.max_range_m = double(travkit_examples::parse_positive(flag, v));
    }
  };
  travkit_examples::parse_flags(argc, argv, on_switch, takes_value, on_value);
  if (o.help) return o;
  if (o.log_path.empty()) throw UsageError("--log FILE is required (see --help)");
  if (o.map_path.empty()) throw UsageError("--map FILE is required (see --help)");
  if (o.out_path.empty()) throw UsageError("--out FILE is required (see --help)");
  if (o.global && o.init_from_log) throw UsageError("--global and --init-from-log exclude each other");
  if (o.particles_min > o.particles_max) throw UsageError("--particles-min must not exceed --particles-max");
  return o;
}

/// The FLASER lines the filter can use: the first with finite odometry (and,
/// starting from the log, a finite laser pose), and the line numbers of
/// those whose odometry is not finite. \throw UnusableInput when there is none.
struct UsableLines {
  std::size_t first = 0;                 ///< index into log.lasers of the first line to use
  std::vector<std::size_t> no_odometry;  ///< line numbers (in the file) of the lines skipped
};

UsableLines usable_lines(const Options& o, const travkit::localization::CarmenLog& log) {
  if (log.lasers.empty()) throw UnusableInput(travkit_examples::no_flaser_line(o.log_path, log));
  UsableLines usable;
  usable.first = log.lasers.size();
  for (std::size_t k = 0; k < log.lasers.size(); ++k) {
    const auto& laser = log.lasers[k];
    if (!finite_pose(laser.odometry)) {
      usable.no_odometry.push_back(laser.line);
    } else if (usable.first == log.lasers.size() && (o.global || finite_pose(laser.laser_pose))) {
      usable.first = k;
    }
  }
  const std::string source = "'" + o.log_path + "': ";
  if (usable.no_odometry.size() == log.lasers.size()) {
    throw UnusableInput(source + "all " + std::to_string(log.lasers.size()) +
                        " FLASER lines have a NaN or infinite odometry pose: nothing to move the particles with");
  }
  if (usable.first == log.lasers.size()) {
    throw UnusableInput(source + "no FLASER line with finite odometry has a finite laser pose to start from: use "
                        "--global");
  }
  return usable;
}

int run(const Options& o) {
  const travkit::localization::CarmenLog log = travkit::localization::read_carmen_log_file(o.log_path);
  const UsableLines usable = usable_lines(o, log);
  const travkit::mapping::MapFile map = travkit::mapping::read_map(o.map_path);

  travkit::localization::AmclParams params;
  params.min_particles = o.particles_min;
  params.max_particles = o.particles_max;
  params.likelihood.max_range_m = o.max_range_m;
  travkit::localization::Amcl amcl(map.grid, params, o.seed);
  const Pose2 T_base_laser = o.laser_offset;
  if (o.global) {
    amcl.initialize_global();
  } else {
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    cov.diagonal() << 0.25 * 0.25, 0.25 * 0.25, travkit::deg_to_rad(10.0) * travkit::deg_to_rad(10.0);
    amcl.initialize(log.lasers[usable.first].laser_pose * T_base_laser.inverse(), cov);
  }

  std::ofstream csv(o.out_path);
  if (!csv) throw std::runtime_error("cannot create '" + o.out_path + "'");
  csv << std::fixed << std::setprecision(6);
  csv << "t,x,y,yaw,ref_x,ref_y,ref_yaw\n";
  std::vector<Pose2> estimated, logged;
  Pose2 odometry_at_estimate = log.lasers[usable.first].odometry;
  std::size_t updates = 0, blind_updates = 0;
  std::vector<std::size_t> no_reference, no_estimate;  // FLASER line numbers left out of the RMS
  double seconds = 0.0, sum_sq = 0.0, sum_yaw_sq = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < log.lasers.size(); ++k) {
    const auto& laser = log.lasers[k];
    const Pose2& ref = laser.laser_pose;
    // Amcl::update takes odometry as given: one NaN pose would turn every
    // particle into NaN, so such lines get no update and no estimate; nor
    // do the lines before the start.
    const bool usable_line = k >= usable.first && finite_pose(laser.odometry);
    Pose2 est{std::nan(""), std::nan(""), std::nan("")};
    if (usable_line) {
      const auto t0 = std::chrono::steady_clock::now();
      if (amcl.update(laser.odometry, laser.scan, T_base_laser)) {
        ++updates;
        blind_updates += amcl.last_update().beams_used == 0 ? 1 : 0;
        odometry_at_estimate = laser.odometry;
      }
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      // The last estimate moved on by the odometry since it was made.
      const Pose2 base = amcl.estimate().pose * (odometry_at_estimate.inverse() * laser.odometry);
      est = base * T_base_laser;
    }
    csv << laser.timestamp << ',' << csv_number(est.x) << ',' << csv_number(est.y) << ',' << csv_number(est.yaw)
        << ',' << csv_number(ref.x) << ',' << csv_number(ref.y) << ',' << csv_number(ref.yaw) << '\n';
    if (!usable_line) continue;  // counted in usable.no_odometry, or before the start
    if (!finite_pose(est)) {
      no_estimate.push_back(laser.line);
      continue;
    }
    if (!finite_pose(ref)) {
      no_reference.push_back(laser.line);
      continue;
    }
    const double d = std::hypot(est.x - ref.x, est.y - ref.y);
    const double a = travkit::angle_difference(est.yaw, ref.yaw);
    sum_sq += d * d;
    sum_yaw_sq += a * a;
    worst = std::max(worst, d);
    estimated.push_back(est);
    logged.push_back(ref);
  }
  csv.close();
  if (!csv) throw std::runtime_error("writing '" + o.out_path + "' failed");

  // Nothing usable: no CSV of estimates that used no measurement.
  const auto refuse = [&](const std::string& why) {
    std::remove(o.out_path.c_str());
    throw UnusableInput("'" + o.log_path + "': " + why);
  };
  if (updates > 0 && blind_updates == updates) {
    refuse("none of the " + std::to_string(updates) +
           " updates had a usable beam (every range a no-return, at or beyond --max-range " +
           travkit_examples::number_text(o.max_range_m) + " m, or invalid): is --max-range too short?");
  }
  if (estimated.empty()) {
    refuse("no line has both a finite estimate and a finite laser pose to score (" +
           std::to_string(no_estimate.size()) + " without an estimate, " + std::to_string(no_reference.size()) +
           " without a laser pose)");
  }
  const std::size_t lines = log.lasers.size();
  if (!usable.no_odometry.empty()) {
    std::fprintf(stderr,
                 "amcl_log: skipped %zu of %zu FLASER lines whose odometry is NaN or infinite (%s): no update, nan "
                 "in the CSV, not in the RMS\n",
                 usable.no_odometry.size(), lines, line_list(usable.no_odometry).c_str());
  }
  if (usable.first > 0) {
    std::fprintf(stderr, "amcl_log: started at line %zu, the first with a finite %s: no estimate before it\n",
                 log.lasers[usable.first].line, o.global ? "odometry" : "laser pose and odometry");
  }
  if (!no_reference.empty()) {
    std::fprintf(stderr, "amcl_log: %zu lines have a NaN or infinite laser pose (%s): not in the RMS\n",
                 no_reference.size(), line_list(no_reference).c_str());
  }
  if (!no_estimate.empty()) {
    std::fprintf(stderr, "amcl_log: %zu lines got no finite estimate (%s): not in the RMS\n", no_estimate.size(),
                 line_list(no_estimate).c_str());
  }
  if (blind_updates > 0) {
    std::fprintf(stderr, "amcl_log: %zu of %zu updates had no usable beam (motion only)\n", blind_updates, updates);
  }
  const double n = double(estimated.size());
  std::printf(
      "amcl_log: %zu FLASER lines, %zu updates (%.2f ms each on average), %zu particles at the end\n"
      "amcl_log: estimate vs the log's laser poses over %zu lines: RMS %.3f m, %.2f deg; max %.3f m; final %.3f m\n",
      lines, updates, updates > 0 ? 1e3 * seconds / double(updates) : 0.0, amcl.particles().size(), estimated.size(),
      std::sqrt(sum_sq / n), travkit::rad_to_deg(std::sqrt(sum_yaw_sq / n)), worst,
      std::hypot(estimated.back().x - logged.back().x, estimated.back().y - logged.back().y));
  if (!o.png_path.empty()) {
    const int scale = std::max(1, 1200 / std::max(map.grid.width(), map.grid.height()));
    travkit_examples::MapPicture picture(map.grid, scale);
    picture.draw_route(logged, {0, 170, 0});
    picture.draw_route(estimated, {220, 0, 0});
    travkit_examples::write_png(o.png_path, picture.image());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return travkit_examples::run_main("amcl_log", travkit_examples::kInputErrors, [&] {
    const Options options = parse_args(argc, argv);
    return options.help ? travkit_examples::print_help(kHelp) : run(options);
  });
}
