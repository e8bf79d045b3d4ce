// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/environment/airport.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/environment/airport.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::environment {

/// Geodetic latitude (WGS-84) of the runway 13 threshold, centreline. [deg]
/// Text ACY runway end 13, LAT_DECIMAL 39.46426008 (estimated)
inline constexpr double kKacyRwy13LatitudeDeg = 39.46426008;

/// Geodetic longitude (WGS-84, east positive) of the runway 13 threshold, centreline. [deg]
/// Text ACY runway end 13, LONG_DECIMAL -74.5910113 (estimated)
inline constexpr double kKacyRwy13LongitudeDeg = -74.5910113;

/// Elevation of the runway 13 threshold above mean sea level. Sent to FlightGear as the threshold's height above the WGS-84 ellipsoid, which FlightGear takes for sea level (it models no geoid); its airport data give the field 75 ft. [ft]
/// Text ACY runway end 13, threshold elevation 74.8 ft, TDZE 74.8 ft (estimated)
inline constexpr double kKacyRwy13ElevationFt = 74.8;

/// True heading of runway 13 (landing direction): the direction of the centreline from the 13 threshold towards the 31 threshold, at the 13 threshold. [deg]
/// Text ACY runway end 13, TRUE_ALIGNMENT 118; runway end 31 at 39.45137069, -74.55973902 (estimated)
inline constexpr double kKacyRwy13TrueHeadingDeg = 117.989389;

/// Length of runway 13/31 between its thresholds. [ft]
/// Text ACY runway 13/31, RWY_LEN 10001 ft x 150 ft, asphalt, grooved (estimated)
inline constexpr double kKacyRwy13LengthFt = 10001.0;

/// Paved width of runway 13/31. [ft]
/// Text ACY runway 13/31, RWY_WIDTH 150 ft (estimated)
inline constexpr double kKacyRwy13WidthFt = 150.0;

}  // namespace b720::tables::environment
