// The ramp delays of ramp_response.hpp against the filter itself: a ramp fed
// to LowPassFilter at 10 kHz, where the sampled filter is the continuous one.
#include "travkit/floors/ramp_response.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "travkit/core/angles.hpp"
#include "travkit/floors/low_pass_filter.hpp"

using travkit::kPi;
using travkit::floors::LowPassFilter;
using travkit::floors::ramp_exit_delay_s;
using travkit::floors::ramp_settle_delay_s;

namespace {

constexpr double kDt = 1e-4;  // [s]

/// [s] from the ramp's start until the filtered output is more than `band` from the start level.
double brute_exit_s(double cutoff_hz, double band, double speed) {
  LowPassFilter f(cutoff_hz);
  f.reset_to(0.0);
  for (int k = 1;; ++k) {
    const double t = k * kDt;
    // The sample at t held since t - dt: the ramp's value mid-way, so the
    // staircase neither leads nor trails the ramp.
    if (f.update(speed * (t - 0.5 * kDt), kDt) > band) return t;
  }
}

/// [s] from the end of a ramp of `duration_s` until the output is within `band` of its end level.
double brute_settle_s(double cutoff_hz, double band, double speed, double duration_s) {
  LowPassFilter f(cutoff_hz);
  f.reset_to(0.0);
  const double level = speed * duration_s;
  for (int k = 1;; ++k) {
    const double t = k * kDt;
    const double tm = t - 0.5 * kDt;
    const double y = f.update(tm < duration_s ? speed * tm : level, kDt);
    if (t > duration_s && level - y <= band) return t - duration_s;
  }
}

}  // namespace

TEST_CASE("ramp exit delay: the root of D - tau (1 - exp(-D / tau)) = b / v, as the filter shows it", "[floors][ramp]") {
  for (const double cutoff : {0.1, 1.0}) {
    const double tau = 1.0 / (2.0 * kPi<double> * cutoff);
    for (const double band : {3.0, 6.0}) {
      for (const double speed : {0.5, 3.0, 20.0}) {
        const double d = ramp_exit_delay_s(tau, band, speed);
        INFO("tau " << tau << " s, band " << band << " Pa, speed " << speed << " Pa/s: D = " << d << " s");
        CHECK(d - tau * (1.0 - std::exp(-d / tau)) == Approx(band / speed).epsilon(1e-9));
        CHECK(d >= band / speed);
        CHECK(d <= band / speed + tau);
        CHECK(d == Approx(brute_exit_s(cutoff, band, speed)).margin(2.0 * kDt));
      }
    }
  }
  // Faster ramps leave the band sooner.
  CHECK(ramp_exit_delay_s(1.6, 3.0, 6.0) < ramp_exit_delay_s(1.6, 3.0, 3.0));
  // Degenerate inputs: no delay rather than NaN.
  CHECK(ramp_exit_delay_s(1.6, 3.0, 0.0) == 0.0);
  CHECK(ramp_exit_delay_s(1.6, 3.0, std::nan("")) == 0.0);
  CHECK(ramp_exit_delay_s(0.0, 3.0, 3.0) == 0.0);
}

TEST_CASE("ramp settle delay: tau ln(v tau / b) after a long ramp, 0 when v tau <= b", "[floors][ramp]") {
  const double tau = 1.0 / (2.0 * kPi<double> * 0.1);
  for (const double speed : {3.0, 10.0}) {
    const double d = ramp_settle_delay_s(tau, 3.0, speed);
    INFO("speed " << speed << " Pa/s: " << d << " s");
    CHECK(d == Approx(tau * std::log(speed * tau / 3.0)).epsilon(1e-12));
    // A ramp of 20 tau has reached its steady lag of v tau.
    CHECK(d == Approx(brute_settle_s(0.1, 3.0, speed, 20.0 * tau)).margin(2.0 * kDt));
  }
  // v tau = 1.6 Pa fits a 3 Pa band: the output is in it by the ramp's end.
  CHECK(ramp_settle_delay_s(tau, 3.0, 1.0) == 0.0);
  CHECK(brute_settle_s(0.1, 3.0, 1.0, 20.0 * tau) <= 2.0 * kDt);
  CHECK(ramp_settle_delay_s(tau, 3.0, -1.0) == 0.0);
}
