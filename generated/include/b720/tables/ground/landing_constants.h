// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/ground/landing.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/ground/landing.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::ground {

/// Nearest touchdown to the threshold inside the touchdown box (main-gear contact, along the runway). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownDistanceMinFt = 200.0;

/// Farthest touchdown from the threshold inside the touchdown box. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownDistanceMaxFt = 2700.0;

/// Largest distance of the main-gear contact from the centreline inside the touchdown box (either side). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownLateralMaxFt = 27.0;

/// Largest main-gear sink rate at touchdown that counts as a landing inside the criteria. [fps]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownSinkMaxFps = 10.0;

/// Main-gear sink rate at touchdown beyond which the contact is a crash (outcome crashed), whatever the struts then do. [fps]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownSinkStructuralFps = 12.0;

/// Largest bank at touchdown inside the criteria (either side). [deg]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownBankMaxDeg = 5.0;

/// Least pitch attitude at touchdown inside the criteria (below it the nose gear lands first). [deg]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownPitchMinDeg = 0.0;

/// Largest pitch attitude at touchdown inside the criteria. [deg]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownPitchMaxDeg = 8.0;

/// Least equivalent airspeed at touchdown inside the criteria. [kt]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text 190 KIAS with flaps 50 (estimated)
inline constexpr double kTouchdownSpeedMinKt = 110.0;

/// Weight the touchdown speed limits are written for. At another weight both limits are multiplied by sqrt(weight / this): the stall speed, and with it the approach speed, go with the square root of the weight (same lift coefficient). [lbf]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text 190 KIAS with flaps 50 (estimated)
inline constexpr double kTouchdownSpeedReferenceWeightLbf = 185000.0;

/// Campaign statistics (runs.csv max_glideslope_dots): the glide-slope deviation is watched from its capture down to this main-gear height. Below it the beam's angular deviation grows without meaning as the range to the antenna shrinks (a 3 ft error at 50 ft is most of a dot), and the flare takes over. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text glide slope (estimated)
inline constexpr double kGlideslopeMonitorFloorHeightFt = 100.0;

/// Campaign statistics (runs.csv max_lateral_deviation_ft, max_vertical_deviation_ft): the linear deviations from the beams are watched from this main-gear height down (the lateral to touchdown, the vertical to glideslope_monitor_floor_height). Above it the intercept and the capture are still settling and a deviation in feet far out says little. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text glide slope (estimated)
inline constexpr double kApproachMonitorTopHeightFt = 1000.0;

/// Largest equivalent airspeed at touchdown inside the criteria. [kt]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text 190 KIAS with flaps 50 (estimated)
inline constexpr double kTouchdownSpeedMaxKt = 160.0;

}  // namespace b720::tables::ground
