#include "travkit/localization/carmen_log.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using travkit::localization::CarmenLog;
using travkit::localization::read_carmen_log;
using travkit::localization::read_carmen_log_file;

namespace {

CarmenLog parse(const std::string& text) {
  std::istringstream in(text);
  return read_carmen_log(in);
}

}  // namespace

TEST_CASE("CARMEN FLASER and ODOM lines on a literal log", "[localization][carmen]") {
  const CarmenLog log = parse(
      "# comment\n"
      "PARAM robot_front_laser_max 50.0 nohost 0.0\n"
      "\n"
      "FLASER 3 1.5 81.91 2.25 10.0 -2.0 0.5 9.0 -1.0 0.25 1134864629.9 b21 0.08\n"
      "ODOM 1.0 2.0 -3.0 0.3 0.1 0.0 1134864630.0 b21 0.2\n");
  REQUIRE(log.comment_lines == 1);
  REQUIRE(log.skipped_lines == 0);
  REQUIRE(log.params.size() == 1);
  REQUIRE(log.params[0].name == "robot_front_laser_max");
  REQUIRE(travkit::localization::carmen_param(log, "robot_front_laser_max") == 50.0);
  REQUIRE_FALSE(travkit::localization::carmen_param(log, "robot_frontlaser_offset").has_value());
  REQUIRE(log.lasers.size() == 1);
  REQUIRE(log.odometry.size() == 1);
  const auto& laser = log.lasers[0];
  REQUIRE(laser.line == 4);
  REQUIRE(laser.scan.ranges.size() == 3);
  REQUIRE(laser.scan.ranges[0] == 1.5f);
  REQUIRE(std::isinf(laser.scan.ranges[1]));  // 81.91: no return
  REQUIRE(laser.scan.ranges[2] == 2.25f);
  REQUIRE(laser.scan.angle_min == Approx(-travkit::kPi<double> / 2));
  REQUIRE(laser.scan.angle(2) == Approx(travkit::kPi<double> / 2));
  REQUIRE(laser.laser_pose.x == 10.0);
  REQUIRE(laser.laser_pose.y == -2.0);
  REQUIRE(laser.laser_pose.yaw == 0.5);
  REQUIRE(laser.odometry.x == 9.0);
  REQUIRE(laser.odometry.yaw == 0.25);
  REQUIRE(laser.timestamp == 1134864629.9);
  REQUIRE(laser.scan.stamp == 1134864629.9);
  REQUIRE(laser.hostname == "b21");
  REQUIRE(laser.logger_timestamp == 0.08);
  const auto& odom = log.odometry[0];
  REQUIRE(odom.line == 5);
  REQUIRE(odom.pose.yaw == -3.0);
  REQUIRE(odom.tv == 0.3);
  REQUIRE(odom.rv == 0.1);
  REQUIRE(odom.hostname == "b21");
}

TEST_CASE("CARMEN malformed lines name the line and the field", "[localization][carmen]") {
  REQUIRE_THROWS_WITH(parse("# x\nFLASER 3 1 2 3 0 0 0 0 0 0 1.0 host\n"),
                      Catch::Contains("line 2") && Catch::Contains("FLASER needs 14 fields"));
  REQUIRE_THROWS_WITH(parse("FLASER 2 1 zz 0 0 0 0 0 0 1.0 host 2.0\n"),
                      Catch::Contains("line 1") && Catch::Contains("range") && Catch::Contains("'zz'"));
  REQUIRE_THROWS_WITH(parse("FLASER 1e9 1 2\n"), Catch::Contains("reading count"));
  REQUIRE_THROWS_WITH(parse("FLASER -1 1 2\n"), Catch::Contains("reading count"));
  REQUIRE_THROWS_WITH(parse("FLASER\n"), Catch::Contains("line 1"));
  REQUIRE_THROWS_WITH(parse("\n\nODOM 1 2 3 4 5 6 7 host\n"), Catch::Contains("line 3") && Catch::Contains("ODOM"));
  REQUIRE_THROWS_WITH(parse("ODOM 1 2 x 4 5 6 7 host 9\n"), Catch::Contains("pose") && Catch::Contains("'x'"));
  REQUIRE_THROWS_AS(read_carmen_log_file("/nonexistent/log.clf"), travkit::Error);
  std::istringstream in("");
  travkit::localization::CarmenReadOptions bad;
  bad.max_range_m = -1.0;
  REQUIRE_THROWS_WITH(read_carmen_log(in, bad), Catch::Contains("max_range_m"));
}

