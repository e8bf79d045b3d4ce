// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/landing_monitor.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/autopilot/landing_monitor.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

/// Radio height below which the landing monitor judges the approach. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kLandingMonitorCeilingHeightFt = 300.0;

/// Radio height below which the landing is committed (no monitor asks for a go-around). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kLandingCommitHeightFt = 50.0;

/// Radio height below which the glide-path deviation is no longer judged (the flare owns the path). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kLandingMonitorGlidepathFloorHeightFt = 100.0;

/// Glide-path deviation (above or below, feet at the aircraft) beyond which the approach goes around. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kLandingMonitorGlidepathDeviationFt = 55.0;

/// Sink rate beyond which the approach goes around. [fps]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kLandingMonitorSinkFps = 26.5;

/// Bank beyond which the approach goes around. [deg]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kLandingMonitorBankDeg = 9.6;

/// Lateral offset from the centreline (from the localizer's error and range) beyond which the approach goes around. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kLandingMonitorLateralFt = 40.0;

/// Angle of attack above the stall warning's beyond which the approach goes around. [deg]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kLandingMonitorAlphaExcessDeg = 1.0;

/// Time a limit must be exceeded before the monitor asks for the go-around. [s]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kLandingMonitorPersistenceS = 0.5;

/// Time the glide-path deviation must exceed its limit before the monitor asks for the go-around. [s]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kLandingMonitorGlidepathPersistenceS = 1.0;

/// Tailwind (the ground speed less the true airspeed) beyond which the approach goes around. [kt]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kLandingMonitorTailwindKt = 20.0;

/// Time constant of the first-order low-pass the tailwind (ground speed less true airspeed) passes before the monitor judges it. [s]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kLandingMonitorTailwindFilterS = 5.0;

/// Time the tailwind must exceed its limit before the monitor asks for the go-around. [s]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kLandingMonitorTailwindPersistenceS = 3.0;

}  // namespace b720::tables::autopilot
