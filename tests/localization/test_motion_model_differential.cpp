#include "travkit/localization/motion_model_differential.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using travkit::Pose2;
using travkit::localization::DifferentialMotion;
using travkit::localization::OdometryNoise;
using travkit::localization::ParticleRng;

namespace {

constexpr double kPi = travkit::kPi<double>;
constexpr int kSamples = 40000;

struct Moments {
  double mean[3] = {0, 0, 0};
  double var[3] = {0, 0, 0};
};

// Moments of (x, y, yaw) of the samples expressed in the start pose's frame.
Moments sample_moments(const OdometryNoise& noise, const Pose2& before, const Pose2& after, const Pose2& start) {
  const DifferentialMotion motion(noise, before, after);
  ParticleRng rng(42);
  std::vector<Pose2> d(kSamples);
  for (Pose2& p : d) p = start.inverse() * motion.sample(start, rng);
  Moments m;
  for (const Pose2& p : d) {
    m.mean[0] += p.x / kSamples;
    m.mean[1] += p.y / kSamples;
    m.mean[2] += p.yaw / kSamples;
  }
  for (const Pose2& p : d) {
    const double e[3] = {p.x - m.mean[0], p.y - m.mean[1], p.yaw - m.mean[2]};
    for (int k = 0; k < 3; ++k) m.var[k] += e[k] * e[k] / (kSamples - 1);
  }
  return m;
}

}  // namespace

TEST_CASE("differential motion decomposes the increment as Table 5.6", "[localization][motion_model]") {
  const Pose2 before{1.0, 2.0, 0.5}, after{2.0, 3.0, 1.5};
  const DifferentialMotion motion(OdometryNoise{}, before, after);
  REQUIRE(motion.trans() == Approx(std::sqrt(2.0)));
  REQUIRE(motion.rot1() == Approx(kPi / 4 - 0.5));
  REQUIRE(motion.rot2() == Approx(1.0 - (kPi / 4 - 0.5)));
  // Noise-free, the increment moves any particle by the same relative motion.
  const Pose2 moved = motion.apply(before);
  REQUIRE(moved.x == Approx(after.x));
  REQUIRE(moved.y == Approx(after.y));
  REQUIRE(moved.yaw == Approx(after.yaw));
  const Pose2 particle{-4.0, 7.0, -2.5};
  const Pose2 rel = particle.inverse() * motion.apply(particle), odo = before.inverse() * after;
  REQUIRE(rel.x == Approx(odo.x));
  REQUIRE(rel.y == Approx(odo.y));
  REQUIRE(rel.yaw == Approx(odo.yaw));
}

TEST_CASE("differential motion: each alpha drives the variance it names", "[localization][motion_model]") {
  const Pose2 start{3.0, -1.0, 0.7};
  const double d = 0.5, phi = 0.8;
  const Pose2 origin{0.0, 0.0, 0.0};
  SECTION("alpha1: rotation noise from rotation (turn in place)") {
    const Moments m = sample_moments({0.1, 0.0, 0.0, 0.0}, origin, {0.0, 0.0, phi}, start);
    REQUIRE(m.var[2] == Approx(0.1 * phi * phi).epsilon(0.03));
    REQUIRE(m.var[0] == Approx(0.0).margin(1e-20));
    REQUIRE(m.mean[2] == Approx(phi).margin(0.005));
  }
  SECTION("alpha1 on an arc: both rotations contribute") {
    const Pose2 after{d, d, kPi / 2};  // rot1 = pi/4, rot2 = pi/4
    const Moments m = sample_moments({0.1, 0.0, 0.0, 0.0}, origin, after, start);
    REQUIRE(m.var[2] == Approx(0.1 * 2.0 * (kPi / 4) * (kPi / 4)).epsilon(0.03));
  }
  SECTION("alpha2: rotation noise from translation") {
    const Moments m = sample_moments({0.0, 0.2, 0.0, 0.0}, origin, {d, 0.0, 0.0}, start);
    REQUIRE(m.var[2] == Approx(2.0 * 0.2 * d * d).epsilon(0.03));   // rot1 and rot2
    REQUIRE(m.var[1] == Approx(d * d * 0.2 * d * d).epsilon(0.06));  // lateral from rot1, small-angle
  }
  SECTION("alpha3: translation noise from translation") {
    const Moments m = sample_moments({0.0, 0.0, 0.05, 0.0}, origin, {d, 0.0, 0.0}, start);
    REQUIRE(m.var[0] == Approx(0.05 * d * d).epsilon(0.03));
    REQUIRE(m.mean[0] == Approx(d).margin(0.002));
    REQUIRE(m.var[2] == Approx(0.0).margin(1e-20));
  }
  SECTION("alpha4: translation noise from rotation") {
    const Moments m = sample_moments({0.0, 0.0, 0.0, 0.01}, origin, {0.0, 0.0, phi}, start);
    REQUIRE(m.var[0] == Approx(0.01 * phi * phi).epsilon(0.03));  // along the heading, rot1 = 0
    REQUIRE(m.var[2] == Approx(0.0).margin(1e-20));
  }
}

TEST_CASE("differential motion: reversing is not a half turn for the noise", "[localization][motion_model]") {
  const DifferentialMotion motion({0.5, 0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {-0.3, 0.0, 0.0});
  REQUIRE(std::abs(motion.rot1()) == Approx(kPi));
  REQUIRE(motion.sigma_rot1() == Approx(0.0).margin(1e-12));
  REQUIRE(motion.sigma_rot2() == Approx(0.0).margin(1e-12));
  const Pose2 moved = motion.apply({0.0, 0.0, 0.0});
  REQUIRE(moved.x == Approx(-0.3));
  REQUIRE(moved.yaw == Approx(0.0).margin(1e-12));
}
