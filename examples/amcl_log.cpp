// Runs AMCL over a CARMEN log (text or gzip) on a map_server map: motion
// from the raw ODOM lines (or the FLASER lines' odometry fields), the
// sensor model from the FLASER ranges. Writes the estimated pose for every
// FLASER line as CSV next to that line's laser pose (ref_*), so a log with
// corrected poses can be scored, and a picture of the map with both paths.
//
//   amcl_log --log FILE --map map.yaml [--init-from-log | --global]
//            [--odometry odom|flaser] [--particles-max N] [--seed N]
//            [--kidnap-after M] --out poses.csv [--png out.png]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "carmen_file.hpp"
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
using travkit_examples::number_text;
using travkit_examples::UnusableInput;
using travkit_examples::UsageError;

constexpr const char* kHelp = R"(usage: amcl_log --log FILE --map map.yaml [--init-from-log | --global] --out poses.csv [options]

Adaptive Monte-Carlo localisation over a CARMEN log (text or gzip): the
robot's odometry drives the motion model, each FLASER line's ranges the
likelihood field. The map must be in the frame of the log's laser poses
(map_from_log makes one). One CSV row per FLASER line (but those a
kidnapping skips): t,x,y,yaw,ref_x,ref_y,ref_yaw,state,particles, where
t is the line's ipc_timestamp [s], x,y,yaw the estimated laser pose (the
heaviest particle cluster's mean at the last update, moved on by the
odometry since), ref_* the line's laser-pose fields, state the filter's
(converged, ambiguous, lost; skipped for a line without an update),
particles its particle count, cluster_weight the share of the weight in
the heaviest cluster and fit w_fast / w_slow, how well the scans fit the
map now against the long-term average (recovery starts below 1 - --recovery-min-p),
w_best the best particle's per-beam likelihood [1/m] and see_through the share
of beams that pass through a mapped wall at the estimate.

  --log FILE            the CARMEN log, text or gzip (required)
  --map FILE            map_server YAML (required)
  --init-from-log       start at the first line's laser pose (default)
  --global              start with particles over all free space
  --odometry SOURCE     odom: the raw ODOM lines at each scan's time, interpolated
                        between the lines around the scan when their stamps allow,
                        else the last one before it (ODOM lines stamped 0 are copies
                        of corrected poses and are not used); flaser: the FLASER
                        line's odometry fields.
                        Default odom when the log has raw ODOM lines, else flaser
  --particles-max N     most particles (default 5000; a global start uses them all)
  --particles-min N     fewest particles (default 500)
  --seed N              random seed (default 1)
  --laser-offset X,Y,YAW  the laser's pose on the robot [m, m, rad] (default: the
                        log's PARAM robot_frontlaser_offset ahead of the base, else 0,0,0)
  --max-range M         readings at or beyond this are "no return" [m] (default 30)
  --recovery-min-p P    random particles only when the fit w_fast / w_slow falls below
                        1 - P, in [0, 0.999] (default 0.05; 0.9 for crowded
                        scenes, see docs/localization.md)
  --recovery-see-through S  and only while the share of beams seeing through mapped
                        walls at the estimate averages at least S, in [0, 1] (default 0.2)
  --kidnap-after M      a kidnapping test: after M m of travel the robot is carried,
                        unseen by odometry, to the first later scan at least
                        --kidnap-distance from where it was; stdout says how far it
                        travelled before the estimate was back within 0.5 m for good
  --kidnap-distance M   how far the robot is carried [m] (default 5)
  --out FILE            the CSV (required)
  --png FILE            the map with the estimated path (red) and the logged one (green)
  -h, --help            this text

Beams are spaced by the log's laser-resolution PARAM when it has one, else
spread over 180 deg. stdout says what was read, which odometry and offset
were used, and the scores: RMS position and yaw error, the largest error,
the share of lines more than 0.5 m off, and the travel after which the
estimate stayed within 0.5 m.

