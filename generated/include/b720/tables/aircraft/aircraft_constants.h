// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aircraft/aircraft.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/aircraft/aircraft.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aircraft {

/// Wing reference area S. [ft2]
/// Table 2 (report)
inline constexpr double kWingAreaFt2 = 2433.0;

/// Wing span b. [ft]
/// Table 2 (report)
inline constexpr double kWingSpanFt = 130.83;

/// Wing mean aerodynamic chord c. [ft]
/// Table 2 (report)
inline constexpr double kMeanChordFt = 20.16;

/// Elevator area S_e (both sides). [ft2]
/// Table 2 (report)
inline constexpr double kElevatorAreaFt2 = 118.0;

/// Elevator chord c_e. [ft]
/// Table 2 (report)
inline constexpr double kElevatorChordFt = 2.72;

/// Rudder area S_r. [ft2]
/// Table 2 (report)
inline constexpr double kRudderAreaFt2 = 102.0;

/// Rudder chord c_r. [ft]
/// Table 2; Text Data not available (estimated)
inline constexpr double kRudderChordFt = 4.6;

/// Outboard aileron area, one side (Table 2: 2 x 19.4). [ft2]
/// Table 2 (report)
inline constexpr double kAileronAreaOutboardFt2 = 19.4;

/// Inboard aileron area, one side (Table 2: 2 x 39.8). [ft2]
/// Table 2 (report)
inline constexpr double kAileronAreaInboardFt2 = 39.8;

/// Outboard aileron chord. [ft]
/// Table 2 (report)
inline constexpr double kAileronChordOutboardFt = 2.09;

/// Inboard aileron chord. [ft]
/// Table 2 (report)
inline constexpr double kAileronChordInboardFt = 2.9;

/// Elevator moment of inertia about its hinge, I_e (both sides). [slugft2]
/// Table 2; Text Data not available (estimated)
inline constexpr double kElevatorInertiaSlugft2 = 8.0;

/// Rudder moment of inertia about its hinge, I_r. [slugft2]
/// Table 2; Text Data not available (estimated)
inline constexpr double kRudderInertiaSlugft2 = 25.0;

/// Inboard aileron moment of inertia about its hinge, I_a (one side). [slugft2]
/// Table 2; Text Data not available (estimated)
inline constexpr double kAileronInertiaSlugft2 = 3.5;

/// Mean distance of the engine thrust axis below the cg, l_E (already inside dC_mT: do not apply twice). [ft]
/// Table 2 (report)
inline constexpr double kThrustLineBelowCgFt = 2.28;

/// Incidence of the engine thrust axis to the fuselage reference line, i_pr. [deg]
/// Table 2 (report)
inline constexpr double kThrustIncidenceDeg = 0.0;

/// Acceleration of gravity as the report uses it. [fps2]
/// Section LIST OF ABBREVIATIONS AND SYMBOLS; Text g Acceleration of gravity (32.2) (report)
inline constexpr double kGravityFps2 = 32.2;

/// One radian in degrees as the report's formulas write it (57.3). The runtime's conversions use the exact value (runtime/core/include/b720/core/units.h); this one serves only trim's Newton scaling (runtime/analysis/src/trim.cc), where the unknowns in degrees are scaled by 1/57.3 so that their finite-difference steps match those of the unknowns in radians. [deg/rad]
/// Section ACCELERATION EQUATIONS; Text /57.3 (report)
inline constexpr double kRadianDegPerRad = 57.3;

/// Dynamic pressure from equivalent airspeed: q = Ve^2 / 295 psf with Ve in knots. [1]
/// Section LONGITUDINAL CONTROL SYSTEM; Text q = Ve^2/295 (PSF) (report)
inline constexpr double kQbarFromVeDivisor = 295.0;

/// Distance of the normal accelerometer ahead of the cg, x_accel. [ft]
/// Section ACCELERATION EQUATIONS; Text x_accel distance from center of gravity to accelerometer station (estimated)
inline constexpr double kAccelerometerStationFt = 0.0;

}  // namespace b720::tables::aircraft
