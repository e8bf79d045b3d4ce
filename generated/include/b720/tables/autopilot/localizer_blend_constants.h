// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/localizer_blend.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/autopilot/localizer_blend.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

/// Time constant of the complementary filter (critically damped, second order) between the beam's offset and the inertial cross-track speed. [s]
/// Section LOCALIZER; Text no rate or inertial term given (estimated)
inline constexpr double kLocalizerBlendTimeConstantS = 5.0;

/// Main-gear height above which the localizer law takes the beam's error alone (the blend fades in below it). [ft]
/// Section LOCALIZER; Text no rate or inertial term given (estimated)
inline constexpr double kLocalizerBlendTopHeightFt = 300.0;

/// Main-gear height below which the localizer law takes the blend alone. [ft]
/// Section LOCALIZER; Text no rate or inertial term given (estimated)
inline constexpr double kLocalizerBlendBottomHeightFt = 200.0;

/// Time over which the flare's rudder path asks the offset from the centreline to be flown off (the cross-track speed wanted is the offset over it). [s]
/// Section LOCALIZER; Text no rate or inertial term given (estimated)
inline constexpr double kLocalizerBlendConvergenceS = 5.0;

/// Heading held per degree of track wanted (the flare's rudder path; the track follows the heading through the side force). [1]
/// Section LOCALIZER; Text no rate or inertial term given (estimated)
inline constexpr double kLocalizerBlendRudderTrackGain = 1.0;

/// Largest move of the flare's heading hold from the flare-entry heading by the rudder path. [deg]
/// Section LOCALIZER; Text no rate or inertial term given (estimated)
inline constexpr double kLocalizerBlendHeadingLimitDeg = 3.0;

/// Rate at which the flare's heading-hold offset moves toward the rudder path's. [degps]
/// Section LOCALIZER; Text no rate or inertial term given (estimated)
inline constexpr double kLocalizerBlendHeadingRateDegps = 1.0;

}  // namespace b720::tables::autopilot