FLASER lines whose odometry is NaN or infinite (or, with ODOM lines, that
no raw ODOM line precedes) get no update (their CSV row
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
  bool laser_offset_given = false;
  std::string odometry;  ///< "odom", "flaser" or empty: odom when the log has raw ODOM lines
  double max_range_m = 30.0;
  double kidnap_after_m = -1.0;  ///< < 0: no kidnapping
  double kidnap_distance_m = 5.0;
  double recovery_min_p = travkit::localization::AmclParams{}.recovery_min_p;
  double recovery_see_through = travkit::localization::AmclParams{}.recovery_see_through;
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
                          "--laser-offset", "--max-range", "--odometry", "--kidnap-after", "--kidnap-distance", "--recovery-min-p", "--recovery-see-through"}) {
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
      o.laser_offset_given = true;
    } else if (flag == "--odometry") {
      if (v != "odom" && v != "flaser") throw UsageError("--odometry: '" + v + "' must be odom or flaser");
      o.odometry = v;
    } else if (flag == "--recovery-min-p") {
      o.recovery_min_p = double(travkit_examples::parse_in_range(flag, v, 0.0f, 0.999f));
    } else if (flag == "--recovery-see-through") {
      o.recovery_see_through = double(travkit_examples::parse_in_range(flag, v, 0.0f, 1.0f));
    } else if (flag == "--kidnap-after") {
      o.kidnap_after_m = double(travkit_examples::parse_in_range(flag, v, 0.0f, 1e6f));
    } else if (flag == "--kidnap-distance") {
      o.kidnap_distance_m = double(travkit_examples::parse_in_range(flag, v, 0.1f, 1e4f));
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

UsableLines usable_lines(const Options& o, const travkit::localization::CarmenLog& log,
                         const std::vector<Pose2>& odometry) {
  UsableLines usable;
  usable.first = log.lasers.size();
  for (std::size_t k = 0; k < log.lasers.size(); ++k) {
    const auto& laser = log.lasers[k];
    if (!finite_pose(odometry[k])) {
      usable.no_odometry.push_back(laser.line);
    } else if (usable.first == log.lasers.size() && (o.global || finite_pose(laser.laser_pose))) {
      usable.first = k;
    }
  }
  const std::string source = "'" + o.log_path + "': ";
  if (usable.no_odometry.size() == log.lasers.size()) {
    throw UnusableInput(source + "all " + std::to_string(log.lasers.size()) +
                        " FLASER lines have no finite odometry pose (NaN or infinite, or no raw ODOM line before "
                        "them): nothing to move the particles with");
  }
  if (usable.first == log.lasers.size()) {
    throw UnusableInput(source + "no FLASER line with finite odometry has a finite laser pose to start from: use "
                        "--global");
  }
  return usable;
}

/// Where each FLASER line's odometry comes from, and the poses.
struct ScanOdometry {
  std::vector<Pose2> poses;  ///< one per FLASER line; NaN where there is none
  std::string source;        ///< for the user
};

ScanOdometry scan_odometry(const Options& o, const travkit::localization::CarmenLog& log) {
  const Pose2 none{std::nan(""), std::nan(""), std::nan("")};
  std::size_t raw = 0;
  for (const auto& odometry : log.odometry) raw += travkit::localization::is_raw_odometry(odometry) ? 1 : 0;
  const bool use_odom = o.odometry == "odom" || (o.odometry.empty() && raw > 0);
  ScanOdometry out;
  if (use_odom) {
    if (raw == 0) {
      const std::string what = log.odometry.empty() ? std::string("no ODOM line at all")
                                                    : "its " + std::to_string(log.odometry.size()) +
                                                          " ODOM lines are all stamped 0, copies of corrected poses";
      throw UnusableInput("'" + o.log_path + "': --odometry odom, but the log has no raw ODOM line (" + what +
                          "): use --odometry flaser");
    }
    for (const auto& pose : travkit::localization::raw_odometry_at_scans(log)) out.poses.push_back(pose.value_or(none));
    out.source = "raw ODOM lines at each scan's time (" + std::to_string(raw) + " raw ODOM lines; " +
                 std::to_string(log.odometry.size() - raw) + " stamped 0 left out)";
    return out;
  }
  std::size_t equal_to_laser_pose = 0;
  for (const auto& laser : log.lasers) {
    out.poses.push_back(laser.odometry);
    const bool same = laser.odometry.x == laser.laser_pose.x && laser.odometry.y == laser.laser_pose.y &&
                      laser.odometry.yaw == laser.laser_pose.yaw;
    equal_to_laser_pose += same ? 1 : 0;
  }
  out.source = "the FLASER lines' odometry fields";
  if (equal_to_laser_pose == log.lasers.size()) {
    out.source += " (WARNING: on every line they equal the laser pose, as in corrected logs: the filter is being "
                  "fed the reference it is scored against)";
  }
  return out;
}

/// The laser's pose on the robot: the flag, else the log's PARAM, else 0.
Pose2 laser_offset(const Options& o, const travkit::localization::CarmenLog& log, std::string& said) {
  if (o.laser_offset_given) {
    said = "--laser-offset";
    return o.laser_offset;
  }
  if (const std::optional<double> ahead = travkit::localization::carmen_param(log, "robot_frontlaser_offset")) {
    said = "PARAM robot_frontlaser_offset";
    return {*ahead, 0.0, 0.0};
  }
  said = "none given, none in the log";
  return {};
}

/// Per-line errors against the reference, in feeding order, for the scores.
struct Scored {
  double error_m;
  double yaw_error_rad;
  double travel_m;  ///< reference path length fed so far
};

/// The travel at the first line from which every later line (from index
/// `from`) is within `tolerance_m`; NaN when the last line is not.
double settled_travel(const std::vector<Scored>& rows, std::size_t from, double tolerance_m) {
  std::size_t first_good = rows.size();
  for (std::size_t k = rows.size(); k > from; --k) {
    if (!(rows[k - 1].error_m < tolerance_m)) break;
    first_good = k - 1;
  }
  if (first_good == rows.size()) return std::nan("");
  return rows[first_good].travel_m - (from < rows.size() ? rows[from].travel_m : 0.0);
}

int run(const Options& o) {
  travkit::localization::CarmenLog log = travkit_examples::read_carmen_log_any(o.log_path);
  const std::string spacing = travkit_examples::use_logged_beam_spacing(log);
  std::printf("amcl_log: read %s; %s\n", travkit_examples::carmen_log_summary(log).c_str(), spacing.c_str());
  if (log.lasers.empty()) throw UnusableInput(travkit_examples::no_flaser_line(o.log_path, log));
  const ScanOdometry odometry = scan_odometry(o, log);
  const UsableLines usable = usable_lines(o, log, odometry.poses);
  const travkit::mapping::MapFile map = travkit::mapping::read_map(o.map_path);
  std::string offset_source;
  const Pose2 T_base_laser = laser_offset(o, log, offset_source);
  std::printf("amcl_log: odometry from %s; laser at (%.3f, %.3f, %.3f) on the robot (%s)\n", odometry.source.c_str(),
              T_base_laser.x, T_base_laser.y, T_base_laser.yaw, offset_source.c_str());

  travkit::localization::AmclParams params;
  params.min_particles = o.particles_min;
  params.max_particles = o.particles_max;
  params.likelihood.max_range_m = o.max_range_m;
  params.recovery_min_p = o.recovery_min_p;
  params.recovery_see_through = o.recovery_see_through;
  travkit::localization::Amcl amcl(map.grid, params, o.seed);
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
  csv << "t,x,y,yaw,ref_x,ref_y,ref_yaw,state,particles,cluster_weight,fit,w_best,see_through\n";
  std::vector<Pose2> estimated, logged;
  std::vector<Scored> scored;
  // Odometry as the filter sees it: a kidnapping re-bases the log's
  // odometry so the carry shows no motion.
  Pose2 odometry_rebase;
  Pose2 odometry_at_estimate = odometry.poses[usable.first];
  std::size_t updates = 0, blind_updates = 0, particle_sum = 0, retried = 0, fewest = params.max_particles, most = 0;
  std::size_t kidnap_row = std::size_t(-1), kidnap_line = 0;
  std::vector<std::size_t> no_reference, no_estimate, rejected;  // FLASER line numbers
  double seconds = 0.0, travel = 0.0;
  const Pose2* previous_ref = nullptr;
  const auto write_row = [&](const travkit::localization::CarmenLaser& line, const Pose2& est, const char* state,
                              std::size_t particles, double cluster_weight, double fit, double w_best,
                              double see_through) {
    csv << line.timestamp << ',' << csv_number(est.x) << ',' << csv_number(est.y) << ',' << csv_number(est.yaw)
        << ',' << csv_number(line.laser_pose.x) << ',' << csv_number(line.laser_pose.y) << ','
        << csv_number(line.laser_pose.yaw) << ',' << state << ',' << particles << ',' << csv_number(cluster_weight)
        << ',' << csv_number(fit) << ',' << csv_number(w_best) << ',' << csv_number(see_through) << '\n';
  };
  for (std::size_t k = 0; k < log.lasers.size(); ++k) {
    const auto& laser = log.lasers[k];
    const Pose2& ref = laser.laser_pose;
    if (k < usable.first || !finite_pose(odometry.poses[k])) {  // counted in usable.no_odometry
      write_row(laser, {std::nan(""), std::nan(""), std::nan("")}, "skipped", 0, std::nan(""), std::nan(""), std::nan(""),
                std::nan(""));
      continue;
    }
    if (o.kidnap_after_m >= 0.0 && kidnap_row == std::size_t(-1) && travel >= o.kidnap_after_m &&
        finite_pose(ref)) {
      // Carry the robot to the first later scan far enough away.
      std::size_t j = k + 1;
      while (j < log.lasers.size() &&
             !(finite_pose(log.lasers[j].laser_pose) && finite_pose(odometry.poses[j]) &&
               std::hypot(log.lasers[j].laser_pose.x - ref.x, log.lasers[j].laser_pose.y - ref.y) >=
                   o.kidnap_distance_m)) {
        ++j;
      }
      if (j == log.lasers.size()) {
        throw UnusableInput("'" + o.log_path + "': no scan after " + number_text(travel) + " m of travel is " +
                            number_text(o.kidnap_distance_m) + " m from there: nowhere to carry the robot");
      }
      odometry_rebase = (odometry_rebase * odometry.poses[k]) * odometry.poses[j].inverse();
      kidnap_row = scored.size();
      kidnap_line = log.lasers[j].line;
      k = j;
      previous_ref = nullptr;  // the carry is not travel
    }
    const auto& fed = log.lasers[k];
    const Pose2& fed_ref = fed.laser_pose;
    const Pose2 odom = odometry_rebase * odometry.poses[k];
    const auto t0 = std::chrono::steady_clock::now();
    if (amcl.update(odom, fed.scan, T_base_laser)) {
      ++updates;
      blind_updates += amcl.last_update().beams_used == 0 ? 1 : 0;
      odometry_at_estimate = odom;
      particle_sum += amcl.last_update().particles;
      retried += amcl.last_update().motion_retried ? 1 : 0;
      fewest = std::min(fewest, amcl.last_update().particles);
      most = std::max(most, amcl.last_update().particles);
    } else if (amcl.rejected_updates() > rejected.size()) {
      rejected.push_back(fed.line);
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // The last estimate moved on by the odometry since it was made.
    const Pose2 est = amcl.estimate().pose * (odometry_at_estimate.inverse() * odom) * T_base_laser;
    const auto& stats = amcl.last_update();
    write_row(fed, est, to_string(amcl.state()), amcl.particles().size(), stats.cluster_weight,
              stats.w_slow > 0.0 ? stats.w_fast / stats.w_slow : std::nan(""), stats.w_best, stats.see_through);
    if (!finite_pose(est)) {
      no_estimate.push_back(fed.line);
      continue;
    }
    if (!finite_pose(fed_ref)) {
      no_reference.push_back(fed.line);
      continue;
    }
    if (previous_ref != nullptr) travel += std::hypot(fed_ref.x - previous_ref->x, fed_ref.y - previous_ref->y);
    previous_ref = &fed_ref;
    scored.push_back({std::hypot(est.x - fed_ref.x, est.y - fed_ref.y),
                      travkit::angle_difference(est.yaw, fed_ref.yaw), travel});
    estimated.push_back(est);
    logged.push_back(fed_ref);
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
  if (scored.empty()) {
    refuse("no line has both a finite estimate and a finite laser pose to score (" +
           std::to_string(no_estimate.size()) + " without an estimate, " + std::to_string(no_reference.size()) +
           " without a laser pose)");
  }
  const std::size_t lines = log.lasers.size();
  if (!usable.no_odometry.empty()) {
    std::fprintf(stderr,
                 "amcl_log: skipped %zu of %zu FLASER lines without a finite odometry pose (%s): no update, nan "
                 "in the CSV, not in the RMS\n",
                 usable.no_odometry.size(), lines, line_list(usable.no_odometry).c_str());
  }
  if (usable.first > 0) {
    std::fprintf(stderr, "amcl_log: started at line %zu, the first with a finite %s: no estimate before it\n",
                 log.lasers[usable.first].line, o.global ? "odometry" : "laser pose and odometry");
  }
  if (!rejected.empty()) {
    std::fprintf(stderr, "amcl_log: the filter refused %zu lines (%s); the last: %s\n", rejected.size(),
                 line_list(rejected).c_str(), travkit::localization::to_string(amcl.last_status()));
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
  double sum_sq = 0.0, sum_yaw_sq = 0.0, worst = 0.0;
  std::size_t off = 0;
  for (const Scored& row : scored) {
    sum_sq += row.error_m * row.error_m;
    sum_yaw_sq += row.yaw_error_rad * row.yaw_error_rad;
    worst = std::max(worst, row.error_m);
    off += row.error_m > 0.5 ? 1 : 0;
  }
  const double n = double(scored.size());
  std::printf(
      "amcl_log: %zu FLASER lines, %zu fed, %zu updates (%.3f ms each on average; %zu with the motion drawn again), "
      "particles %zu to %zu (mean %.0f), %zu at the end\n"
      "amcl_log: estimate vs the log's laser poses over %zu lines: RMS %.3f m, %.2f deg; max %.3f m; final %.3f m; "
      "%.1f%% of lines more than 0.5 m off; travel %.1f m\n",
      lines, scored.size(), updates, updates > 0 ? 1e3 * seconds / double(updates) : 0.0, retried, updates > 0 ? fewest : 0,
      most, updates > 0 ? double(particle_sum) / double(updates) : 0.0, amcl.particles().size(), scored.size(),
      std::sqrt(sum_sq / n), travkit::rad_to_deg(std::sqrt(sum_yaw_sq / n)), worst, scored.back().error_m,
      100.0 * double(off) / n, travel);
  const double settled = settled_travel(scored, 0, 0.5);
  std::printf("amcl_log: within 0.5 m for good after %s m of travel\n",
              std::isnan(settled) ? "never (not at the end)" : number_text(settled).c_str());
  if (kidnap_row != std::size_t(-1)) {
    const double recovered = settled_travel(scored, kidnap_row, 0.5);
    std::printf("amcl_log: kidnapped to line %zu after %.1f m; within 0.5 m for good after %s m of travel since\n",
                kidnap_line, kidnap_row < scored.size() ? scored[kidnap_row].travel_m : travel,
                std::isnan(recovered) ? "never (not at the end)" : number_text(recovered).c_str());
  } else if (o.kidnap_after_m >= 0.0) {
    std::printf("amcl_log: the log ends before %.1f m of travel: no kidnapping\n", o.kidnap_after_m);
  }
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
