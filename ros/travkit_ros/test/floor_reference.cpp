// The library's own floor events on a bundled barometer log, for the
// roscore test to compare floor_node's `floor_events` with: no ROS, the
// estimator fed directly with its default parameters.
//
//   travkit_ros_floor_reference FILE.csv
//
// FILE is time_s,pressure_pa (tests/data/baro/pa/). Each time is split into
// seconds and nanoseconds from its decimal text, as the test's bag writer
// does, and turned back into seconds with the adapter the node uses, so the
// estimator sees the same doubles on both sides. Prints one
// floor_event_text() line per event, then `final floor=ID height_m=H max_height_m=M
// floor_messages=N`: the last floor and height the node publishes (ID -1
// when none), the highest height and how many of each it publishes (heights
// with 17 digits); then `samples=N`.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>

#include "../src/floor_event_text.hpp"
#include "travkit/floors/barometric_floor_estimator.hpp"
#include "travkit/ros/stamp.hpp"

namespace {

struct Stamp {  // the members of ROS 1's ros::Time
  std::uint32_t sec = 0, nsec = 0;
};

/// "1516449689.25" -> {1516449689, 250000000}, digits beyond the ninth cut.
bool parse_stamp(const std::string& text, Stamp& stamp) {
  const std::size_t dot = text.find('.');
  const std::string whole = text.substr(0, dot);
  if (whole.empty() || whole.find_first_not_of("0123456789") != std::string::npos) return false;
  stamp.sec = static_cast<std::uint32_t>(std::stoul(whole));
  std::string fraction = dot == std::string::npos ? "" : text.substr(dot + 1);
  if (fraction.find_first_not_of("0123456789") != std::string::npos) return false;
  fraction = (fraction + "000000000").substr(0, 9);
  stamp.nsec = static_cast<std::uint32_t>(std::stoul(fraction));
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: travkit_ros_floor_reference FILE.csv\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "travkit_ros_floor_reference: cannot open %s\n", argv[1]);
    return 2;
  }
  travkit::floors::BarometricFloorEstimator estimator;
  std::string line;
  std::getline(in, line);  // header
  std::size_t samples = 0;
  std::optional<int> floor;
  double height_m = 0.0, max_height_m = 0.0;
  std::size_t floor_messages = 0;
  while (std::getline(in, line)) {
    const std::size_t comma = line.find(',');
    Stamp stamp;
    if (comma == std::string::npos || !parse_stamp(line.substr(0, comma), stamp)) {
      std::fprintf(stderr, "travkit_ros_floor_reference: bad row '%s'\n", line.c_str());
      return 2;
    }
    const double pressure_pa = std::strtod(line.c_str() + comma + 1, nullptr);
    const travkit::floors::FloorEstimate estimate =
        estimator.update(travkit::ros::stamp_to_seconds(stamp), pressure_pa);
    ++samples;
    if (estimate.transition) std::printf("%s\n", travkit_ros::floor_event_text(*estimate.transition).c_str());
    // What the node last put on `floor` and `floor_height`: it publishes on
    // every used sample that has a floor, nothing between floors.
    if (travkit::floors::is_accepted(estimate.status) && estimate.floor) {
      floor = estimate.floor;
      height_m = estimator.height_above_first_m(*floor);
      max_height_m = floor_messages == 0 ? height_m : std::max(max_height_m, height_m);
      ++floor_messages;
    }
  }
  std::printf("final floor=%d height_m=%.17g max_height_m=%.17g floor_messages=%zu\n", floor ? *floor : -1, height_m,
              max_height_m, floor_messages);
  std::printf("samples=%zu\n", samples);
  return 0;
}
