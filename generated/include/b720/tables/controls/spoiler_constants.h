// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/controls/spoiler.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/controls/spoiler.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::controls {

/// Equivalent airspeed up to which full spoiler deflection is available. [kt]
/// Section LATERAL CONTROL SYSTEM; Text Maximum spoiler deflection may be obtained up to an equivalent airspeed of 200 knots (report)
inline constexpr double kSpoilerFullDeflectionSpeedKt = 200.0;

/// Speed-brake deflection limit. [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text Speed brakes 0 to 60 deg (report)
inline constexpr double kAirbrakeMaxDeg = 60.0;

}  // namespace b720::tables::controls
