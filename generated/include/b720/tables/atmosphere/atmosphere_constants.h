// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/atmosphere/atmosphere.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/atmosphere/atmosphere.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::atmosphere {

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

}  // namespace b720::tables::atmosphere
