#include "travkit/floors/pressure_altitude.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace travkit::floors;

TEST_CASE("hypsometric height and pressure are inverse to each other", "[floors][altitude]") {
  const double temperature_k = GENERATE(253.15, 293.15, 313.15);
  const double height_m = GENERATE(-50.0, -3.5, 0.0, 0.1, 3.5, 40.0, 300.0);
  const double p = pressure_at_height_pa(100000.0, height_m, temperature_k);
  CHECK(height_difference_m(100000.0, p, temperature_k) == Approx(height_m).margin(1e-9));
  CHECK((height_m > 0.0 ? p < 100000.0 : p >= 100000.0 - 1e-9));
}

TEST_CASE("closed-form values: scale height and ~11.8 Pa per metre indoors", "[floors][altitude]") {
  CHECK(scale_height_m(293.15) == Approx(287.05 * 293.15 / 9.80665));
  CHECK(scale_height_m() == Approx(8580.7).margin(0.1));
  CHECK(pressure_gradient_pa_per_m() == Approx(11.808).margin(0.005));
  // A 3.5 m storey is ~41 Pa; warmer air gives more height for the same drop.
  const double storey_pa = 101325.0 - pressure_at_height_pa(101325.0, 3.5);
  CHECK(storey_pa == Approx(41.3).margin(0.1));
  CHECK(height_difference_m(101325.0, 101284.0, celsius_to_kelvin(30.0)) >
        height_difference_m(101325.0, 101284.0, celsius_to_kelvin(0.0)));
  CHECK(celsius_to_kelvin(20.0) == Approx(kIndoorTemperatureK));
}

TEST_CASE("non-positive pressures give NaN heights", "[floors][altitude]") {
  CHECK(std::isnan(height_difference_m(0.0, 100000.0)));
  CHECK(std::isnan(height_difference_m(100000.0, -1.0)));
  CHECK(std::isnan(height_difference_m(std::nan(""), 100000.0)));
}
