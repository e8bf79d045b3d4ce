// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/atmosphere/atmosphere.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// US Standard Atmosphere 1976 (NOAA-S/T 76-1562) in English units, troposphere and lower stratosphere to 65,617 ft geopotential, with a temperature offset. The report asks for 'any standard atmospheric table such as that given in Reference 6'; the defining constants are data here and the layer equations are formulas.

#include <cmath>

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::atmosphere {

namespace detail_atmosphere {
}  // namespace detail_atmosphere

/// US 1976 sea-level temperature T0. [degR]
/// Section GENERAL DISCUSSION; Text available from any standard atmospheric table such as that given in Reference 6 (report)
inline constexpr double kSeaLevelTemperatureDegR = 518.67;

/// US 1976 sea-level pressure p0. [psf]
/// Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6) (report)
inline constexpr double kSeaLevelPressurePsf = 2116.217;

/// US 1976 sea-level density rho0 (for equivalent airspeed). [slugpft3]
/// Section GENERAL DISCUSSION; Text v_e = sqrt(rho / rho_h=0) v (report)
inline constexpr double kSeaLevelDensitySlugpft3 = 0.002376891;

/// Tropospheric temperature lapse rate (6.5 K per geopotential km). [degR/ft]
/// Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6) (report)
inline constexpr double kLapseRateDegRPerFt = 0.00356616;

/// Specific gas constant of air R = R*/M0. [ft2/(s2*degR)]
/// Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6) (report)
inline constexpr double kGasConstantFt2PerS2DegR = 1716.557;

/// Standard gravity g0 of the geopotential altitude definition. [fps2]
/// Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6) (report)
inline constexpr double kStandardGravityFps2 = 32.17405;

/// Ratio of specific heats gamma. [1]
/// Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6) (report)
inline constexpr double kHeatCapacityRatio = 1.4;

/// Geopotential altitude of the tropopause (11 km). [ft]
/// Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6) (report)
inline constexpr double kTropopauseAltitudeFt = 36089.24;

/// Standard temperature from the tropopause to 65,617 ft (216.65 K). [degR]
/// Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6) (report)
inline constexpr double kTropopauseTemperatureDegR = 389.97;

/// Standard pressure at the tropopause (22,632.06 Pa). [psf]
/// Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6) (report)
inline constexpr double kTropopausePressurePsf = 472.6799;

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
  if (h_ft < 36089.24) return (b720::tables::atmosphere::kSeaLevelPressurePsf * std::pow((1.0 - ((b720::tables::atmosphere::kLapseRateDegRPerFt * h_ft) / b720::tables::atmosphere::kSeaLevelTemperatureDegR)), (b720::tables::atmosphere::kStandardGravityFps2 / (b720::tables::atmosphere::kGasConstantFt2PerS2DegR * b720::tables::atmosphere::kLapseRateDegRPerFt))));  // sea_level_pressure * (1.0 - lapse_rate * h / sea_level_temperature) ** (standard_gravity / (gas_constant * lapse_rate))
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
