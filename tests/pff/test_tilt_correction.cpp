#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/core/pose.hpp"
#include "travkit/pff/filter.hpp"

using travkit::pff::Filter;
using travkit::pff::PffParams;

TEST_CASE("a tilted sensor's cloud is levelled from the IMU gravity", "[pff][tilt]") {
  for (float roll_deg : {-10.0f, 0.0f, 10.0f}) {
    for (float pitch_deg : {-10.0f, 0.0f, 10.0f}) {
      INFO("roll " << roll_deg << " pitch " << pitch_deg);
      // The sensor at 0.4 m is tilted by (roll, pitch); the world has a
      // floor and a 0.3 m box face 3 m ahead.
      const auto tilt = travkit::make_pose<float>(0, 0, 0, travkit::deg_to_rad(roll_deg), travkit::deg_to_rad(pitch_deg), 0);
      const Eigen::Matrix3f R_sensor_level = tilt.linear().transpose();
      std::vector<Eigen::Vector3f> cloud;
      for (float x = 0.5f; x < 2.9f; x += 0.02f)
        for (float y = -0.5f; y <= 0.5f; y += 0.1f) cloud.push_back(R_sensor_level * Eigen::Vector3f(x, y, -0.4f));
      for (float z : {0.08f, 0.12f, 0.16f, 0.2f, 0.25f, 0.3f}) cloud.push_back(R_sensor_level * Eigen::Vector3f(3.0f, 0.0f, z - 0.4f));
      // At rest the accelerometer reads +g along the level frame's z.
      const Eigen::Vector3f gravity = R_sensor_level * Eigen::Vector3f(0, 0, 9.81f);

      Filter filter(PffParams::with_sensor_height(0.4f));
      const auto& scan = filter.process(cloud, 0.0, gravity);
      CHECK(scan.ranges[450] == Approx(3.0f).margin(0.01f));
      CHECK(filter.stats().obstacle_points == 6);
      CHECK(filter.stats().hole_points == 0);
      CHECK(filter.stats().filled_bins == 1);
    }
  }
}

TEST_CASE("without levelling a pitched sensor sees its floor as obstacles or holes", "[pff][tilt]") {
  const auto tilt = travkit::make_pose<float>(0, 0, 0, 0, travkit::deg_to_rad(-10.0f), 0);
  const Eigen::Matrix3f R_sensor_level = tilt.linear().transpose();
  std::vector<Eigen::Vector3f> cloud;
  for (float x = 0.5f; x < 3.0f; x += 0.02f) cloud.push_back(R_sensor_level * Eigen::Vector3f(x, 0.0f, -0.4f));
  Filter filter(PffParams::with_sensor_height(0.4f));
  filter.process(cloud);
  CHECK(filter.stats().obstacle_points + filter.stats().hole_points > 0);
  filter.process(cloud, 0.0, R_sensor_level * Eigen::Vector3f(0, 0, 1));
  CHECK(filter.stats().obstacle_points == 0);
  CHECK(filter.stats().floor_points == cloud.size());
  CHECK_THROWS_AS(filter.process(cloud, 0.0, Eigen::Vector3f::Zero()), travkit::Error);
}
