// Builds an occupancy grid from a CARMEN log (text or gzip) by inserting every FLASER
// scan at the laser pose written on its line, and saves it as a ROS
// map_server map (PGM + YAML). A log whose poses were corrected (by SLAM)
// gives a clean map; a raw log gives its odometry's map, drift and all.
//
//   map_from_log --log FILE --resolution M --out map.yaml [--max-range M] [--margin M]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "carmen_file.hpp"
#include "cli.hpp"
#include "input_checks.hpp"
#include "travkit/localization/carmen_log.hpp"
#include "travkit/mapping/map_file.hpp"
#include "travkit/mapping/scan_insertion.hpp"

namespace {

using travkit_examples::UnusableInput;
using travkit_examples::UsageError;

constexpr const char* kHelp = R"(usage: map_from_log --log FILE --resolution M --out map.yaml [options]

Inserts every FLASER scan of a CARMEN log at the laser pose of its line
(x y theta) into an occupancy grid and writes it as a map_server map:
map.yaml and map.pgm beside it. The map is in the log's frame. Beams are
spaced by the log's laser-resolution PARAM when it has one, else spread
over 180 deg; stdout says which, and what the log held.

  --log FILE        the CARMEN log, text or gzip (required)
  --resolution M    cell side [m] (required), in [0.01, 1]
  --out FILE        the map YAML to write (required); the PGM gets its name
  --max-range M     readings at or beyond this are "no return" [m], > 0 (default 30);
                    81.91 (SICK's code) always is
  --margin M        free border around what was seen [m], in [0, 100] (default 1)
  -h, --help        this text

FLASER lines whose laser pose is NaN or infinite are skipped (stderr says
how many). Exit status: 0 on success; 1 when nothing in the log was usable
(no FLASER line, no finite laser pose, no beam that hit anything: stderr
says which) or the map cannot be written; 2 for bad arguments or an
unreadable or malformed log.
)";

struct Options {
  std::string log_path;
  std::string out_path;
  double resolution_m = 0.0;
  double max_range_m = 30.0;
  double margin_m = 1.0;
  bool help = false;
};

Options parse_args(int argc, char** argv) {
  Options o;
  travkit_examples::parse_flags(
      argc, argv,
      [&](const std::string& flag) {
        if (flag != "--help" && flag != "-h") return false;
        o.help = true;
        return true;
      },
      [](const std::string& flag) {
        return flag == "--log" || flag == "--resolution" || flag == "--out" || flag == "--max-range" ||
               flag == "--margin";
      },
      [&](const std::string& flag, const std::string& v) {
        if (flag == "--log") {
          o.log_path = v;
        } else if (flag == "--out") {
          o.out_path = v;
        } else if (flag == "--resolution") {
          o.resolution_m = double(travkit_examples::parse_in_range(flag, v, 0.01f, 1.0f));
        } else if (flag == "--max-range") {
          o.max_range_m = double(travkit_examples::parse_positive(flag, v));
        } else {
          o.margin_m = double(travkit_examples::parse_in_range(flag, v, 0.0f, 100.0f));
        }
      });
  if (o.help) return o;
  if (o.log_path.empty()) throw UsageError("--log FILE is required (see --help)");
  if (o.resolution_m == 0.0) throw UsageError("--resolution M is required (see --help)");
  if (o.out_path.empty()) throw UsageError("--out map.yaml is required (see --help)");
  return o;
}

int run(const Options& o) {
  travkit::localization::CarmenLog log = travkit_examples::read_carmen_log_any(o.log_path);
  const std::string spacing = travkit_examples::use_logged_beam_spacing(log);
  std::printf("map_from_log: read %s; %s\n", travkit_examples::carmen_log_summary(log).c_str(), spacing.c_str());
  if (log.lasers.empty()) throw UnusableInput(travkit_examples::no_flaser_line(o.log_path, log));
  // A scan without a finite pose has no place in the map (insert_scan refuses it).
  std::vector<std::size_t> no_pose;
  for (const auto& laser : log.lasers) {
    if (!travkit_examples::finite_pose(laser.laser_pose)) no_pose.push_back(laser.line);
  }
  if (no_pose.size() == log.lasers.size()) {
    throw UnusableInput("'" + o.log_path + "': all " + std::to_string(log.lasers.size()) +
                        " FLASER lines have a NaN or infinite laser pose (x y theta): no scan can be placed");
  }
  // Bounds of the laser poses and of every end point within range.
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  const auto extend = [&](double x, double y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  };
  for (const auto& laser : log.lasers) {
    const travkit::Pose2& p = laser.laser_pose;
    if (!travkit_examples::finite_pose(p)) continue;
    extend(p.x, p.y);
    for (std::size_t k = 0; k < laser.scan.ranges.size(); ++k) {
      const double r = double(laser.scan.ranges[k]);
      if (!(std::isfinite(r) && r < o.max_range_m)) continue;
      const double a = p.yaw + double(laser.scan.angle(k));
      extend(p.x + r * std::cos(a), p.y + r * std::sin(a));
    }
  }
  const double cells_x = std::ceil((x1 - x0 + 2.0 * o.margin_m) / o.resolution_m) + 1.0;
  const double cells_y = std::ceil((y1 - y0 + 2.0 * o.margin_m) / o.resolution_m) + 1.0;
  if (!(cells_x * cells_y <= double(travkit::mapping::kMaxGridCells))) {
    travkit::detail::throw_error("the log covers ", x1 - x0, " x ", y1 - y0, " m: too many cells at ", o.resolution_m,
                                 " m (use a coarser --resolution or a shorter --max-range)");
  }
  travkit::mapping::OccupancyGrid grid(static_cast<int>(cells_x), static_cast<int>(cells_y), o.resolution_m,
                                       travkit::Pose2{x0 - o.margin_m, y0 - o.margin_m, 0.0});
  travkit::LaserScan scan;
  std::size_t hits = 0, cleared = 0, ignored = 0;
  for (const auto& laser : log.lasers) {
    if (!travkit_examples::finite_pose(laser.laser_pose)) continue;
    scan = laser.scan;
    scan.range_max = static_cast<float>(std::min(double(scan.range_max), o.max_range_m));
    const travkit::mapping::InsertionStats inserted = travkit::mapping::insert_scan(grid, scan, laser.laser_pose);
    hits += inserted.beams_hit;
    cleared += inserted.beams_cleared;
    ignored += inserted.beams_ignored;
  }
  const std::size_t scans = log.lasers.size() - no_pose.size();
  if (hits == 0) {
    throw UnusableInput("'" + o.log_path + "': no beam of the " + std::to_string(scans) +
                        " scans hit anything below --max-range " + travkit_examples::number_text(o.max_range_m) +
                        " m (" + std::to_string(cleared) + " no-return, " + std::to_string(ignored) +
                        " too close or invalid): is --max-range too short, or the ranges not in metres?");
  }
  if (!no_pose.empty()) {
    std::fprintf(stderr, "map_from_log: skipped %zu of %zu FLASER lines whose laser pose is NaN or infinite (%s)\n",
                 no_pose.size(), log.lasers.size(), travkit_examples::line_list(no_pose).c_str());
  }
  try {
    travkit::mapping::write_map(grid, o.out_path);
  } catch (const travkit::Error& e) {
    throw std::runtime_error(e.what());  // an output problem: exit 1, not 2
  }
  std::printf("map_from_log: %zu scans inserted at their laser poses (%zu skipped), %zu beams hit, %zu no-return, %zu "
              "too close or invalid; %d x %d cells at %.3f m, origin (%.2f, %.2f) -> %s\n",
              scans, no_pose.size(), hits, cleared, ignored, grid.width(), grid.height(), o.resolution_m,
              grid.origin().x, grid.origin().y, o.out_path.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return travkit_examples::run_main("map_from_log", travkit_examples::kInputErrors, [&] {
    const Options options = parse_args(argc, argv);
    return options.help ? travkit_examples::print_help(kHelp) : run(options);
  });
}
