#include "travkit/sensors/tilt.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"

namespace {
using namespace travkit::sensors;
using travkit::deg_to_rad;
using Catch::Contains;

// What an ideal accelerometer at rest reads: specific force -g, i.e. up.
Eigen::Vector3f accel_at_rest(const Eigen::Matrix3f& R_world_sensor) {
  return R_world_sensor.transpose() * Eigen::Vector3f(0.f, 0.f, 9.81f);
}
}  // namespace

TEST_CASE("roll and pitch of +-10 deg are recovered from synthetic gravity", "[sensors][tilt]") {
  for (const float roll_deg : {-10.f, -3.f, 0.f, 4.5f, 10.f}) {
    for (const float pitch_deg : {-10.f, 0.f, 7.f, 10.f}) {
      for (const float yaw_deg : {0.f, 120.f, -75.f}) {
        const float roll = deg_to_rad(roll_deg), pitch = deg_to_rad(pitch_deg);
        const Eigen::Matrix3f R = travkit::make_pose<float>(0.f, 0.f, 0.f, roll, pitch, deg_to_rad(yaw_deg)).linear();
        const RollPitch tilt = roll_pitch_from_gravity(accel_at_rest(R));
        REQUIRE(std::abs(tilt.roll_rad - roll) < 1e-4f);
        REQUIRE(std::abs(tilt.pitch_rad - pitch) < 1e-4f);
        // Scale does not matter: raw counts give the same angles.
        const RollPitch raw = roll_pitch_from_gravity(accel_at_rest(R) * 417.f);
        REQUIRE(std::abs(raw.roll_rad - roll) < 1e-4f);
        REQUIRE(std::abs(raw.pitch_rad - pitch) < 1e-4f);
      }
    }
  }
  CHECK(tilt_angle_rad({0.f, 0.f}) == 0.f);
  CHECK(tilt_angle_rad({deg_to_rad(10.f), 0.f}) == Approx(deg_to_rad(10.f)));
}

TEST_CASE("levelling rotation maps measured gravity to +z and keeps yaw", "[sensors][tilt]") {
  const Eigen::Matrix3f R = travkit::make_pose<float>(0.f, 0.f, 0.f, 0.15f, -0.12f, 0.9f).linear();
  const Eigen::Matrix3f R_level_sensor = level_rotation_from_gravity(accel_at_rest(R));
  CHECK((R_level_sensor * accel_at_rest(R) - Eigen::Vector3f(0.f, 0.f, 9.81f)).norm() < 1e-4f);
  // R_world_sensor = Rz(yaw) R_level_sensor: only a rotation about z is left.
  const Eigen::Matrix3f yaw_only = R * R_level_sensor.transpose();
  CHECK(travkit::roll_pitch_yaw(yaw_only).head<2>().norm() < 1e-5f);
  CHECK(travkit::roll_pitch_yaw(yaw_only).z() == Approx(0.9f));
  CHECK((level_rotation({0.f, 0.f}) - Eigen::Matrix3f::Identity()).norm() == 0.f);
}

TEST_CASE("levelled points of the floor seen by a tilted sensor share one z", "[sensors][tilt]") {
  const float height = 0.8f;  // sensor above the floor [m]
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> coord(-4.f, 4.f);
  for (const float roll_deg : {-10.f, 10.f}) {
    for (const float pitch_deg : {-10.f, 10.f}) {
      const Eigen::Matrix3f R =
          travkit::make_pose<float>(0.f, 0.f, 0.f, deg_to_rad(roll_deg), deg_to_rad(pitch_deg), 0.4f).linear();
      const Eigen::Matrix3f R_level_sensor = level_rotation_from_gravity(accel_at_rest(R));
      for (int i = 0; i < 200; ++i) {
        const Eigen::Vector3f floor_world(coord(rng), coord(rng), -height);
        const Eigen::Vector3f p_sensor = R.transpose() * floor_world;
        REQUIRE(level_point(R_level_sensor, p_sensor).z() == Approx(-height).margin(1e-4));
      }
      // Without levelling the same floor spreads over tens of centimetres.
      CHECK(std::abs((R.transpose() * Eigen::Vector3f(4.f, 4.f, -height)).z() + height) > 0.1f);
    }
  }
}

TEST_CASE("a real IMU sample agrees with the IMU's own tilt estimate", "[sensors][tilt]") {
  // kinect2_stairs_frontal_imu.txt: a header line, the field names, then
  // Euler[0-2] [deg], Acc[0-2] (raw counts), gyro, magnetometer.
  std::ifstream file(TRAVKIT_TEST_DATA_DIR "/kinect2_stairs_frontal_imu.txt");
  REQUIRE(file.good());
  std::string line;
  for (int i = 0; i < 3; ++i) std::getline(file, line);
  std::vector<float> values;
  std::istringstream fields(line);
  for (std::string field; std::getline(fields, field, ',');) values.push_back(std::stof(field));
  REQUIRE(values.size() >= 6);
  const RollPitch tilt = roll_pitch_from_gravity({values[3], values[4], values[5]});
  const float imu_tilt = tilt_angle_rad({deg_to_rad(values[0]), deg_to_rad(values[1])});
  CHECK(tilt_angle_rad(tilt) == Approx(imu_tilt).margin(deg_to_rad(0.5f)));
}

TEST_CASE("degenerate accelerometer readings throw", "[sensors][tilt]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  REQUIRE_THROWS_WITH(roll_pitch_from_gravity(Eigen::Vector3f::Zero()),
                      Contains("accel = (0, 0, 0) must be finite and non-zero"));
  REQUIRE_THROWS_WITH(roll_pitch_from_gravity({nan, 0.f, 9.81f}), Contains("must be finite and non-zero"));
  REQUIRE_THROWS_WITH(roll_pitch_from_gravity({0.f, inf, 9.81f}), Contains("must be finite and non-zero"));
  REQUIRE_THROWS_WITH(level_rotation_from_gravity(Eigen::Vector3f::Zero()), Contains("roll_pitch_from_gravity"));
}