TEST_CASE("CARMEN reader on the real MIT CSAIL log", "[localization][carmen]") {
  const CarmenLog log = read_carmen_log_file(std::string(TRAVKIT_TEST_DATA_DIR) + "/mit-csail.clf");
  REQUIRE(log.lasers.size() == 1988);
  REQUIRE(log.odometry.empty());
  REQUIRE(log.comment_lines == 3);
  std::size_t no_return = 0, beams = 0;
  double max_hit = 0.0;
  for (const auto& laser : log.lasers) {
    REQUIRE(laser.scan.ranges.size() == 361);
    for (const float r : laser.scan.ranges) {
      ++beams;
      if (std::isinf(r)) {
        ++no_return;
      } else {
        max_hit = std::max(max_hit, double(r));
      }
    }
  }
  REQUIRE(beams == 1988u * 361u);
  REQUIRE(no_return == 23711);  // the 81.91 readings
  REQUIRE(max_hit == Approx(42.4));
  // First line: ranges start 1.40 1.39, pose and odometry 576.536523 0.106594 -2.255213.
  const auto& first = log.lasers.front();
  REQUIRE(first.scan.ranges[0] == 1.40f);
  REQUIRE(first.laser_pose.x == Approx(576.536523));
  REQUIRE(first.odometry.yaw == Approx(-2.255213));
  REQUIRE(first.hostname == "b21");
  REQUIRE(first.scan.angle_increment == Approx(travkit::deg_to_rad(0.5)));
  // Stamps increase through the log.
  for (std::size_t k = 1; k < log.lasers.size(); ++k) REQUIRE(log.lasers[k].timestamp > log.lasers[k - 1].timestamp);
}

TEST_CASE("Raw odometry before each scan: file order, copies stamped 0 left out", "[localization][carmen]") {
  // The layout of the corrected Radish logs: raw ODOM lines, a FLASER line,
  // then an ODOM copy of the corrected pose with ipc_timestamp 0.
  const CarmenLog log = parse(
      "FLASER 1 2.0 5 5 0 5 5 0 100.0 h 0\n"  // no raw odometry before it
      "ODOM 0.1 0 0 0 0 0 100.0 h 0\n"
      "ODOM 0.2 0 0 0 0 0 100.0 h 0\n"
      "FLASER 1 2.0 5.2 5 0 5.2 5 0 100.0 h 0\n"
      "ODOM 5.2 5 0 0 0 0 0 h 0\n"  // a copy of the corrected pose
      "FLASER 1 2.0 5.3 5 0 5.3 5 0 100.0 h 0\n"
      "ODOM 0.4 0 0 0 0 0 99.0 h 0\n"  // stamped earlier: file order still rules
      "FLASER 1 2.0 5.4 5 0 5.4 5 0 100.0 h 0\n");
  const std::vector<std::size_t> before = travkit::localization::raw_odometry_before_scans(log);
  REQUIRE(before.size() == 4);
  REQUIRE(before[0] == std::size_t(-1));
  REQUIRE(before[1] == 1);
  REQUIRE(before[2] == 1);  // the stamped-0 copy is not odometry
  REQUIRE(before[3] == 3);
  REQUIRE_FALSE(travkit::localization::is_raw_odometry(log.odometry[2]));
}

TEST_CASE("set_beam_spacing re-spaces scans from the laser's resolution", "[localization][carmen]") {
  CarmenLog log = parse("FLASER 3 1 1 1 0 0 0 0 0 0 1.0 h 0\n");
  travkit::localization::set_beam_spacing(log, travkit::deg_to_rad(1.0));
  const auto& scan = log.lasers[0].scan;
  REQUIRE(scan.angle_min == Approx(-travkit::deg_to_rad(1.0)));
  REQUIRE(scan.angle(2) == Approx(travkit::deg_to_rad(1.0)));
}

TEST_CASE("Raw odometry at each scan's time: interpolated, midway without stamps, the last alone at the end",
          "[localization][carmen]") {
  const CarmenLog log = parse(
      "ODOM 0 0 0 0 0 0 10.0 h 0\n"
      "FLASER 1 2.0 0 0 0 0 0 0 10.25 h 0\n"  // a quarter of the way to the next message
      "ODOM 1 0 3.0 0 0 0 11.0 h 0\n"          // theta 0 -> 3 ...
      "FLASER 1 2.0 0 0 0 0 0 0 12.0 h 0\n"
      "ODOM 0 0 0 0 0 0 0 h 0\n"                // a corrected copy: not odometry
      "ODOM 2 0 -3.0 0 0 0 11.0 h 0\n"          // ... -> -3 along the short arc; stamp equal to the last
      "FLASER 1 2.0 0 0 0 0 0 0 11.0 h 0\n");  // no raw ODOM after it
  const auto at = travkit::localization::raw_odometry_at_scans(log);
  REQUIRE(at.size() == 3);
  REQUIRE(at[0].has_value());
  CHECK(at[0]->x == Approx(0.25));
  CHECK(at[0]->yaw == Approx(0.75));
  // Stamps 11.0 and 11.0: no time between them, so midway; theta crosses pi.
  REQUIRE(at[1].has_value());
  CHECK(at[1]->x == Approx(1.5));
  CHECK(std::abs(travkit::angle_difference(at[1]->yaw, travkit::kPi<double>)) < 1e-9);
  REQUIRE(at[2].has_value());
  CHECK(at[2]->x == Approx(2.0));  // the last message alone
  // A scan with no raw odometry before it has none.
  const CarmenLog early = parse("FLASER 1 2.0 0 0 0 0 0 0 1.0 h 0\nODOM 1 0 0 0 0 0 2.0 h 0\n");
  CHECK_FALSE(travkit::localization::raw_odometry_at_scans(early)[0].has_value());
}
