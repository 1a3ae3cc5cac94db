#include "travkit/localization/motion_model_omni.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using travkit::Pose2;
using travkit::localization::OdometryNoise;
using travkit::localization::OmniMotion;
using travkit::localization::ParticleRng;

namespace {

constexpr int kSamples = 40000;

// Variances of (forward, left, rotation) actually applied, read back in the start frame.
void variances(const OmniMotion& motion, const Pose2& start, double mean[3], double var[3]) {
  ParticleRng rng(3);
  double s[3] = {0, 0, 0}, s2[3] = {0, 0, 0};
  for (int n = 0; n < kSamples; ++n) {
    const Pose2 d = start.inverse() * motion.sample(start, rng);
    const double v[3] = {d.x, d.y, d.yaw};
    for (int k = 0; k < 3; ++k) {
      s[k] += v[k];
      s2[k] += v[k] * v[k];
    }
  }
  for (int k = 0; k < 3; ++k) {
    mean[k] = s[k] / kSamples;
    var[k] = s2[k] / kSamples - mean[k] * mean[k];
  }
}

}  // namespace

TEST_CASE("omni motion moves in the robot frame without turning first", "[localization][motion_model]") {
  const Pose2 before{1.0, 1.0, travkit::kPi<double> / 2}, after{0.5, 1.2, travkit::kPi<double> / 2 + 0.3};
  const OmniMotion motion(OdometryNoise{}, before, after);
  REQUIRE(motion.forward() == Approx(0.2));  // +y in the world is forward
  REQUIRE(motion.left() == Approx(0.5));     // -x is left
  REQUIRE(motion.rotation() == Approx(0.3));
  const Pose2 moved = motion.apply(before);
  REQUIRE(moved.x == Approx(after.x));
  REQUIRE(moved.y == Approx(after.y));
  REQUIRE(moved.yaw == Approx(after.yaw));
}

TEST_CASE("omni motion: the alphas scale translation and rotation variances", "[localization][motion_model]") {
  const Pose2 start{-2.0, 4.0, -1.1};
  const Pose2 before{0.0, 0.0, 0.0}, after{0.3, -0.4, 0.6};  // t = 0.5 m, r = 0.6 rad
  const double t2 = 0.25, r2 = 0.36;
  const OdometryNoise noise{0.1, 0.05, 0.02, 0.03};
  double mean[3], var[3];
  variances(OmniMotion(noise, before, after), start, mean, var);
  const double trans_var = noise.alpha3 * t2 + noise.alpha4 * r2;
  REQUIRE(var[0] == Approx(trans_var).epsilon(0.03));
  REQUIRE(var[1] == Approx(trans_var).epsilon(0.03));
  REQUIRE(var[2] == Approx(noise.alpha1 * r2 + noise.alpha2 * t2).epsilon(0.03));
  REQUIRE(mean[0] == Approx(0.3).margin(0.003));
  REQUIRE(mean[1] == Approx(-0.4).margin(0.003));
  REQUIRE(mean[2] == Approx(0.6).margin(0.003));
}
