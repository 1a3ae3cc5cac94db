#include "travkit/floors/low_pass_filter.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using travkit::floors::LowPassFilter;

TEST_CASE("step response is 1 - exp(-t / tau) at any sample rate and with jittered steps", "[floors][lpf]") {
  const double rate_hz = GENERATE(0.5, 1.0, 10.0, 200.0);
  const bool jitter = GENERATE(false, true);
  CAPTURE(rate_hz, jitter);
  LowPassFilter filter(0.1);
  const double tau = 1.0 / (2.0 * travkit::kPi<double> * 0.1);
  REQUIRE(filter.time_constant_s() == Approx(tau));
  REQUIRE(filter.update(0.0, 0.0) == 0.0);  // the first sample passes through
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> stretch(0.1, 1.9);
  double t = 0.0;
  while (t < 20.0) {
    const double dt = (jitter ? stretch(rng) : 1.0) / rate_hz;
    t += dt;
    const double y = filter.update(1.0, dt);
    REQUIRE(y == Approx(1.0 - std::exp(-t / tau)).margin(1e-12));
  }
}

TEST_CASE("a sine at the cut-off is attenuated to 1/sqrt(2)", "[floors][lpf]") {
  LowPassFilter filter(0.1);
  double peak = 0.0;
  for (int k = 0; k < 200 * 200; ++k) {
    const double t = k / 200.0;
    const double y = filter.update(std::sin(2.0 * travkit::kPi<double> * 0.1 * t), 1.0 / 200.0);
    if (t > 100.0) peak = std::max(peak, std::abs(y));
  }
  CHECK(peak == Approx(1.0 / std::sqrt(2.0)).epsilon(0.01));
}

TEST_CASE("zero or negative dt holds the output; reset starts over", "[floors][lpf]") {
  LowPassFilter filter(1.0);
  filter.update(5.0, 0.0);
  CHECK(filter.update(100.0, 0.0) == 5.0);
  CHECK(filter.update(100.0, -1.0) == 5.0);
  filter.reset();
  CHECK_FALSE(filter.initialised());
  CHECK(filter.update(-3.0, 10.0) == -3.0);
  filter.reset_to(7.0);
  CHECK(filter.output() == 7.0);
  CHECK(filter.update(7.0, 1e6) == 7.0);  // a huge dt converges, never overshoots
  CHECK(filter.update(9.0, 1e6) == 9.0);
}
