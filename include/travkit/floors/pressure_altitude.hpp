#pragma once
// Pressure and height: the hypsometric formula for an isothermal air column,
// both ways. Floor detection only ever needs height *differences* inside one
// building, so no standard atmosphere (with its lapse rate and sea-level
// reference) is involved: over a few tens of metres the column is isothermal
// to far better than the barometer resolves.
#include <cmath>

namespace travkit::floors {

inline constexpr double kStandardGravity = 9.80665;      ///< g0 [m/s^2]
inline constexpr double kDryAirGasConstant = 287.05;     ///< R_d, specific gas constant of dry air [J/(kg K)]
inline constexpr double kZeroCelsius = 273.15;           ///< [K]
inline constexpr double kIndoorTemperatureK = 293.15;    ///< 20 degC, the default air column in a building [K]
inline constexpr double kSeaLevelPressurePa = 101325.0;  ///< standard atmosphere at sea level [Pa]

[[nodiscard]] constexpr double celsius_to_kelvin(double celsius) noexcept { return celsius + kZeroCelsius; }

/// Scale height H = R_d T / g0 [m] of an isothermal column at `temperature_k`
/// [K]: pressure falls by a factor e every H metres (8.6 km at 20 degC).
[[nodiscard]] inline double scale_height_m(double temperature_k = kIndoorTemperatureK) noexcept {
  return kDryAirGasConstant * temperature_k / kStandardGravity;
}

/// [m] how far above the point at `from_pa` [Pa] the point at `to_pa` [Pa]
/// lies: H ln(from / to). Positive when pressure fell (going up). NaN when
/// either pressure is not positive.
[[nodiscard]] inline double height_difference_m(double from_pa, double to_pa,
                                                double temperature_k = kIndoorTemperatureK) noexcept {
  if (!(from_pa > 0.0 && to_pa > 0.0)) return std::nan("");
  return scale_height_m(temperature_k) * std::log(from_pa / to_pa);
}

/// [Pa] the pressure `height_m` [m] above a point at `reference_pa` [Pa]:
/// reference exp(-height / H), the inverse of height_difference_m.
[[nodiscard]] inline double pressure_at_height_pa(double reference_pa, double height_m,
                                                  double temperature_k = kIndoorTemperatureK) noexcept {
  return reference_pa * std::exp(-height_m / scale_height_m(temperature_k));
}

/// [Pa/m] how much pressure drops per metre of climb at `pressure_pa`:
/// p / H, 11.8 Pa/m at 101325 Pa and 20 degC, the figure every threshold of
/// the floor estimator is built from.
[[nodiscard]] inline double pressure_gradient_pa_per_m(double pressure_pa = kSeaLevelPressurePa,
                                                       double temperature_k = kIndoorTemperatureK) noexcept {
  return pressure_pa / scale_height_m(temperature_k);
}

}  // namespace travkit::floors
