// The library's own elevator rides on the roscore test's synthetic Imu and
// pressure samples, for the test to compare floor_node's `elevator_rides`
// with: no ROS, the detector with its default parameters, fed through the
// node's own merge of the two streams (elevator_feed.hpp).
//
//   travkit_ros_elevator_reference FILE.csv [UP_X UP_Y UP_Z]
//
// FILE has one message a line, in the bag's order:
//   imu,SEC,NSEC,AX,AY,AZ,QX,QY,QZ,QW,COV0   linear_acceleration [m/s^2], orientation, orientation_covariance[0]
//   pressure,SEC,NSEC,PA                      fluid_pressure [Pa]
// The fields go into structs shaped like the ROS messages and through the
// adapters the node uses (imu_sample, vertical_acceleration_mps2 with the
// up axis given, default +z; pressure_sample), so the detector sees the
// same doubles on both sides. Prints one elevator_ride_text() line per ride,
// `shutdown <line>` for a ride only the final flush ends, then `final
// rides=N imu_accepted=N not_finite=N out_of_range=N out_of_order=N stuck=N`.
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../src/elevator_feed.hpp"
#include "../src/elevator_ride_text.hpp"
#include "travkit/ros/floors.hpp"

namespace {

// The members of ROS 1's messages that the adapters read.
struct Stamp {
  std::uint32_t sec = 0, nsec = 0;
};
struct Header {
  Stamp stamp;
};
struct Vector3 {
  double x = 0.0, y = 0.0, z = 0.0;
};
struct Quaternion {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};
struct Imu {
  Header header;
  Quaternion orientation;
  std::array<double, 9> orientation_covariance{};
  Vector3 linear_acceleration;
};
struct FluidPressure {
  Header header;
  double fluid_pressure = 0.0;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(field);
  return out;
}

double number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }
std::uint32_t count(const std::string& text) { return static_cast<std::uint32_t>(std::stoul(text)); }

struct Counts {
  std::size_t rides = 0, not_finite = 0, out_of_range = 0, out_of_order = 0, stuck = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 5) {
    std::fprintf(stderr, "usage: travkit_ros_elevator_reference FILE.csv [UP_X UP_Y UP_Z]\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "travkit_ros_elevator_reference: cannot open %s\n", argv[1]);
    return 2;
  }
  const Eigen::Vector3d up =
      argc == 5 ? Eigen::Vector3d(number(argv[2]), number(argv[3]), number(argv[4])) : Eigen::Vector3d::UnitZ();
  travkit_ros::ElevatorFeed feed(travkit::floors::ElevatorParams{}, 1.0);  // the node's defaults
  Counts counts;
  bool at_shutdown = false;
  const auto sink = [&](const travkit_ros::FedSample& fed) {
    if (fed.is_pressure) return;
    switch (fed.status) {
      case travkit::floors::SampleStatus::kRejectedNotFinite: ++counts.not_finite; break;
      case travkit::floors::SampleStatus::kRejectedOutOfRange: ++counts.out_of_range; break;
      case travkit::floors::SampleStatus::kRejectedTime: ++counts.out_of_order; break;
      case travkit::floors::SampleStatus::kSensorStuck: ++counts.stuck; break;
      case travkit::floors::SampleStatus::kAccepted:
      case travkit::floors::SampleStatus::kAcceptedAfterGap: break;
    }
    if (!fed.ride) return;
    ++counts.rides;
    std::printf("%s%s\n", at_shutdown ? "shutdown " : "", travkit_ros::elevator_ride_text(*fed.ride).c_str());
  };
  std::string line;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line);
    if (f.size() == 11 && f[0] == "imu") {
      Imu m;
      m.header.stamp = {count(f[1]), count(f[2])};
      m.linear_acceleration = {number(f[3]), number(f[4]), number(f[5])};
      m.orientation = {number(f[6]), number(f[7]), number(f[8]), number(f[9])};
      m.orientation_covariance[0] = number(f[10]);
      const travkit::ros::ImuSample sample = travkit::ros::imu_sample(m);
      feed.push_acceleration(sample.t_s, sample.vertical_acceleration_mps2(up), sink);
    } else if (f.size() == 4 && f[0] == "pressure") {
      FluidPressure m;
      m.header.stamp = {count(f[1]), count(f[2])};
      m.fluid_pressure = number(f[3]);
      const travkit::ros::PressureSample sample = travkit::ros::pressure_sample(m);
      feed.push_pressure(sample.t_s, sample.pressure_pa, sink);
    } else {
      std::fprintf(stderr, "travkit_ros_elevator_reference: bad row '%s'\n", line.c_str());
      return 2;
    }
  }
  at_shutdown = true;
  feed.flush(sink);
  std::printf("final rides=%zu imu_accepted=%zu not_finite=%zu out_of_range=%zu out_of_order=%zu stuck=%zu\n",
              counts.rides, feed.detector().stats().accepted, counts.not_finite, counts.out_of_range,
              counts.out_of_order, counts.stuck);
  return 0;
}
