// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/atmosphere/atmosphere.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// US Standard Atmosphere 1976 (NOAA-S/T 76-1562) in English units, troposphere and lower stratosphere to 65,617 ft geopotential, with a temperature offset. The report asks for 'any standard atmospheric table such as that given in Reference 6'; the defining constants are data here and the layer equations are formulas.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/atmosphere/atmosphere_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::atmosphere {

namespace detail_atmosphere {
}  // namespace detail_atmosphere

/// Ambient temperature at geopotential altitude h with a temperature offset dT from standard.
/// Section GENERAL DISCUSSION; Text programmed as a function of altitude and temperature (report)
/// @param h_ft [ft], valid on [-2000.0, 65617.0]
/// @param delta_t_degR [degR], valid on [-90.0, 90.0]
/// @return temperature_degR [degR]
/// Piecewise in h_ft on [-2000.0, 65617.0], clamp outside.
[[nodiscard]] inline double AtmosphereTemperature(double h_ft, double delta_t_degR) noexcept {
  h_ft = ClampTo(h_ft, -2000.0, 65617.0);
  if (h_ft < 36089.24) return ((b720::tables::atmosphere::kSeaLevelTemperatureDegR - (b720::tables::atmosphere::kLapseRateDegRPerFt * h_ft)) + delta_t_degR);  // sea_level_temperature - lapse_rate * h + delta_t
  return (b720::tables::atmosphere::kTropopauseTemperatureDegR + delta_t_degR);  // tropopause_temperature + delta_t
}

/// Ambient pressure at geopotential altitude h (a temperature offset leaves pressure at a given pressure altitude unchanged).
/// Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6) (report)
/// @param h_ft [ft], valid on [-2000.0, 65617.0]
/// @return pressure_psf [psf]
/// Piecewise in h_ft on [-2000.0, 65617.0], clamp outside.
[[nodiscard]] inline double AtmospherePressure(double h_ft) noexcept {
  h_ft = ClampTo(h_ft, -2000.0, 65617.0);
  // [-2000.0, 36089.24): evaluated as a degree-12 polynomial in h, within 1e-15 of it (relative; 4.2e-16 on the generator's grid); estimated, basis in the YAML and the data sheet
  if (h_ft < 36089.24) return [&] { const double t = ((h_ft - 17044.62) * 5.2508267426706335e-05); return ((((((((((((5.095929825979294e-12 * t + 7.157478484258584e-11) * t + 1.0989518959888728e-09) * t + 1.9789362281278253e-08) * t + 4.3761574101251505e-07) * t + 1.3533016815902709e-05) * t + 0.000858307238054494) * t + -0.1356802511616655) * t + 3.641813468726556) * t + -43.5354652766817) * t + 270.44467569650675) * t + -856.8442917101555) * t + 1099.1060739712239); }();  // sea_level_pressure * (1.0 - lapse_rate * h / sea_level_temperature) ** (standard_gravity / (gas_constant * lapse_rate))
  return (b720::tables::atmosphere::kTropopausePressurePsf * std::exp((((-b720::tables::atmosphere::kStandardGravityFps2) * (h_ft - b720::tables::atmosphere::kTropopauseAltitudeFt)) / (b720::tables::atmosphere::kGasConstantFt2PerS2DegR * b720::tables::atmosphere::kTropopauseTemperatureDegR))));  // tropopause_pressure * exp(-standard_gravity * (h - tropopause_altitude) / (gas_constant * tropopause_temperature))
}

/// Air density rho = p / (R T), with the offset temperature.
/// Section GENERAL DISCUSSION; Text atmospheric density rho ... programmed as a function of altitude and temperature (report)
/// @param h_ft [ft], valid on [-2000.0, 65617.0]
/// @param delta_t_degR [degR], valid on [-90.0, 90.0]
/// @return density_slugpft3 [slugpft3]
/// Piecewise in h_ft on [-2000.0, 65617.0], clamp outside.
[[nodiscard]] inline double AtmosphereDensity(double h_ft, double delta_t_degR) noexcept {
  h_ft = ClampTo(h_ft, -2000.0, 65617.0);
  if (h_ft < 36089.24) return ((b720::tables::atmosphere::kSeaLevelPressurePsf * std::pow((1.0 - ((b720::tables::atmosphere::kLapseRateDegRPerFt * h_ft) / b720::tables::atmosphere::kSeaLevelTemperatureDegR)), (b720::tables::atmosphere::kStandardGravityFps2 / (b720::tables::atmosphere::kGasConstantFt2PerS2DegR * b720::tables::atmosphere::kLapseRateDegRPerFt)))) / (b720::tables::atmosphere::kGasConstantFt2PerS2DegR * ((b720::tables::atmosphere::kSeaLevelTemperatureDegR - (b720::tables::atmosphere::kLapseRateDegRPerFt * h_ft)) + delta_t_degR)));  // sea_level_pressure * (1.0 - lapse_rate * h / sea_level_temperature) ** (standard_gravity / (gas_constant * lapse_rate)) / (gas_constant * (sea_level_temperature - lapse_rate * h + delta_t))
  return ((b720::tables::atmosphere::kTropopausePressurePsf * std::exp((((-b720::tables::atmosphere::kStandardGravityFps2) * (h_ft - b720::tables::atmosphere::kTropopauseAltitudeFt)) / (b720::tables::atmosphere::kGasConstantFt2PerS2DegR * b720::tables::atmosphere::kTropopauseTemperatureDegR)))) / (b720::tables::atmosphere::kGasConstantFt2PerS2DegR * (b720::tables::atmosphere::kTropopauseTemperatureDegR + delta_t_degR)));  // tropopause_pressure * exp(-standard_gravity * (h - tropopause_altitude) / (gas_constant * tropopause_temperature)) / (gas_constant * (tropopause_temperature + delta_t))
}

/// Speed of sound sqrt(gamma R T), with the offset temperature.
/// Section GENERAL DISCUSSION; Text speed of sound a ... programmed as a function of altitude and temperature (report)
/// @param h_ft [ft], valid on [-2000.0, 65617.0]
/// @param delta_t_degR [degR], valid on [-90.0, 90.0]
/// @return sound_speed_fps [fps]
/// Piecewise in h_ft on [-2000.0, 65617.0], clamp outside.
[[nodiscard]] inline double AtmosphereSoundSpeed(double h_ft, double delta_t_degR) noexcept {
  h_ft = ClampTo(h_ft, -2000.0, 65617.0);
  if (h_ft < 36089.24) return std::sqrt(((b720::tables::atmosphere::kHeatCapacityRatio * b720::tables::atmosphere::kGasConstantFt2PerS2DegR) * ((b720::tables::atmosphere::kSeaLevelTemperatureDegR - (b720::tables::atmosphere::kLapseRateDegRPerFt * h_ft)) + delta_t_degR)));  // sqrt(heat_capacity_ratio * gas_constant * (sea_level_temperature - lapse_rate * h + delta_t))
  return std::sqrt(((b720::tables::atmosphere::kHeatCapacityRatio * b720::tables::atmosphere::kGasConstantFt2PerS2DegR) * (b720::tables::atmosphere::kTropopauseTemperatureDegR + delta_t_degR)));  // sqrt(heat_capacity_ratio * gas_constant * (tropopause_temperature + delta_t))
}

}  // namespace b720::tables::atmosphere
