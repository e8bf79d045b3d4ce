// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/thrust_pitch.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/autopilot/thrust_pitch.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

/// Fraction of the thrust change's pitching moment (since FLARE engaged) the elevator feed-forward cancels (0 off). [1]
/// Section FLARE MODE (estimated)
inline constexpr double kThrustPitchCompensationScale = 0.5;

/// Least equivalent airspeed the compensation's moment coefficients are figured at. [kt]
/// Table 6; Section PITCHING MOMENT CHARACTERISTICS (estimated)
inline constexpr double kThrustPitchSpeedMinKt = 60.0;

/// Time over which the compensation, on leaving FLARE with the pitch channel on (a go-around), ramps from its last value to 0. [s]
/// Section FLARE MODE (estimated)
inline constexpr double kThrustPitchFadeS = 2.0;

}  // namespace b720::tables::autopilot
