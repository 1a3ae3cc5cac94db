#include "travkit/floors/windowed_variance.hpp"

#include <catch2/catch.hpp>

#include <deque>
#include <random>
#include <utility>

using travkit::floors::WindowedVariance;

TEST_CASE("windowed mean and variance match a brute-force window over a long run", "[floors][window]") {
  WindowedVariance window(10.0, 400);
  std::deque<std::pair<double, double>> reference;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> step(0.01, 0.4);
  std::normal_distribution<double> noise(0.0, 2.0);
  double t = 0.0;
  for (int k = 0; k < 200000; ++k) {  // ~6 hours of pressure near 1e5 Pa
    t += step(rng);
    const double value = 100000.0 + 50.0 * std::sin(t / 600.0) + noise(rng);
    window.push(t, value);
    reference.emplace_back(t, value);
    while (reference.front().first < t - 10.0) reference.pop_front();
    if (k % 997 != 0) continue;
    double mean = 0.0, var = 0.0;
    for (const auto& r : reference) mean += r.second;
    mean /= double(reference.size());
    for (const auto& r : reference) var += (r.second - mean) * (r.second - mean);
    var /= double(reference.size());
    REQUIRE(window.size() == reference.size());
    REQUIRE(window.mean() == Approx(mean).margin(1e-9));
    REQUIRE(window.variance() == Approx(var).margin(1e-6));
    REQUIRE(window.span_s() <= 10.0);
  }
}

TEST_CASE("a full window drops its oldest sample; empty and single windows", "[floors][window]") {
  WindowedVariance window(10.0, 4);
  CHECK(std::isnan(window.mean()));
  CHECK(window.variance() == 0.0);
  window.push(0.0, 1.0);
  CHECK(window.mean() == 1.0);
  CHECK(window.variance() == 0.0);
  for (int k = 1; k <= 6; ++k) window.push(k, double(k) + 1.0);
  CHECK(window.size() == 4);  // capacity, not time, decided here
  CHECK(window.mean() == Approx(5.5));
  CHECK(window.variance() == Approx(1.25));
  window.push(100.0, 3.0);  // everything else is older than 10 s
  CHECK(window.size() == 1);
  window.clear();
  CHECK(window.empty());
}
